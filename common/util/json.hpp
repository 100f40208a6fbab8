#pragma once
// A minimal streaming JSON writer: enough for `taut topic echo --json` and run summaries.
// Non-finite numbers are written as null (JSON has no NaN or infinity).

#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace taut::util {

std::string json_escape(std::string_view s);

// The shortest decimal text that reads back to exactly v.
std::string format_double(double v);

class JsonWriter {
 public:
  void begin_object();
  void end_object();
  void begin_array();
  void end_array();
  void key(std::string_view k);
  void value(double v);
  void value(std::int64_t v);
  void value(std::uint64_t v);
  void value(bool v);
  void value(std::string_view v);
  void null();
  // `k`: v, written as its type is (any arithmetic type as a number, a bool, text).
  template <class T>
  void field(std::string_view k, const T& v) {
    key(k);
    if constexpr (std::is_same_v<T, bool>) {
      value(v);
    } else if constexpr (std::is_arithmetic_v<T>) {
      number(v);
    } else {
      value(std::string_view(v));
    }
  }
  // `key`: an object of the map's entries, each name to its number.
  template <class Map>
  void object(std::string_view name, const Map& entries) {
    key(name);
    begin_object();
    for (const auto& [k, v] : entries) {
      key(k);
      number(v);
    }
    end_object();
  }
  const std::string& str() const { return out_; }

 private:
  void separate();
  template <class N>
  void number(N v) {
    if constexpr (std::is_floating_point_v<N>) {
      value(static_cast<double>(v));
    } else if constexpr (std::is_signed_v<N>) {
      value(static_cast<std::int64_t>(v));
    } else {
      value(static_cast<std::uint64_t>(v));
    }
  }
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace taut::util

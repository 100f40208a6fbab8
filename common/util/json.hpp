#pragma once
// A minimal streaming JSON writer: enough for `taut topic echo --json` and run summaries.
// Non-finite numbers are written as null (JSON has no NaN or infinity).

#include <cstdint>
#include <string>
#include <string_view>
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
  const std::string& str() const { return out_; }

 private:
  void separate();
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace taut::util

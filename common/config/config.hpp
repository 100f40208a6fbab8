#pragma once
// Configuration: YAML files into plain Params structs (Nav2's parameter handler, MOOS-IvP's
// --example). A Params struct lists its keys once, in a template member
//
//   template <class V> void describe(V& v) {
//     v.number("rate_hz", rate_hz, 0.1, 100.0, "ping rate");
//     v.section("noise", noise, "noise model");
//   }
//
// and optionally cross-checks them in `void validate(taut::config::Checker& c) const`.
// The same list drives loading (Loader), the printed example (ExamplePrinter) and the
// documentation. Every key is required, except those a describe() asks about first with
// `if (v.present("key", "doc")) ...` (the example shows them as a comment); unknown keys, wrong
// types, out-of-range values and missing keys are errors naming the file, the line, the key and
// what was expected.

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace taut::config {

// All problems found in one file, each a full "file:line: key: message" line: the first
// kMaxProblems of them, and how many more there were.
class ConfigError : public std::runtime_error {
 public:
  static constexpr std::size_t kMaxProblems = 20;
  explicit ConfigError(std::vector<std::string> problems, std::size_t more = 0);
  const std::vector<std::string>& problems() const { return problems_; }
  std::size_t more() const { return more_; }

 private:
  std::vector<std::string> problems_;
  std::size_t more_ = 0;
};

// The largest config, system, scenario or mission file read [bytes]; a larger one is refused.
inline constexpr std::size_t kMaxFileBytes = 4u << 20;

// Where a key was found, for messages that come after loading.
struct Source {
  std::string file;
  std::map<std::string, int, std::less<>> lines;  // key path -> 1-based line
  int line_of(std::string_view path) const;
};

// Shared state of one load: the file name, the problems so far, the key lines.
struct LoadState {
  Source source;
  std::vector<std::string> problems;  // the first ConfigError::kMaxProblems
  std::size_t more = 0;               // and how many came after them
  void problem(int line, std::string_view path, std::string_view message);
  bool full() const { return problems.size() >= ConfigError::kMaxProblems; }
};

std::string describe_number(double min, double max);
std::string describe_integer(std::int64_t min, std::int64_t max);
std::string describe_choice(const std::vector<std::string>& choices);
std::string format_number(double v);

// A choice among an enum's values, read, checked and printed by its name (the visitor's
// choice of text) and held as the enum, so that the choice is parsed once, at load.
// `names`: each value with its name in the file.
template <class E>
using EnumNames = std::vector<std::pair<std::string, E>>;

template <class Visitor, class E>
void enum_choice(Visitor& v, std::string_view key, E& out, const EnumNames<E>& names,
                 std::string_view doc) {
  std::string name;
  std::vector<std::string> list;
  for (const auto& [n, e] : names) {
    list.push_back(n);
    if (e == out) name = n;
  }
  v.choice(key, name, list, doc);
  for (const auto& [n, e] : names)
    if (n == name) out = e;
}

// Reads the keys of one YAML mapping.
class Loader {
 public:
  Loader(YAML::Node map, std::string prefix, LoadState* state);

  void number(std::string_view key, double& out, double min, double max, std::string_view doc);
  template <class Int>
  void integer(std::string_view key, Int& out, std::int64_t min, std::int64_t max,
               std::string_view doc) {
    static_assert(std::is_integral_v<Int>);
    std::int64_t v = static_cast<std::int64_t>(out);
    integer_impl(key, v, min, max, doc);
    out = static_cast<Int>(v);
  }
  void flag(std::string_view key, bool& out, std::string_view doc);
  void text(std::string_view key, std::string& out, std::string_view doc);
  // A file named by this one (empty: none): found as util::find_data_file finds it (the
  // working directory, beside this file, share/taut) and checked to be a readable regular file
  // here, so that a problem names this file, the line and the key; `out` becomes the path found.
  void file(std::string_view key, std::string& out, std::string_view doc);
  void choice(std::string_view key, std::string& out, const std::vector<std::string>& choices,
              std::string_view doc);
  template <class E>
  requires std::is_enum_v<E>
  void choice(std::string_view key, E& out, const EnumNames<std::type_identity_t<E>>& names,
              std::string_view doc) {
    enum_choice(*this, key, out, names, doc);
  }
  // A list of [a, b] pairs (e.g. polygon vertices [north, east]) of length in
  // [min_len, max_len], each number in [min, max]; source lines are kept per point.
  void points(std::string_view key, std::vector<std::array<double, 2>>& out, std::size_t min_len,
              std::size_t max_len, double min, double max, std::string_view doc) {
    tuples(key, out, min_len, max_len, min, max, doc);
  }
  // The same with [a, b, c] triples (e.g. a track's [t_s, north, east]).
  void triples(std::string_view key, std::vector<std::array<double, 3>>& out, std::size_t min_len,
               std::size_t max_len, double min, double max, std::string_view doc) {
    tuples(key, out, min_len, max_len, min, max, doc);
  }
  // A list of numbers of length in [min_len, max_len], each in [min, max].
  void numbers(std::string_view key, std::vector<double>& out, std::size_t min_len,
               std::size_t max_len, double min, double max, std::string_view doc);

  template <class P>
  void section(std::string_view key, P& sub, std::string_view /*doc*/) {
    YAML::Node n = find(key, "a mapping");
    if (!n) return;
    if (!n.IsMap()) {
      wrong(n, key, "a mapping");
      return;
    }
    Loader inner(n, path(key), state_);
    sub.describe(inner);
    inner.finish();
  }

  // A list of mappings, each described by P.
  template <class P>
  void list(std::string_view key, std::vector<P>& items, std::size_t min_len,
            std::string_view /*doc*/) {
    YAML::Node n = find(key, "a list of mappings");
    if (!n) return;
    if (!n.IsSequence()) {
      wrong(n, key, "a list of mappings");
      return;
    }
    if (n.size() < min_len) {
      state_->problem(line(n), path(key),
                      "expected at least " + std::to_string(min_len) + " entries, got " +
                          std::to_string(n.size()));
    }
    items.clear();
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string item_path = path(key) + "[" + std::to_string(i) + "]";
      YAML::Node item = n[i];
      P p{};
      if (!item.IsMap()) {
        state_->problem(line(item), item_path, "expected a mapping");
        continue;
      }
      state_->source.lines[item_path] = line(item);
      Loader inner(item, item_path, state_);
      p.describe(inner);
      inner.finish();
      items.push_back(std::move(p));
    }
  }

  // Whether an optional key is in the mapping (describe() then reads it as any other).
  bool present(std::string_view key, std::string_view doc);

  // Reports keys present in the mapping that describe() did not ask for.
  void finish();

 private:
  template <std::size_t N>
  void tuples(std::string_view key, std::vector<std::array<double, N>>& out, std::size_t min_len,
              std::size_t max_len, double min, double max, std::string_view doc);
  void integer_impl(std::string_view key, std::int64_t& out, std::int64_t min, std::int64_t max,
                    std::string_view doc);
  YAML::Node find(std::string_view key, std::string_view expected);
  void wrong(const YAML::Node& n, std::string_view key, std::string_view expected);
  std::string path(std::string_view key) const;
  static int line(const YAML::Node& n);

  YAML::Node map_;
  std::string prefix_;
  LoadState* state_;
  std::vector<std::string> asked_;
};

// Prints a commented example config from the defaults of a Params struct.
class ExamplePrinter {
 public:
  explicit ExamplePrinter(int indent = 0) : indent_(indent) {}

  void number(std::string_view key, double& v, double min, double max, std::string_view doc);
  template <class Int>
  void integer(std::string_view key, Int& v, std::int64_t min, std::int64_t max,
               std::string_view doc) {
    line(key, std::to_string(v), doc, describe_integer(min, max));
  }
  void flag(std::string_view key, bool& v, std::string_view doc);
  void text(std::string_view key, std::string& v, std::string_view doc);
  void file(std::string_view key, std::string& v, std::string_view doc) { text(key, v, doc); }
  void choice(std::string_view key, std::string& v, const std::vector<std::string>& choices,
              std::string_view doc);
  template <class E>
  requires std::is_enum_v<E>
  void choice(std::string_view key, E& out, const EnumNames<std::type_identity_t<E>>& names,
              std::string_view doc) {
    enum_choice(*this, key, out, names, doc);
  }
  void numbers(std::string_view key, std::vector<double>& v, std::size_t min_len,
               std::size_t max_len, double min, double max, std::string_view doc);
  void points(std::string_view key, std::vector<std::array<double, 2>>& v, std::size_t min_len,
              std::size_t max_len, double min, double max, std::string_view doc) {
    tuples(key, v, min_len, max_len, min, max, doc);
  }
  void triples(std::string_view key, std::vector<std::array<double, 3>>& v, std::size_t min_len,
               std::size_t max_len, double min, double max, std::string_view doc) {
    tuples(key, v, min_len, max_len, min, max, doc);
  }
  template <class P>
  void section(std::string_view key, P& sub, std::string_view doc) {
    comment(doc);
    out_ << pad() << key << ":\n";
    ExamplePrinter inner(indent_ + 2);
    sub.describe(inner);
    out_ << inner.str();
  }
  template <class P>
  void list(std::string_view key, std::vector<P>& items, std::size_t /*min_len*/,
            std::string_view doc) {
    comment(doc);
    out_ << pad() << key << ":" << (items.empty() ? " []" : "") << "\n";
    for (auto& item : items) {
      ExamplePrinter inner(indent_ + 4);
      item.describe(inner);
      std::string body = inner.str();
      out_ << dash_item(body);
    }
  }
  std::string str() const { return out_.str(); }
  // An optional key: shown as a comment, not as a value.
  bool present(std::string_view key, std::string_view doc) {
    comment(std::string(key) + " (optional): " + std::string(doc));
    return false;
  }

 private:
  template <std::size_t N>
  void tuples(std::string_view key, std::vector<std::array<double, N>>& v, std::size_t min_len,
              std::size_t max_len, double min, double max, std::string_view doc);
  void line(std::string_view key, const std::string& value, std::string_view doc,
            const std::string& expected);
  void comment(std::string_view doc);
  std::string pad() const { return std::string(static_cast<std::size_t>(indent_), ' '); }
  std::string dash_item(const std::string& body) const;
  int indent_;
  std::ostringstream out_;
};

// Cross-field checks after loading; messages name the file and line of the key.
class Checker {
 public:
  explicit Checker(LoadState* state) : state_(state) {}
  void require(bool ok, std::string_view key_path, std::string_view message) {
    if (!ok) state_->problem(state_->source.line_of(key_path), key_path, message);
  }

 private:
  LoadState* state_;
};

template <class P>
concept Validatable = requires(const P& p, Checker& c) {
  p.validate(c);
};

// Loads a Params struct from parsed YAML; throws ConfigError with every problem found.
template <class P>
P load_node(const YAML::Node& root, const std::string& file_name, Source* source_out = nullptr) {
  LoadState state;
  state.source.file = file_name;
  P p{};
  if (!root || root.IsNull()) {
    state.problem(1, "", "expected a mapping of keys, got an empty document");
  } else if (!root.IsMap()) {
    state.problem(root.Mark().line + 1, "", "expected a mapping of keys at the top level");
  } else {
    Loader loader(root, "", &state);
    p.describe(loader);
    loader.finish();
    if constexpr (Validatable<P>) {
      if (state.problems.empty()) {
        Checker checker(&state);
        p.validate(checker);
      }
    }
  }
  if (!state.problems.empty()) throw ConfigError(std::move(state.problems), state.more);
  if (source_out) *source_out = std::move(state.source);
  return p;
}

// Parses YAML text; a syntax error becomes a ConfigError naming file, line and column.
YAML::Node parse_yaml(const std::string& text, const std::string& file_name);
// Reads one YAML document from a regular file of at most kMaxFileBytes (a FIFO, device or
// directory is refused before it is opened, saying which); throws ConfigError.
YAML::Node parse_yaml_file(const std::string& path);
// Why `path` is not a file we read ("is a FIFO, not a regular file", ...); "" if it is one.
std::string check_regular_file(const std::string& path);

template <class P>
P load_string(const std::string& text, const std::string& file_name = "<string>") {
  return load_node<P>(parse_yaml(text, file_name), file_name);
}

template <class P>
P load_file(const std::string& path, Source* source_out = nullptr) {
  return load_node<P>(parse_yaml_file(path), path, source_out);
}

template <class P>
std::string example_yaml(P defaults = P{}) {
  ExamplePrinter printer;
  defaults.describe(printer);
  return printer.str();
}

}  // namespace taut::config

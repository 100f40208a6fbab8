#pragma once
// A small command-line parser: --name VALUE, --name=VALUE, boolean --flag, positionals.
// Unknown options are errors with a "did you mean" hint; --help text is generated. Numeric
// options carry their range, checked by parse(): a bad value is an ArgError naming the option,
// never an exception from a later get_double().

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace taut::util {

class ArgError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // value_name empty: a flag without value.
  Args& option(std::string name, std::string value_name, std::string help,
               std::string default_value = "");
  Args& flag(std::string name, std::string help) {
    return option(std::move(name), "", std::move(help));
  }
  // A finite number in [lo, hi], or an integer in [lo, hi]. An empty default means "not
  // given" (the command's own default applies) and is not checked.
  Args& number(std::string name, std::string value_name, std::string help,
               std::string default_value, double lo, double hi);
  Args& integer(std::string name, std::string value_name, std::string help,
                std::string default_value, long lo, long hi);
  Args& positional(std::string name, std::string help, bool required = true);

  // Parses argv[first..argc) and checks every numeric option's value (given or default);
  // throws ArgError.
  void parse(int argc, char** argv, int first = 1);
  void parse(const std::vector<std::string>& args);

  bool has(const std::string& name) const;         // given on the command line (or a flag set)
  std::string get(const std::string& name) const;  // value or default
  double get_double(const std::string& name) const;
  long get_int(const std::string& name) const;
  const std::vector<std::string>& positionals() const { return positional_values_; }

  std::string help() const;  // the options table

 private:
  enum class Kind { kText, kNumber, kInteger };
  struct Opt {
    std::string value_name, help, default_value;
    Kind kind = Kind::kText;
    double lo = 0, hi = 0;
  };
  Args& typed(std::string name, std::string value_name, std::string help, std::string default_value,
              Kind kind, double lo, double hi);
  static std::string range_text(const Opt& o);  // "an integer from 0 to 232", ...
  void check(const std::string& name, const Opt& o) const;
  std::vector<std::string> order_;
  std::map<std::string, Opt> opts_;
  std::map<std::string, std::string> values_;
  struct Pos {
    std::string name, help;
    bool required;
  };
  std::vector<Pos> pos_;
  std::vector<std::string> positional_values_;
};

}  // namespace taut::util

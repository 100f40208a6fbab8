#include "common/util/args.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/util/text.hpp"

namespace taut::util {

Args& Args::option(std::string name, std::string value_name, std::string help,
                   std::string default_value) {
  order_.push_back(name);
  opts_[name] = Opt{std::move(value_name), std::move(help), std::move(default_value)};
  return *this;
}

Args& Args::typed(std::string name, std::string value_name, std::string help,
                  std::string default_value, Kind kind, double lo, double hi) {
  option(name, std::move(value_name), std::move(help), std::move(default_value));
  Opt& o = opts_[name];
  o.kind = kind;
  o.lo = lo;
  o.hi = hi;
  return *this;
}

Args& Args::number(std::string name, std::string value_name, std::string help,
                   std::string default_value, double lo, double hi) {
  return typed(std::move(name), std::move(value_name), std::move(help), std::move(default_value),
               Kind::kNumber, lo, hi);
}

Args& Args::integer(std::string name, std::string value_name, std::string help,
                    std::string default_value, long lo, long hi) {
  return typed(std::move(name), std::move(value_name), std::move(help), std::move(default_value),
               Kind::kInteger, static_cast<double>(lo), static_cast<double>(hi));
}

std::string Args::range_text(const Opt& o) {
  char range[96];
  std::snprintf(
      range, sizeof range,
      o.kind == Kind::kInteger ? "an integer from %.0f to %.0f" : "a number from %g to %g", o.lo,
      o.hi);
  return range;
}

Args& Args::positional(std::string name, std::string help, bool required) {
  pos_.push_back({std::move(name), std::move(help), required});
  return *this;
}

void Args::parse(int argc, char** argv, int first) {
  std::vector<std::string> a;
  for (int i = first; i < argc; ++i) a.emplace_back(argv[i]);
  parse(a);
}

void Args::parse(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) == 0 && a.size() > 2) {
      std::string name = a.substr(2), value;
      bool inline_value = false;
      if (auto eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name.resize(eq);
        inline_value = true;
      }
      auto it = opts_.find(name);
      if (it == opts_.end()) {
        std::vector<std::string> known(order_.begin(), order_.end());
        const std::string hint = closest(name, known);
        throw ArgError("unknown option --" + name +
                       (hint.empty() ? std::string() : " (did you mean --" + hint + "?)"));
      }
      if (it->second.value_name.empty()) {
        if (inline_value) throw ArgError("option --" + name + " takes no value");
        values_[name] = "true";
      } else {
        if (!inline_value) {
          if (i + 1 >= args.size()) {
            throw ArgError("option --" + name + " needs a value (" + it->second.value_name + ")");
          }
          value = args[++i];
        }
        values_[name] = value;
      }
    } else {
      positional_values_.push_back(a);
    }
  }
  std::size_t required = 0;
  for (const auto& p : pos_) required += p.required ? 1 : 0;
  if (positional_values_.size() < required) {
    throw ArgError("missing argument " + pos_[positional_values_.size()].name);
  }
  if (positional_values_.size() > pos_.size()) {
    throw ArgError("unexpected argument '" + positional_values_[pos_.size()] + "'");
  }
  for (const auto& name : order_) check(name, opts_.at(name));
}

void Args::check(const std::string& name, const Opt& o) const {
  if (o.kind == Kind::kText) return;
  const std::string s = get(name);
  if (s.empty() && !has(name)) return;
  double v = 0;
  bool ok = false;
  if (o.kind == Kind::kInteger) {
    long i = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), i);
    ok = ec == std::errc() && p == s.data() + s.size();
    v = static_cast<double>(i);
  } else {
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    ok = ec == std::errc() && p == s.data() + s.size() && std::isfinite(v);
  }
  if (!ok || v < o.lo || v > o.hi) {
    throw ArgError("option --" + name + ": expected " + range_text(o) + ", got '" + s + "'");
  }
}

bool Args::has(const std::string& name) const { return values_.count(name) > 0; }

std::string Args::get(const std::string& name) const {
  if (auto it = values_.find(name); it != values_.end()) return it->second;
  if (auto it = opts_.find(name); it != opts_.end()) return it->second.default_value;
  return {};
}

double Args::get_double(const std::string& name) const {
  const std::string s = get(name);
  double v = 0.0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) {
    throw ArgError("option --" + name + ": expected a number, got '" + s + "'");
  }
  return v;
}

long Args::get_int(const std::string& name) const {
  const std::string s = get(name);
  long v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) {
    throw ArgError("option --" + name + ": expected an integer, got '" + s + "'");
  }
  return v;
}

std::string Args::help() const {
  std::ostringstream out;
  if (!pos_.empty()) {
    out << "arguments:\n";
    for (const auto& p : pos_) {
      std::string left = "  " + p.name;
      left.resize(std::max<std::size_t>(left.size() + 2, 30), ' ');
      out << left << p.help << (p.required ? "" : " (optional)") << "\n";
    }
  }
  out << "options:\n";
  for (const auto& name : order_) {
    const Opt& o = opts_.at(name);
    std::string left = "  --" + name + (o.value_name.empty() ? "" : " " + o.value_name);
    left.resize(std::max<std::size_t>(left.size() + 2, 30), ' ');
    out << left << o.help;
    // One default: the help's own words when it gives them, else the value.
    if (!o.default_value.empty() && o.help.find("(default") == std::string::npos)
      out << " (default " << o.default_value << ")";
    if (o.kind != Kind::kText) {
      char range[96];
      std::snprintf(range, sizeof range, o.kind == Kind::kInteger ? " [%.0f..%.0f]" : " [%g..%g]",
                    o.lo, o.hi);
      out << range;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace taut::util

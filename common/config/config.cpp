#include "common/config/config.hpp"

#include "common/util/data_path.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "common/util/text.hpp"

namespace taut::config {

namespace {
std::string join_lines(const std::vector<std::string>& problems, std::size_t more) {
  std::string out;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (i) out += '\n';
    out += problems[i];
  }
  if (more > 0) out += "\nand " + std::to_string(more) + " more problems";
  return out;
}

std::string shown(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}
}  // namespace

ConfigError::ConfigError(std::vector<std::string> problems, std::size_t more)
    : std::runtime_error(join_lines(problems, more)), problems_(std::move(problems)), more_(more) {}

int Source::line_of(std::string_view path) const {
  // Fall back to the closest enclosing section that has a line.
  std::string p(path);
  while (true) {
    auto it = lines.find(p);
    if (it != lines.end()) return it->second;
    const auto dot = p.find_last_of(".[");
    if (dot == std::string::npos) return 1;
    p.resize(dot);
  }
}

void LoadState::problem(int line, std::string_view path, std::string_view message) {
  if (full()) {
    ++more;
    return;
  }
  std::string s = source.file + ":" + std::to_string(line) + ": ";
  if (!path.empty()) {
    s += path;
    s += ": ";
  }
  s += message;
  problems.push_back(std::move(s));
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string describe_number(double min, double max) {
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max)
    return "a number in [" + format_number(min) + ", " + format_number(max) + "]";
  if (has_min) return "a number >= " + format_number(min);
  if (has_max) return "a number <= " + format_number(max);
  return "a number";
}

std::string describe_integer(std::int64_t min, std::int64_t max) {
  return "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
}

std::string describe_choice(const std::vector<std::string>& choices) {
  return "one of: " + util::join(choices, ", ");
}

Loader::Loader(YAML::Node map, std::string prefix, LoadState* state)
    : map_(std::move(map)), prefix_(std::move(prefix)), state_(state) {
  if (!prefix_.empty()) state_->source.lines.emplace(prefix_, line(map_));
}

std::string Loader::path(std::string_view key) const {
  if (prefix_.empty()) return std::string(key);
  return prefix_ + "." + std::string(key);
}

int Loader::line(const YAML::Node& n) { return n.Mark().line + 1; }

bool Loader::present(std::string_view key, std::string_view /*doc*/) {
  for (auto it = map_.begin(); it != map_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;  // find() asks it
  }
  asked_.emplace_back(key);  // a known key, not given
  return false;
}

YAML::Node Loader::find(std::string_view key, std::string_view expected) {
  asked_.emplace_back(key);
  // Iterate rather than map_[key]: the key's own line is what messages should name (an
  // empty value's mark is the next token's), and duplicates are reported by finish().
  for (auto it = map_.begin(); it != map_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      state_->source.lines[path(key)] = line(it->first);
      return it->second;
    }
  }
  state_->problem(line(map_), path(key), "missing key; expected " + std::string(expected));
  return YAML::Node(YAML::NodeType::Undefined);
}

void Loader::wrong(const YAML::Node& n, std::string_view key, std::string_view expected) {
  state_->problem(state_->source.line_of(path(key)), path(key),
                  "expected " + std::string(expected) + ", got " + shown(n));
}

namespace {
// A finite number written in full ("1e3", "+2.5"); false for anything else.
bool parse_number(const YAML::Node& n, double& v) {
  if (!n.IsScalar()) return false;
  const std::string& s = n.Scalar();
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (!s.empty() && *first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, last, v);
  return ec == std::errc() && ptr == last && first != last && std::isfinite(v);
}
}  // namespace

void Loader::number(std::string_view key, double& out, double min, double max,
                    std::string_view /*doc*/) {
  const std::string expected = describe_number(min, max);
  YAML::Node n = find(key, expected);
  if (!n) return;
  double v = 0.0;
  const bool ok = parse_number(n, v);
  if (!ok || v < min || v > max) {
    wrong(n, key, expected);
    return;
  }
  out = v;
}

void Loader::integer_impl(std::string_view key, std::int64_t& out, std::int64_t min,
                          std::int64_t max, std::string_view /*doc*/) {
  const std::string expected = describe_integer(min, max);
  YAML::Node n = find(key, expected);
  if (!n) return;
  std::int64_t v = 0;
  bool ok = n.IsScalar();
  if (ok) {
    const std::string& s = n.Scalar();
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    ok = ec == std::errc() && ptr == s.data() + s.size();
  }
  if (!ok || v < min || v > max) {
    wrong(n, key, expected);
    return;
  }
  out = v;
}

void Loader::flag(std::string_view key, bool& out, std::string_view /*doc*/) {
  YAML::Node n = find(key, "true or false");
  if (!n) return;
  if (n.IsScalar() && (n.Scalar() == "true" || n.Scalar() == "false")) {
    out = n.Scalar() == "true";
    return;
  }
  wrong(n, key, "true or false");
}

void Loader::text(std::string_view key, std::string& out, std::string_view /*doc*/) {
  YAML::Node n = find(key, "a string");
  if (!n) return;
  if (!n.IsScalar()) {
    wrong(n, key, "a string");
    return;
  }
  out = n.Scalar();
}

void Loader::file(std::string_view key, std::string& out, std::string_view doc) {
  const std::size_t problems = state_->problems.size() + state_->more;
  text(key, out, doc);
  if (state_->problems.size() + state_->more != problems || out.empty()) return;
  const std::string named = out;
  const int at = state_->source.line_of(path(key));
  try {
    const std::string found = util::find_data_file(named, state_->source.file);
    if (const std::string why = check_regular_file(found); !why.empty()) {
      state_->problem(at, path(key), "'" + named + "' " + why);
      return;
    }
    out = found;
  } catch (const std::runtime_error& e) {
    std::string why = e.what();
    if (why.rfind(named + ": ", 0) == 0) why.erase(0, named.size() + 2);
    state_->problem(at, path(key), "'" + named + "': " + why);
  }
}

void Loader::choice(std::string_view key, std::string& out, const std::vector<std::string>& choices,
                    std::string_view /*doc*/) {
  const std::string expected = describe_choice(choices);
  YAML::Node n = find(key, expected);
  if (!n) return;
  if (n.IsScalar()) {
    for (const auto& c : choices) {
      if (c == n.Scalar()) {
        out = c;
        return;
      }
    }
  }
  wrong(n, key, expected);
}

void Loader::numbers(std::string_view key, std::vector<double>& out, std::size_t min_len,
                     std::size_t max_len, double min, double max, std::string_view /*doc*/) {
  const std::string expected = "a list of " + std::to_string(min_len) +
                               (max_len != min_len ? " to " + std::to_string(max_len) : "") +
                               " numbers, each " + describe_number(min, max).substr(2);
  YAML::Node n = find(key, expected);
  if (!n) return;
  if (!n.IsSequence() || n.size() < min_len || n.size() > max_len) {
    wrong(n, key, expected);
    return;
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    const bool ok = parse_number(n[i], v);
    if (!ok || v < min || v > max) {
      state_->problem(line(n[i]), path(key) + "[" + std::to_string(i) + "]",
                      "expected " + describe_number(min, max) + ", got " + shown(n[i]));
      return;
    }
    values.push_back(v);
  }
  out = std::move(values);
}

namespace {
// "[a, b] pair", "[a, b, c] triple"
std::string tuple_name(std::size_t n) {
  return n == 2 ? "[a, b] pair" : n == 3 ? "[a, b, c] triple" : std::to_string(n) + "-tuple";
}
}  // namespace

template <std::size_t N>
void Loader::tuples(std::string_view key, std::vector<std::array<double, N>>& out,
                    std::size_t min_len, std::size_t max_len, double min, double max,
                    std::string_view /*doc*/) {
  const std::string expected = "a list of " + std::to_string(min_len) + " to " +
                               std::to_string(max_len) + " " + tuple_name(N) + "s, each " +
                               describe_number(min, max).substr(2);
  YAML::Node n = find(key, expected);
  if (!n) return;
  if (!n.IsSequence() || n.size() < min_len || n.size() > max_len) {
    wrong(n, key, expected);
    return;
  }
  std::vector<std::array<double, N>> values;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string at = path(key) + "[" + std::to_string(i) + "]";
    state_->source.lines[at] = line(n[i]);
    if (!n[i].IsSequence() || n[i].size() != N) {
      state_->problem(line(n[i]), at, "expected an " + tuple_name(N) + ", got " + shown(n[i]));
      return;
    }
    std::array<double, N> pt{};
    for (std::size_t j = 0; j < N; ++j) {
      if (!parse_number(n[i][j], pt[j]) || pt[j] < min || pt[j] > max) {
        state_->problem(line(n[i][j]), at,
                        "expected " + describe_number(min, max) + ", got " + shown(n[i][j]));
        return;
      }
    }
    values.push_back(pt);
  }
  out = std::move(values);
}
template void Loader::tuples<2>(std::string_view, std::vector<std::array<double, 2>>&, std::size_t,
                                std::size_t, double, double, std::string_view);
template void Loader::tuples<3>(std::string_view, std::vector<std::array<double, 3>>&, std::size_t,
                                std::size_t, double, double, std::string_view);

void Loader::finish() {
  std::map<std::string, int> first_line;
  for (auto it = map_.begin(); it != map_.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (auto [at, fresh] = first_line.emplace(k, line(it->first)); !fresh) {
      state_->problem(line(it->first), path(k),
                      "duplicate key (first at line " + std::to_string(at->second) + ")");
      continue;
    }
    bool known = false;
    for (const auto& a : asked_) known = known || a == k;
    if (known) continue;
    if (state_->full()) {  // counted only: no hint is computed for what is not shown
      state_->problem(0, "", "");
      continue;
    }
    std::string msg = "unknown key";
    const std::string hint = util::closest(k, asked_);
    if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
    msg += "; known keys here: " + util::join(asked_, ", ");
    state_->problem(line(it->first), path(k), msg);
  }
}

void ExamplePrinter::comment(std::string_view doc) {
  if (!doc.empty()) out_ << pad() << "# " << doc << "\n";
}

void ExamplePrinter::line(std::string_view key, const std::string& value, std::string_view doc,
                          const std::string& expected) {
  out_ << pad() << key << ": " << value << "  # ";
  if (!doc.empty()) out_ << doc << "; ";
  out_ << expected << "\n";
}

void ExamplePrinter::number(std::string_view key, double& v, double min, double max,
                            std::string_view doc) {
  line(key, format_number(v), doc, describe_number(min, max));
}

void ExamplePrinter::flag(std::string_view key, bool& v, std::string_view doc) {
  line(key, v ? "true" : "false", doc, "true or false");
}

void ExamplePrinter::text(std::string_view key, std::string& v, std::string_view doc) {
  // YAML's double-quoted style: a backslash, a quote and control characters escaped, so any
  // value reads back as written.
  std::string q = "\"";
  for (const char ch : v) {
    if (ch == '"' || ch == '\\') {
      q += '\\';
      q += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", static_cast<unsigned char>(ch));
      q += b;
    } else {
      q += ch;
    }
  }
  line(key, q + "\"", doc, "a string");
}

void ExamplePrinter::choice(std::string_view key, std::string& v,
                            const std::vector<std::string>& choices, std::string_view doc) {
  line(key, v, doc, describe_choice(choices));
}

void ExamplePrinter::numbers(std::string_view key, std::vector<double>& v, std::size_t min_len,
                             std::size_t max_len, double min, double max, std::string_view doc) {
  std::string value = "[";
  for (std::size_t i = 0; i < v.size(); ++i) value += (i ? ", " : "") + format_number(v[i]);
  value += "]";
  line(key, value, doc,
       std::to_string(min_len) + (max_len != min_len ? " to " + std::to_string(max_len) : "") +
           " numbers, each " + describe_number(min, max).substr(2));
}

template <std::size_t N>
void ExamplePrinter::tuples(std::string_view key, std::vector<std::array<double, N>>& v,
                            std::size_t min_len, std::size_t max_len, double min, double max,
                            std::string_view doc) {
  std::string value = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    value += i ? ", [" : "[";
    for (std::size_t j = 0; j < N; ++j) value += (j ? ", " : "") + format_number(v[i][j]);
    value += "]";
  }
  value += "]";
  line(key, value, doc,
       std::to_string(min_len) + " to " + std::to_string(max_len) + " " + tuple_name(N) +
           "s, each " + describe_number(min, max).substr(2));
}
template void ExamplePrinter::tuples<2>(std::string_view, std::vector<std::array<double, 2>>&,
                                        std::size_t, std::size_t, double, double, std::string_view);
template void ExamplePrinter::tuples<3>(std::string_view, std::vector<std::array<double, 3>>&,
                                        std::size_t, std::size_t, double, double, std::string_view);

std::string ExamplePrinter::dash_item(const std::string& body) const {
  // Mark the first key line of a list item with "- ", two columns left of its keys.
  std::string out;
  bool marked = false;
  std::size_t start = 0;
  const std::string inner_pad(static_cast<std::size_t>(indent_) + 4, ' ');
  while (start < body.size()) {
    std::size_t end = body.find('\n', start);
    if (end == std::string::npos) end = body.size();
    std::string ln = body.substr(start, end - start);
    const auto text_at = ln.find_first_not_of(' ');
    if (!marked && text_at != std::string::npos && ln[text_at] != '#' &&
        ln.compare(0, inner_pad.size(), inner_pad) == 0) {
      ln = pad() + "  - " + ln.substr(inner_pad.size());
      marked = true;
    }
    out += ln + "\n";
    start = end + 1;
  }
  return out;
}

namespace {
// The 1-based line of a "---" document marker that follows content, or 0.
int second_document_line(const std::string& text) {
  bool content = false;
  int line = 0;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view l(text.data() + at, end - at);
    ++line;
    const bool marker =
        l.rfind("---", 0) == 0 && (l.size() == 3 || l[3] == ' ' || l[3] == '\t' || l[3] == '\r');
    if (marker && content) return line;
    const auto first = l.find_first_not_of(" \t\r");
    if (!marker && first != std::string_view::npos && l[first] != '#' && l[first] != '%')
      content = true;
    at = end + 1;
  }
  return 0;
}
}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::string& file_name) {
  try {
    // Not YAML::LoadAll: yaml-cpp 0.7's loops forever on some malformed text (found by
    // tests/fuzz; the input is in its corpus). A "---" after content starts a second
    // document.
    if (const int line = second_document_line(text); line > 0) {
      throw ConfigError(
          {file_name + ":" + std::to_string(line) + ": a second YAML document: a file holds one"});
    }
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError({file_name + ":" + std::to_string(e.mark.line + 1) + ":" +
                       std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg});
  }
}

std::string check_regular_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::string("cannot read it: ") + std::strerror(errno);
  if (S_ISDIR(st.st_mode)) return "is a directory, not a file";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO, not a regular file";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is a device, not a regular file";
  if (S_ISSOCK(st.st_mode)) return "is a socket, not a regular file";
  if (!S_ISREG(st.st_mode)) return "is not a regular file";
  if (static_cast<std::size_t>(st.st_size) > kMaxFileBytes) {
    return "is " + std::to_string(st.st_size) + " bytes, above the limit of " +
           std::to_string(kMaxFileBytes) + " bytes (4 MiB)";
  }
  return "";
}

YAML::Node parse_yaml_file(const std::string& path) {
  // Checked before opening: opening a FIFO would block, and /dev/zero never ends.
  if (const std::string why = check_regular_file(path); !why.empty()) {
    throw ConfigError({path + ": " + why});
  }
  std::ifstream in(path);
  if (!in) throw ConfigError({path + ": cannot open the file for reading"});
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_yaml(ss.str(), path);
}

}  // namespace taut::config

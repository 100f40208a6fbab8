#include "common/security/xml.hpp"

#include <cctype>

namespace taut::security::xml {
namespace {

std::string escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void write_element(const Element& e, int depth, std::string& out) {
  const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
  out += indent + "<" + e.name;
  for (const auto& [key, value] : e.attributes) out += " " + key + "=\"" + escape(value) + "\"";
  if (e.children.empty() && e.text.empty()) {
    out += "/>\n";
    return;
  }
  out += ">";
  if (e.children.empty()) {
    out += escape(e.text) + "</" + e.name + ">\n";
    return;
  }
  out += "\n";
  for (const auto& c : e.children) write_element(c, depth + 1, out);
  out += indent + "</" + e.name + ">\n";
}

class Reader {
 public:
  explicit Reader(std::string_view text) : s_(text) {}

  Element document() {
    skip_misc();
    if (!at("<")) fail("expected the root element");
    Element root = element();
    skip_misc();
    if (pos_ != s_.size()) fail("unexpected content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    int line = 1;
    for (std::size_t i = 0; i < pos_ && i < s_.size(); ++i) line += s_[i] == '\n';
    throw ParseError("line " + std::to_string(line) + ": " + what);
  }
  bool at(std::string_view token) const { return s_.substr(pos_, token.size()) == token; }
  void skip_space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  void skip_past(std::string_view end, const char* what) {
    const auto e = s_.find(end, pos_);
    if (e == std::string_view::npos) fail(std::string("unterminated ") + what);
    pos_ = e + end.size();
  }
  // Whitespace, comments and processing instructions (the XML declaration).
  void skip_misc() {
    for (;;) {
      skip_space();
      if (at("<!--")) {
        skip_past("-->", "comment");
      } else if (at("<?")) {
        skip_past("?>", "processing instruction");
      } else {
        return;
      }
    }
  }
  std::string name() {
    const std::size_t start = pos_;
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
          c == ':') {
        ++pos_;
      } else {
        break;
      }
    }
    if (pos_ == start) fail("expected a name");
    return std::string(s_.substr(start, pos_ - start));
  }
  std::string unescape(std::string_view raw) const {
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] != '&') {
        out += raw[i];
        continue;
      }
      const auto end = raw.find(';', i);
      if (end == std::string_view::npos) fail("unterminated entity");
      const auto entity = raw.substr(i + 1, end - i - 1);
      if (entity == "amp")
        out += '&';
      else if (entity == "lt")
        out += '<';
      else if (entity == "gt")
        out += '>';
      else if (entity == "quot")
        out += '"';
      else if (entity == "apos")
        out += '\'';
      else
        fail("unknown entity &" + std::string(entity) + ";");
      i = end;
    }
    return out;
  }
  Element element() {
    ++pos_;  // '<'
    Element e;
    e.name = name();
    for (;;) {
      skip_space();
      if (at("/>")) {
        pos_ += 2;
        return e;
      }
      if (at(">")) {
        ++pos_;
        break;
      }
      std::string key = name();
      skip_space();
      if (!at("=")) fail("expected '=' after attribute " + key);
      ++pos_;
      skip_space();
      if (pos_ >= s_.size() || (s_[pos_] != '"' && s_[pos_] != '\'')) {
        fail("expected a quoted value of attribute " + key);
      }
      const char quote = s_[pos_++];
      const auto end = s_.find(quote, pos_);
      if (end == std::string_view::npos) fail("unterminated value of attribute " + key);
      e.attributes.emplace_back(std::move(key), unescape(s_.substr(pos_, end - pos_)));
      pos_ = end + 1;
    }
    std::string text;
    for (;;) {
      if (pos_ >= s_.size()) fail("element <" + e.name + "> is not closed");
      if (at("</")) {
        pos_ += 2;
        const std::string closing = name();
        if (closing != e.name) fail("</" + closing + "> closes <" + e.name + ">");
        skip_space();
        if (!at(">")) fail("expected '>'");
        ++pos_;
        break;
      }
      if (at("<!--")) {
        skip_past("-->", "comment");
      } else if (at("<![CDATA[") || at("<!")) {
        fail("CDATA and declarations are not read");
      } else if (at("<")) {
        e.children.push_back(element());
      } else {
        const auto next = s_.find('<', pos_);
        const auto end = next == std::string_view::npos ? s_.size() : next;
        text += unescape(s_.substr(pos_, end - pos_));
        pos_ = end;
      }
    }
    const auto first = text.find_first_not_of(" \t\r\n");
    const auto last = text.find_last_not_of(" \t\r\n");
    if (first != std::string::npos) e.text = text.substr(first, last - first + 1);
    return e;
  }

  std::string_view s_;
  std::size_t pos_ = 0;
};

}  // namespace

Element& Element::add(std::string child_name, std::string child_text) {
  children.emplace_back(std::move(child_name), std::move(child_text));
  return children.back();
}

const Element* Element::child(std::string_view child_name) const {
  for (const auto& c : children) {
    if (c.name == child_name) return &c;
  }
  return nullptr;
}

std::vector<const Element*> Element::children_named(std::string_view child_name) const {
  std::vector<const Element*> out;
  for (const auto& c : children) {
    if (c.name == child_name) out.push_back(&c);
  }
  return out;
}

std::string write(const Element& root) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  write_element(root, 0, out);
  return out;
}

Element parse(std::string_view text) { return Reader(text).document(); }

}  // namespace taut::security::xml

#pragma once
// A very small XML element tree for the governance and permissions documents: written by its
// own writer (escaped, indented), read back by a reader that takes what the writer writes and
// well-formed documents like it (elements, attributes, text, comments, the XML declaration;
// no DTD, no CDATA). Not a general XML parser, and it need not be: the documents the security
// library reads are the ones it signed.

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace taut::security::xml {

struct Element {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string text;  // character data of a leaf (trimmed when read)
  std::vector<Element> children;

  Element() = default;
  explicit Element(std::string n, std::string t = "") : name(std::move(n)), text(std::move(t)) {}
  // Appends a child and returns it, for building a tree in the order it is written.
  Element& add(std::string child_name, std::string child_text = "");

  // The first child of that name, or nullptr.
  const Element* child(std::string_view child_name) const;
  std::vector<const Element*> children_named(std::string_view child_name) const;
};

// `<?xml version="1.0" encoding="UTF-8"?>` and the tree, two spaces an indent level, "\n" line
// ends.
std::string write(const Element& root);

class ParseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// The document's root element; ParseError "line N: what was expected".
Element parse(std::string_view text);

}  // namespace taut::security::xml

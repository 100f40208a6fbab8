#include "common/recording/idl_schemas.hpp"

#include <stdexcept>
#include <utility>

namespace taut::recording {

namespace {
struct IdlFile {
  std::string_view name, text;
};
// Every idl/*.idl, embedded by CMake (cmake/TautEmbed.cmake).
constexpr IdlFile kIdlFiles[] = {
#include "idl_texts.inc"
};

std::string_view file_text(std::string_view name) {
  for (const auto& f : kIdlFiles) {
    if (f.name == name) return f.text;
  }
  throw std::invalid_argument("no IDL file " + std::string(name));
}

// `text` with each `#include "X"` line replaced by X's text (once; IDL has no include guards).
std::string expand(std::string_view text, std::string& seen) {
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(at, end - at);
    constexpr std::string_view kInclude = "#include \"";
    if (line.substr(0, kInclude.size()) == kInclude) {
      const std::string_view inc =
          line.substr(kInclude.size(), line.find('"', kInclude.size()) - kInclude.size());
      if (seen.find("|" + std::string(inc) + "|") == std::string::npos) {
        seen += "|" + std::string(inc) + "|";
        out += expand(file_text(inc), seen);
      }
    } else {
      out.append(line);
      out += '\n';
    }
    at = end + 1;
  }
  return out;
}
}  // namespace

std::string omgidl_schema(std::string_view type_name) {
  const auto sep = type_name.rfind("::");
  const std::string structure =
      "struct " +
      std::string(sep == std::string_view::npos ? type_name : type_name.substr(sep + 2));
  for (const auto& f : kIdlFiles) {
    const auto at = f.text.find(structure);
    if (at == std::string_view::npos) continue;
    const char after = at + structure.size() < f.text.size() ? f.text[at + structure.size()] : ' ';
    if (after != ' ' && after != '{' && after != '\n') continue;  // "struct Foo" in "struct FooBar"
    std::string seen = "|" + std::string(f.name) + "|";
    return expand(f.text, seen);
  }
  throw std::invalid_argument("no IDL in idl/ defines " + std::string(type_name));
}

}  // namespace taut::recording

#include "tools/bridge/web_files.hpp"

#include <string_view>

namespace taut::bridge {

namespace {
struct WebFile {
  const char* path;
  std::string_view body;
};
constexpr WebFile kFiles[] = {
#include "web_files.inc"
};

std::string content_type(std::string_view path) {
  if (path.ends_with(".html")) return "text/html; charset=utf-8";
  if (path.ends_with(".js")) return "text/javascript; charset=utf-8";
  if (path.ends_with(".css")) return "text/css; charset=utf-8";
  return "application/octet-stream";
}
}  // namespace

std::map<std::string, foxglove::StaticFile> web_files() {
  std::map<std::string, foxglove::StaticFile> out;
  for (const WebFile& f : kFiles) {
    out[f.path] = {content_type(f.path), f.body};
    if (std::string_view(f.path) == "/index.html") out["/"] = {content_type(f.path), f.body};
  }
  return out;
}

}  // namespace taut::bridge

#pragma once
// The live page (tools/bridge/web), embedded in the binary: no file to install, no CDN.
#include <map>
#include <string>

#include "common/foxglove/server.hpp"

namespace taut::bridge {

// HTTP path -> file: "/" and "/index.html" are the page, "/map.js" its script.
std::map<std::string, foxglove::StaticFile> web_files();

}  // namespace taut::bridge

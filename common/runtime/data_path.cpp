#include "common/runtime/data_path.hpp"

#include <filesystem>
#include <stdexcept>

namespace taut::runtime {

std::string find_data_file(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.is_absolute()) {
    if (fs::exists(p)) return path;
    throw std::runtime_error(path + ": no such file");
  }
  const fs::path here = fs::current_path() / p;
  if (fs::exists(here)) return here.string();
  const fs::path source = fs::path(TAUT_SOURCE_DIR) / p;
  if (fs::exists(source)) return source.string();
  const std::string a = here.parent_path().string(), b = source.parent_path().string();
  throw std::runtime_error(path + ": no such file (looked in " + a + (a == b ? "" : " and " + b) +
                           ")");
}

}  // namespace taut::runtime

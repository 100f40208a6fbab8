#include "common/util/data_path.hpp"

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace taut::util {

namespace fs = std::filesystem;

std::string exe_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec || !exe.has_parent_path() ? "." : exe.parent_path().string();
}

std::string data_dir() {
  std::error_code ec;
  const fs::path dir = fs::path(exe_dir()).parent_path() / "share" / "taut";
  return fs::is_directory(dir, ec) ? fs::weakly_canonical(dir, ec).string() : "";
}

std::string find_data_file(const std::string& path, const std::string& referrer) {
  const fs::path p(path);
  if (path.empty()) throw std::runtime_error("no file named");
  if (p.is_absolute()) {
    if (fs::exists(p)) return path;
    throw std::runtime_error(path + ": no such file");
  }
  std::vector<fs::path> candidates{fs::current_path() / p};
  if (!referrer.empty()) candidates.push_back(fs::path(referrer).parent_path() / p);
  if (const std::string data = data_dir(); !data.empty()) {
    auto it = p.begin();
    const bool under_deploy = it != p.end() && *it == "deploy";
    fs::path rest;
    for (it = under_deploy ? std::next(it) : p.begin(); it != p.end(); ++it) rest /= *it;
    candidates.push_back(fs::path(data) / rest);
  }
  for (const auto& c : candidates) {
    if (fs::exists(c)) return c.lexically_normal().string();
  }
  std::string looked;
  for (const auto& c : candidates) {
    looked += (looked.empty() ? "" : ", ") + c.parent_path().lexically_normal().string();
  }
  throw std::runtime_error(path + ": no such file (looked in " + looked + ")");
}

}  // namespace taut::util

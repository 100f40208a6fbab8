#include "common/scenario/mission.hpp"

#include <sys/stat.h>

#include "common/config/config.hpp"

namespace taut::scenario {

namespace {
bool exists(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0;
}
}  // namespace

Mission load_mission(const std::string& path) {
  Mission m;
  config::Source source;
  m.params = config::load_file<MissionParams>(path, &source);
  m.file = path;
  // The scenario: as given, from the working directory, else next to the mission's checkout.
  std::string file = m.params.scenario;
  if (!file.empty() && file.front() != '/' && !exists(file)) {
    const auto slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
    for (const std::string& c : {dir + "/" + file, dir + "/../../" + file}) {
      if (exists(c)) {
        file = c;
        break;
      }
    }
  }
  if (!exists(file)) {
    throw config::ConfigError({path + ":" + std::to_string(source.line_of("scenario")) +
                               ": scenario: no such file '" + m.params.scenario + "'"});
  }
  m.scenario_file = file;
  m.scenario = load_scenario(file);
  return m;
}

}  // namespace taut::scenario

#include "common/scenario/mission.hpp"

#include <stdexcept>

#include "common/config/config.hpp"
#include "common/util/data_path.hpp"

namespace taut::scenario {

bool is_plain_name(std::string_view name) {
  if (name.empty() || name == "." || name == ".." || name.size() > 200) return false;
  for (const char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '_' || ch == '.' || ch == '-';
    if (!ok) return false;
  }
  return true;
}

Mission load_mission(const std::string& path) {
  Mission m;
  config::Source source;
  m.params = config::load_file<MissionParams>(path, &source);
  m.file = path;
  // The scenario: from the working directory, beside the mission, else in Taut's data.
  std::string file;
  try {
    file = util::find_data_file(m.params.scenario, path);
  } catch (const std::runtime_error& e) {
    throw config::ConfigError(
        {path + ":" + std::to_string(source.line_of("scenario")) + ": scenario: " + e.what()});
  }
  m.scenario_file = file;
  m.scenario = load_scenario(file);
  return m;
}

}  // namespace taut::scenario

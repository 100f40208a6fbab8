#pragma once
#include <string>
#include <vector>

// The command line: each command parses its arguments and calls the harness (tools/harness:
// flying missions, live and simulated), the analysis (common/analysis: summaries and plots) and
// the recordings (common/recording).
namespace taut::cli {

// Each returns the process exit code: 0 ok, 1 nothing observed in time, 2 usage error.
int topic_list(const std::vector<std::string>& args);
int topic_echo(const std::vector<std::string>& args);
int topic_hz(const std::vector<std::string>& args);
int health(const std::vector<std::string>& args);
int plan(const std::vector<std::string>& args);
int goal(const std::vector<std::string>& args);
int contact(const std::vector<std::string>& args);
int launch_system(const std::vector<std::string>& args);
int run_mission(const std::vector<std::string>& args);
int plot_run(const std::vector<std::string>& args);
int export_run(const std::vector<std::string>& args);
int replay_run(const std::vector<std::string>& args);
int scenario_random(const std::vector<std::string>& args);
int soak(const std::vector<std::string>& args);
int sim_mission(const std::vector<std::string>& args);
// taut security init|issue|check (common/security).
int security(const std::vector<std::string>& args);
// taut bridge: Foxglove WebSocket server and live page (tools/bridge).
int bridge_run(const std::vector<std::string>& args);

}  // namespace taut::cli

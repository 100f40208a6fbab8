// taut: the Taut command line.
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common/config/config.hpp"
#include "common/runtime/signals.hpp"
#include "common/util/args.hpp"

namespace {
constexpr const char* kUsage = R"(usage: taut COMMAND [options]

Monitoring (run from any machine on the DDS domain; every command takes --domain N and --help):
  taut topic list              topics and types on the domain, with writer and reader counts
  taut topic echo TOPIC        print samples as readable text or JSON lines (--json)
  taut topic hz TOPIC          receive rate with min, max and standard deviation of the period
  taut health                  a table of every component's Health sample
  taut bridge                  the mission live: a map page at http://127.0.0.1:8765/ and
                               every topic and the scene for Foxglove (ws://127.0.0.1:8765)

Running a system:
  taut run MISSION.yaml        fly a mission with every component on this machine; records
                               every sample, writes a summary and plots into a run folder
  taut sim MISSION.yaml        the same mission in one process, no DDS, deterministic, fast
  taut soak --minutes N        fly a mission back to back; deadline misses, ping age, outcomes
  taut plot RUN                redraw a run folder's plots and summary from its recording
  taut export RUN --topic T    one topic of a recording as CSV (--csv) or JSON lines (--json)
  taut replay RUN              republish a recording on a DDS domain with its recorded timing
  taut launch FILE             start this machine's processes of a system description (YAML),
                               restart crashed ones, stop all on SIGINT/SIGTERM

Planning:
  taut plan --scenario FILE    plan once on a scenario's obstacles, treated as fully known
  taut scenario random         write a random obstacle field (seeded) as a scenario file
  taut goal --to X,Y           publish a MissionGoal on the domain (kept for late joiners)
  taut contact ID --at N,E     publish a moving obstacle on taut/contacts, again every second

Security (DDS Security: authentication, access control, encryption):
  taut security init DIR       a CA, every role's identity and signed permissions, the
                               signed governance (DIR/private must never go to the vehicle)
  taut security issue DIR ROLE a new key, certificate and permissions for one role
  taut security check DIR      check every file, and who may publish and subscribe what

Components are separate binaries: taut-sonar, taut-modeller, taut-planner, taut-autopilot,
taut-vehicle (each with --help).
)";
constexpr const char* kTopicUsage = R"(usage: taut topic SUBCOMMAND [options]
  taut topic list              topics and types on the domain, with writer and reader counts
  taut topic echo TOPIC        print samples as readable text or JSON lines (--json)
  taut topic hz TOPIC          receive rate with min, max and standard deviation of the period
Each takes --domain N and --help.
)";

bool is_help(const std::string& a) { return a == "--help" || a == "-h" || a == "help"; }

int dispatch(const std::vector<std::string>& args) {
  if (args.empty() || is_help(args[0])) {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::string cmd = args[0];
  if (cmd == "topic") {
    if (args.size() < 2 || is_help(args[1])) {
      (args.size() < 2 ? std::cerr : std::cout) << kTopicUsage;
      return args.size() < 2 ? 2 : 0;
    }
    const std::string sub = args[1];
    std::vector<std::string> rest(args.begin() + 2, args.end());
    if (sub == "list") return taut::cli::topic_list(rest);
    if (sub == "echo") return taut::cli::topic_echo(rest);
    if (sub == "hz") return taut::cli::topic_hz(rest);
    std::fprintf(stderr, "taut topic: unknown subcommand '%s' (expected list, echo or hz)\n",
                 sub.c_str());
    return 2;
  }
  if (cmd == "health") return taut::cli::health({args.begin() + 1, args.end()});
  if (cmd == "plan") return taut::cli::plan({args.begin() + 1, args.end()});
  if (cmd == "goal") return taut::cli::goal({args.begin() + 1, args.end()});
  if (cmd == "contact") return taut::cli::contact({args.begin() + 1, args.end()});
  if (cmd == "launch") return taut::cli::launch_system({args.begin() + 1, args.end()});
  if (cmd == "run") return taut::cli::run_mission({args.begin() + 1, args.end()});
  if (cmd == "plot") return taut::cli::plot_run({args.begin() + 1, args.end()});
  if (cmd == "export") return taut::cli::export_run({args.begin() + 1, args.end()});
  if (cmd == "scenario") {
    if (args.size() >= 2 && is_help(args[1])) {
      std::cout
          << "usage: taut scenario random [options]: write a random obstacle field (seeded) as a "
             "scenario file (taut scenario random --help for its options)\n";
      return 0;
    }
    if (args.size() < 2 || args[1] != "random") {
      std::fprintf(stderr, "taut scenario: expected 'random'\n");
      return 2;
    }
    return taut::cli::scenario_random({args.begin() + 2, args.end()});
  }
  if (cmd == "sim") return taut::cli::sim_mission({args.begin() + 1, args.end()});
  if (cmd == "soak") return taut::cli::soak({args.begin() + 1, args.end()});
  if (cmd == "replay") return taut::cli::replay_run({args.begin() + 1, args.end()});
  if (cmd == "bridge") return taut::cli::bridge_run({args.begin() + 1, args.end()});
  if (cmd == "security") return taut::cli::security({args.begin() + 1, args.end()});
  std::fprintf(stderr, "taut: unknown command '%s'\n%s", cmd.c_str(), kUsage);
  return 2;
}
}  // namespace

// Bad input is exit 2 with what was wrong, never an abort: commands check their options and
// files, and whatever still escapes one is reported here.
int main(int argc, char** argv) {
  taut::runtime::StopSignal::install();
  const std::vector<std::string> args(argv + 1, argv + argc);
  const std::string cmd = args.empty() ? "" : args[0];
  try {
    return dispatch(args);
  } catch (const taut::util::ArgError& e) {
    std::fprintf(stderr, "taut %s: %s\n", cmd.c_str(), e.what());
    return 2;
  } catch (const taut::config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut %s: error: %s\n", cmd.c_str(), e.what());
    return 1;
  }
}

// System tier: `taut launch` and `taut run` over the five real component processes and real
// DDS traffic, on a test-private domain, checked from their outputs, run folders and the
// process table.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "common/scenario/scenario.hpp"
#include "tests/support/process.hpp"

namespace taut::test {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& tag) {
  const fs::path p =
      fs::temp_directory_path() / ("taut-system-" + std::to_string(::getpid()) + "-" + tag);
  fs::remove_all(p);
  return p.string();
}

std::string mission(const std::string& name) {
  return std::string(TAUT_SOURCE_DIR) + "/deploy/missions/" + name + ".yaml";
}

// The number after "key": in `json`, searching from the first occurrence of `after` (if given).
double json_number(const std::string& json, const std::string& key, const std::string& after = "") {
  std::size_t from = 0;
  if (!after.empty()) {
    from = json.find("\"" + after + "\"");
    if (from == std::string::npos) ADD_FAILURE() << "no \"" << after << "\" in " << json;
  }
  const std::size_t at = json.find("\"" + key + "\":", from == std::string::npos ? 0 : from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no \"" << key << "\" in " << json;
    return -1;
  }
  return std::stod(json.substr(at + key.size() + 3));
}

// The topics of a Taut system; the data topics are those held lossless (Health writers keep only
// their last sample, so one the recorder missed cannot be repaired).
constexpr const char* kDataTopics[] = {"taut/vehicle_state", "taut/sonar_image",
                                       "taut/obstacle_map", "taut/planned_path",
                                       "taut/actuator_command"};
constexpr const char* kAllTopics[] = {
    "taut/vehicle_state",    "taut/sonar_image",  "taut/obstacle_map", "taut/planned_path",
    "taut/actuator_command", "taut/mission_goal", "taut/health"};

// Every data topic recorded (more than 100 samples), none missing by sequence number.
void expect_every_data_topic_recorded(const std::string& json) {
  for (const char* t : kDataTopics) {
    EXPECT_GT(json_number(json, "samples", t), 100) << t;
    EXPECT_EQ(json_number(json, "samples_missing_by_seq", t), 0) << t;
  }
}

std::string json_text(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\":\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(json, m, re) ? m[1].str() : std::string();
}

bool alive(int pid) { return pid > 0 && ::kill(pid, 0) == 0; }

// PIDs of processes whose command line contains `needle` (our children name their run folder).
std::vector<int> pids_with(const std::string& needle) {
  std::vector<int> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = slurp(e.path().string() + "/cmdline");
    std::replace(cmd.begin(), cmd.end(), '\0', ' ');
    if (cmd.find(needle) != std::string::npos && std::stoi(name) != ::getpid()) {
      out.push_back(std::stoi(name));
    }
  }
  return out;
}

// The pid from the launcher's "[NAME] -- started, pid N" line, the `nth` one (0-based).
int started_pid(const std::string& out, const std::string& name, int nth) {
  const std::regex re("\\[" + name + "\\] -- started, pid ([0-9]+)");
  int i = 0;
  for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator();
       ++it) {
    if (i++ == nth) return std::stoi((*it)[1].str());
  }
  return 0;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
}

std::string two_component_system(int domain) {
  return "name: test\ndomain: " + std::to_string(domain) +
         "\nqos_file: \"\"\nwarp: 1\nparticipant_profile: taut.participant\n"
         "security: \"\"\n"
         "discovery: {mode: simple, server_machine: \"\", server_address: 127.0.0.1, server_port: "
         "11811}\n"
         "restart: {backoff_initial_s: 0.2, backoff_max_s: 1, stable_after_s: 30, max_restarts: "
         "3}\n"
         "machines:\n  - name: here\n    components:\n"
         "      - {name: vehicle, program: taut-vehicle, config: \"\", args: \"\", restart: "
         "on-failure, nice: 0, rt_priority: 0}\n"
         "      - {name: autopilot, program: taut-autopilot, config: \"\", args: \"\", restart: "
         "on-failure, nice: 0, rt_priority: 0}\n";
}

TEST(Launch, RestartsAKilledProcessForwardsSigtermAndLeavesNothing) {
  const std::string dir = temp_dir("launch");
  fs::create_directories(dir);
  write(dir + "/system.yaml", two_component_system(private_domain(1)));
  const auto shm_before = shm_files();
  Process launch({bin("taut"), "launch", dir + "/system.yaml", "--log-dir", dir + "/logs"});
  ASSERT_TRUE(wait_until(
      [&] {
        return started_pid(launch.out(), "autopilot", 0) > 0 &&
               started_pid(launch.out(), "vehicle", 0) > 0;
      },
      10))
      << launch.out() << launch.err();
  const int vehicle = started_pid(launch.out(), "vehicle", 0);
  const int autopilot = started_pid(launch.out(), "autopilot", 0);
  // The components' own output is prefixed and captured.
  ASSERT_TRUE(wait_until([&] { return fs::exists(dir + "/logs/vehicle.log"); }, 5));

  ::kill(autopilot, SIGKILL);
  ASSERT_TRUE(wait_until([&] { return started_pid(launch.out(), "autopilot", 1) > 0; }, 10))
      << launch.out();
  EXPECT_NE(launch.out().find("[autopilot] -- killed by signal 9 (Killed); restart 1 in 0.20 s"),
            std::string::npos)
      << launch.out();
  const int autopilot2 = started_pid(launch.out(), "autopilot", 1);
  EXPECT_TRUE(alive(autopilot2));
  EXPECT_TRUE(alive(vehicle));
  const auto t0 = std::chrono::steady_clock::now();
  launch.signal(SIGTERM);
  const int rc = launch.wait(10);
  const double stop_s = since(t0);
  std::printf("[ measure ] taut launch stopped 2 processes in %.3f s after SIGTERM\n", stop_s);
  EXPECT_EQ(rc, 0) << launch.out() << launch.err();
  EXPECT_LT(stop_s, 2.0);
  EXPECT_FALSE(alive(vehicle));
  EXPECT_FALSE(alive(autopilot2));
  EXPECT_NE(launch.out().find("autopilot        starts 2, restarts 1"), std::string::npos)
      << launch.out();
  // The SIGKILLed autopilot's shared-memory files were removed by the launcher.
  EXPECT_EQ(test::left_shm_files(shm_before), std::vector<std::string>{}) << launch.out();
  fs::remove_all(dir);
}

// A fake service manager: the datagram socket systemd names in $NOTIFY_SOCKET for a
// Type=notify service (taut@.service), bound in `dir`.
class NotifySocket {
 public:
  explicit NotifySocket(const std::string& dir) : path_(dir + "/notify") {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path_.c_str());
    bound_ = fd_ >= 0 && ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~NotifySocket() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool bound() const { return bound_; }
  const std::string& path() const { return path_; }
  // The next message within `timeout_s`, "" if none came.
  std::string next(double timeout_s) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout_s * 1000)) != 1) return "";
    char buf[512];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
  }

 private:
  std::string path_;
  int fd_ = -1;
  bool bound_ = false;
};

// Under systemd the launcher says READY=1 only once every component it started has published
// Health from that very process, and STOPPING=1 when it stops. A component that never comes
// up holds readiness back.
TEST(Launch, TellsTheServiceManagerOnlyWhenEveryComponentIsUp) {
  const std::string dir = temp_dir("notify");
  fs::create_directories(dir);
  const int domain = private_domain(8);
  write(dir + "/system.yaml", two_component_system(domain));
  NotifySocket manager(dir);
  ASSERT_TRUE(manager.bound()) << manager.path();
  ::setenv("NOTIFY_SOCKET", manager.path().c_str(), 1);
  Process launch({bin("taut"), "launch", dir + "/system.yaml"});
  ::unsetenv("NOTIFY_SOCKET");
  const auto t0 = std::chrono::steady_clock::now();
  const std::string ready = manager.next(30);
  const double ready_s = since(t0);
  EXPECT_EQ(ready.rfind("READY=1\nSTATUS=2 components reporting Health after ", 0), 0u)
      << ready << "\n"
      << launch.out() << launch.err();
  std::printf("[ measure ] READY=1 %.2f s after taut launch started\n", ready_s);
  // Both are up by then, as a monitor sees them.
  const auto health = run({bin("taut"), "health", "--domain", std::to_string(domain), "--wait", "2",
                           "--expect", "taut-vehicle,taut-autopilot"},
                          10);
  EXPECT_EQ(health.code, 0) << health.out << health.err;
  launch.signal(SIGTERM);
  EXPECT_EQ(manager.next(10), "STOPPING=1");
  EXPECT_EQ(launch.wait(10), 0) << launch.out() << launch.err();

  // The autopilot refuses its command line and never publishes Health: no READY.
  std::string broken = two_component_system(private_domain(9));
  const std::string from = "program: taut-autopilot, config: \"\", args: \"\"";
  broken.replace(broken.find(from), from.size(),
                 "program: taut-autopilot, config: \"\", args: \"--no-such-option\"");
  write(dir + "/broken.yaml", broken);
  ::setenv("NOTIFY_SOCKET", manager.path().c_str(), 1);
  Process held({bin("taut"), "launch", dir + "/broken.yaml"});
  ::unsetenv("NOTIFY_SOCKET");
  ASSERT_TRUE(wait_until([&] { return started_pid(held.out(), "vehicle", 0) > 0; }, 10))
      << held.out();
  EXPECT_EQ(manager.next(2 * ready_s + 3), "") << held.out();
  held.signal(SIGTERM);
  EXPECT_EQ(manager.next(10), "STOPPING=1");
  held.wait(10);
}

TEST(Launch, BadSystemFileIsRefusedWithFileLineAndKey) {
  const std::string dir = temp_dir("badlaunch");
  fs::create_directories(dir);
  std::string text = two_component_system(private_domain(2));
  text.replace(text.find("warp: 1"), 7, "warp: fast");
  write(dir + "/system.yaml", text);
  const auto r = run({bin("taut"), "launch", dir + "/system.yaml"}, 10);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(dir + "/system.yaml:4: warp: expected a number"), std::string::npos)
      << r.err;
  // An unknown machine is named with the ones that exist.
  write(dir + "/system.yaml", two_component_system(private_domain(2)));
  const auto r2 = run({bin("taut"), "launch", dir + "/system.yaml", "--machine", "there"}, 10);
  EXPECT_EQ(r2.code, 2);
  EXPECT_NE(r2.err.find("no machine named 'there' (machines: here)"), std::string::npos) << r2.err;
  fs::remove_all(dir);
}

// The recorder stops taking samples for 50 s of sim time around the goal (at warp 8 its
// readers overflow: what the writers no longer hold is lost to the recording). The outcome
// comes from the vehicle, which judges the truth at every step and carries it latched in each
// state: still goal_reached, at the time it happened, and the summary says what was lost.
// Judged from the recorded states, as before, this run would have missed the goal disc.
TEST(Run, OutcomeHoldsWhenTheRecorderIsPausedAcrossTheGoal) {
  const std::string dir = temp_dir("paused");
  const auto r =
      run({bin("taut"), "run", mission("fig6a"), "--warp", "8", "--pause-recorder", "290,50",
           "--domain", std::to_string(private_domain(7)), "--out", dir, "--no-plots"},
          200);
  std::printf("%s", r.out.c_str());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string json = slurp(dir + "/summary.json");
  EXPECT_EQ(json_text(json, "outcome"), "goal_reached");
  const double t = json_number(json, "travel_time_s");
  std::printf(
      "[ measure ] recorder paused 290-340 s: travel time %.2f s, %g data samples missing\n", t,
      json_number(json, "samples_lost"));
  EXPECT_GT(t, 300.0);
  EXPECT_LT(t, 325.0)
      << "the end is when the vehicle reached the goal, not when the recorder heard of it";
  EXPECT_GT(json_number(json, "samples_lost"), 0) << "the pause cost the recording nothing?";
  EXPECT_NE(json.find("data samples missing from the recording"), std::string::npos) << json;
  EXPECT_NE(json.find("\"clearance_ok\":true"), std::string::npos) << json;
  EXPECT_TRUE(pids_with(dir).empty());
  fs::remove_all(dir);
}

// A warp under which a deadline would fall below the runtime's 5 ms is refused before
// anything starts, naming the limit; warp 16 once started five processes that exited and
// were restarted five times, and a summary of a flight that never began.
TEST(Run, WarpTheQosCannotRunAtIsRefusedBeforeAnythingStarts) {
  const std::string dir = temp_dir("warp16");
  const auto r = run({bin("taut"), "run", mission("fig6a"), "--warp", "16", "--domain",
                      std::to_string(private_domain(5)), "--out", dir},
                     30);
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--warp 16 is above 15"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'taut.vehicle_state': deadline 0.075 s would be 4.69 ms"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_TRUE(pids_with(dir).empty());
}

// Components that never report (here: given 50 ms to start): the run says it failed to
// start and reports no travel time or clearance, where it used to report a flight.
TEST(Run, ComponentsThatNeverStartReportNoFlight) {
  const std::string dir = temp_dir("nostart");
  const auto r =
      run({bin("taut"), "run", mission("fig6a"), "--warp", "4", "--start-timeout", "0.05",
           "--domain", std::to_string(private_domain(6)), "--out", dir, "--no-plots"},
          60);
  EXPECT_EQ(r.code, 5) << r.out << r.err;
  const std::string json = slurp(dir + "/summary.json");
  EXPECT_EQ(json_text(json, "outcome"), "failed_to_start") << json;
  EXPECT_NE(json.find("\"flown\":false"), std::string::npos) << json;
  for (const char* k : {"travel_time_s", "min_clearance_m", "clearance_ok"}) {
    EXPECT_EQ(json.find(std::string("\"") + k + "\""), std::string::npos) << k << " in " << json;
  }
  EXPECT_NE(r.out.find("never flown"), std::string::npos) << r.out;
  EXPECT_TRUE(pids_with(dir).empty());
  fs::remove_all(dir);
}

// A whole mission over the five processes at warp 4: goal reached, clearance kept, run folder
// complete, nothing of ours left running or in /dev/shm.
TEST(Run, Fig6aReachesTheGoalWithClearanceAndStopsClean) {
  const std::string dir = temp_dir("fig6a");
  const auto shm_before = shm_files();
  const auto r = run({bin("taut"), "run", mission("fig6a"), "--warp", "4", "--domain",
                      std::to_string(private_domain(3)), "--out", dir},
                     280);
  std::printf("%s", r.out.c_str());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string json = slurp(dir + "/summary.json");
  EXPECT_EQ(json_text(json, "outcome"), "goal_reached");
  // Clearance: at least d_c minus the stated navigation tolerance (10 - 1 m).
  EXPECT_GE(json_number(json, "min_clearance_m"), 9.0) << json;
  EXPECT_NE(json.find("\"clearance_ok\":true"), std::string::npos);
  EXPECT_LE(json_number(json, "final_distance_m"), 5.0);
  // The path goes around the obstacles: longer than the straight line, not absurdly so.
  EXPECT_GT(json_number(json, "path_length_m"), 300.0);
  EXPECT_LT(json_number(json, "path_length_m"), 400.0);
  // Every topic was recorded, none lost by sequence number.
  // (Health is recorded too, but its writers keep only their last sample for late joiners,
  // so one the recorder missed cannot be repaired; the data topics are held lossless.)
  expect_every_data_topic_recorded(json);
  std::printf("[ measure ] Health samples missing from the recording by seq: %g of %g\n",
              json_number(json, "samples_missing_by_seq", "taut/health"),
              json_number(json, "samples", "taut/health"));
  EXPECT_GT(json_number(json, "p99", "planner_time_s"), 0);
  // The chain reacts on arrival: a ping reaches the rudder's command in compute and transport
  // time, a few ms of wall time. Waiting for a 15 Hz planner and a 20 Hz autopilot tick
  // made it 60-110 ms of sim time, 15-28 ms of wall time at this warp. The bounds are
  // generous so that this VM's noise does not fail them; the budget (p99 <= 10 ms at warp 4)
  // is the perf tier's (tests/perf/reaction.sh).
  const double reaction_p50 = json_number(json, "p50", "reaction_s"),
               reaction_p99 = json_number(json, "p99", "reaction_s");
  std::printf(
      "[ measure ] reaction (ping to command, wall): p50 %.2f ms, p99 %.2f ms over %g pings\n",
      reaction_p50 * 1e3, reaction_p99 * 1e3, json_number(json, "count", "reaction_s"));
  EXPECT_GT(json_number(json, "count", "reaction_s"), 0.9 * json_number(json, "pings"));
  EXPECT_GT(reaction_p50, 0.0);
  EXPECT_LT(reaction_p50, 0.008);
  EXPECT_LT(reaction_p99, 0.025);
  // CPU while flying, per process, the recorder's own included (the budget, 10 % of one core
  // for the whole system at warp 1, is the perf tier's: tests/perf/warp.sh).
  for (const char* c : {"taut-sonar", "taut-modeller", "taut-planner", "taut-autopilot",
                        "taut-vehicle", "taut run"}) {
    const double cpu = json_number(json, c, "cpu_percent");
    EXPECT_GT(cpu, 0.0) << c;
    EXPECT_LT(cpu, 100.0) << c;
  }
  std::printf("[ measure ] CPU while flying at warp 4, all processes: %.1f %% of one core\n",
              json_number(json, "cpu_percent_total"));
  for (const char* f : {"map.png", "map.svg", "heading.png", "heading.svg", "summary.txt",
                        "recording.sqlite", "system.yaml", "logs/planner.log"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  }
  EXPECT_GT(fs::file_size(dir + "/map.png"), 10000u);
  EXPECT_TRUE(pids_with(dir).empty());
  EXPECT_EQ(test::left_shm_files(shm_before), std::vector<std::string>{});

  // The same mission and seed in one process (`taut sim`): the same outcome, and a travel time
  // within 2 % (the processes start and run unsynchronised; the sim's nodes share one clock).
  const std::string sim_dir = dir + "-sim";
  const auto sim = run({bin("taut"), "sim", mission("fig6a"), "--out", sim_dir, "--no-plots"}, 120);
  ASSERT_EQ(sim.code, 0) << sim.out << sim.err;
  const std::string sim_json = slurp(sim_dir + "/summary.json");
  EXPECT_EQ(json_text(sim_json, "outcome"), "goal_reached");
  const double t_run = json_number(json, "travel_time_s"),
               t_sim = json_number(sim_json, "travel_time_s");
  std::printf("[ measure ] fig6a travel time: taut run %.2f s, taut sim %.2f s (%.2f %%)\n", t_run,
              t_sim, 100.0 * (t_sim - t_run) / t_run);
  EXPECT_NEAR(t_sim, t_run, 0.02 * t_run);
  EXPECT_NEAR(json_number(sim_json, "path_length_m"), json_number(json, "path_length_m"),
              0.02 * json_number(json, "path_length_m"));
  // One clock in the sim: every ping is followed to its command by its stamp, at no latency.
  EXPECT_GT(json_number(sim_json, "count", "reaction_s"), 0.9 * json_number(sim_json, "pings"));
  EXPECT_EQ(json_number(sim_json, "max", "reaction_s"), 0.0);
  fs::remove_all(sim_dir);

  // The recording as MCAP (`taut export --mcap`), read by outside code: npm's @mcap/core
  // through the summary and with every CRC checked, and each message decoded by Foxglove's OMG
  // IDL parser and CDR reader from the channel's own schema (tests/js/mcap_check.mjs).
  const auto mcap = run({bin("taut"), "export", dir, "--mcap", dir + "/run.mcap"}, 120);
  ASSERT_EQ(mcap.code, 0) << mcap.out << mcap.err;
  const auto check =
      run({"/usr/bin/env", "node", std::string(TAUT_JS_DIR) + "/mcap_check.mjs", dir + "/run.mcap"},
          300);
  ASSERT_EQ(check.code, 0) << check.err << "(tools/setup installs the npm packages in build/js)";
  const std::string topics = json.substr(json.find("\"topics\":"));
  double exported = 0;
  for (const auto& t : kAllTopics) {
    SCOPED_TRACE(t);
    EXPECT_EQ(json_number(check.out, "messages", t), json_number(topics, "samples", t));
    EXPECT_EQ(json_number(check.out, "decodeFailures", t), 0) << check.out;
    exported += json_number(check.out, "messages", t);
  }
  // The bridge's scene beside the samples, as Foxglove's 3D and Map panels read it (fig6a has
  // a datum, so /location too).
  double scene = 0;
  for (const char* t :
       {"/scene/obstacles", "/scene/c_obstacles", "/scene/known_area", "/scene/sonar_fan",
        "/scene/path", "/scene/goal", "/scene/vehicle", "/scene/track", "/scene/current", "/tf",
        "/location", "/health", "/status"}) {
    SCOPED_TRACE(t);
    EXPECT_GE(json_number(check.out, "messages", t), 1) << check.out;
    EXPECT_EQ(json_number(check.out, "decodeFailures", t), 0);
    scene += json_number(check.out, "messages", t);
  }
  EXPECT_EQ(json_number(check.out, "statisticsMessages"), exported + scene);
  EXPECT_EQ(check.out.find("\"schemaEncoding\":\"\""), std::string::npos) << check.out;
  std::printf("[ measure ] MCAP export: %g messages, %.1f MB (recording.sqlite %.1f MB)\n",
              exported, static_cast<double>(fs::file_size(dir + "/run.mcap")) / 1e6,
              static_cast<double>(fs::file_size(dir + "/recording.sqlite")) / 1e6);

  // `taut export` reads the MCAP back: the same VehicleState CSV as from recording.sqlite, but
  // for the reception time (nanoseconds in MCAP), column 1.
  const auto from_db =
      run({bin("taut"), "export", dir, "--topic", "taut/vehicle_state", "--csv"}, 120);
  const auto from_mcap = run(
      {bin("taut"), "export", dir + "/run.mcap", "--topic", "taut/vehicle_state", "--csv"}, 120);
  ASSERT_EQ(from_mcap.code, 0) << from_mcap.err;
  auto without_reception = [](const std::string& csv) {
    std::string out;
    std::istringstream in(csv);
    for (std::string line; std::getline(in, line);) out += line.substr(line.find(',')) + "\n";
    return out;
  };
  EXPECT_GT(from_db.out.size(), 100000u);
  EXPECT_TRUE(without_reception(from_db.out) == without_reception(from_mcap.out))
      << "the MCAP reads back differently";

  // `taut plot` redraws from the recording alone.
  fs::remove(dir + "/map.png");
  const auto p = run({bin("taut"), "plot", dir}, 60);
  EXPECT_EQ(p.code, 0) << p.err;
  EXPECT_TRUE(fs::exists(dir + "/map.png"));
  fs::remove_all(dir);
}

// Fig. 6(a) with 10 % of every RTPS message (data, heartbeats, acknacks, discovery) dropped
// by every process, the recorder's included: Fast DDS's test UDP transport, TAUT_LOSS_PERCENT,
// with the UDP profile's loss-tuned heartbeats.
// The goal is reached with the clearance, the reliable data topics lose (almost) no sample by
// sequence, and the autopilot enters a safe mode (SAFE_HOLD or SAFE_STOP) at most 3 times (the
// goal is reached, so it resumed). Measured: none in most runs; one SAFE_STOP in CI at 5410c19
// (VehicleState silent 352 ms wall, 1.4 s sim at warp 4, over max_nav_age_s 0.5 s), and the vehicle
// resumed and reached the goal with the clearance: stopping on stale navigation is the fail-safe at
// work, so it is counted and bounded here, not forbidden. The deadline misses
// are printed, raw, not judged: the 50 per 10,000 budget is for a clean network (at 10 % loss a
// repair makes a sample late, 1,200-1,700 per 10,000 at warp 4; docs/results-faults.md).
TEST(Run, Fig6aAtTenPercentLossReachesTheGoalAndLosesNoData) {
  const std::string dir = temp_dir("loss10");
  const auto r = run({"/usr/bin/env", "TAUT_LOSS_PERCENT=10", bin("taut"), "run", mission("fig6a"),
                      "--warp", "4", "--domain", std::to_string(private_domain(10)), "--out", dir,
                      "--no-plots", "--participant-profile", "taut.participant.udp"},
                     280);
  std::printf("%s", r.out.c_str());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string json = slurp(dir + "/summary.json");
  EXPECT_EQ(json_text(json, "outcome"), "goal_reached");
  EXPECT_NE(json.find("\"clearance_ok\":true"), std::string::npos) << json;
  // Missing from the recording by sequence: 0 in each of three runs at 10 % (4 in one run at
  // 5 %, 207 with Fast DDS's 3 s heartbeat); 4 ActuatorCommands in CI at d7a4fc3, rotated out
  // of a 10-sample writer history (0.28 s at its real 36 Hz) during a 112 ms host stall, since
  // held 24 deep (deploy/qos); the test allows 3 over the five data topics.
  double reader_lost = 0, missing = 0;
  for (const char* t : kDataTopics) {
    EXPECT_GT(json_number(json, "samples", t), 100) << t;
    missing += json_number(json, "samples_missing_by_seq", t);
    reader_lost += json_number(json, "reader_lost", t);
  }
  EXPECT_LE(missing, 3);
  // The components' own readers: a sample whose repair outlasted the writer's history (1 of
  // 27,000 in one run of three; 610 with Fast DDS's 3 s heartbeat).
  EXPECT_LE(reader_lost, 5);
  const double safe_entries =
      json_number(json, "safe_hold_entries") + json_number(json, "safe_stop_entries");
  EXPECT_LE(safe_entries, 3) << json;
  std::printf(
      "[ measure ] at 10 %% loss: %g SAFE_HOLD and %g SAFE_STOP entries; %g deadline misses per "
      "10,000 samples; %g data samples "
      "missing from the recording, %g lost by the components' readers; Health missing by seq "
      "%g of %g; reaction p99 %.2f ms\n",
      json_number(json, "safe_hold_entries"), json_number(json, "safe_stop_entries"),
      json_number(json, "misses_per_10k"), missing, reader_lost,
      json_number(json, "samples_missing_by_seq", "taut/health"),
      json_number(json, "samples", "taut/health"), 1e3 * json_number(json, "p99", "reaction_s"));
  EXPECT_TRUE(pids_with(dir).empty());
  fs::remove_all(dir);
}

// Issue 36: a crossing encounter over DDS at warp 4. taut-vehicle reports the vessel on
// taut/contacts (contacts.report, as AIS would), the modeller and the planner take it, and the
// vehicle reaches the goal with the clearance, every contact recorded and nothing missing.
// (Flown on the sonar alone, `taut sim` of the same mission comes within 6.3 m and fails.)
TEST(Run, CrossingWithContactsAtWarpFourPassesAndRecordsEveryContact) {
  const std::string dir = temp_dir("crossing");
  const auto r = run({bin("taut"), "run", mission("crossing"), "--contacts", "--warp", "4",
                      "--domain", std::to_string(private_domain(67)), "--out", dir, "--no-plots"},
                     280);
  std::printf("%s", r.out.c_str());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string json = slurp(dir + "/summary.json");
  EXPECT_EQ(json_text(json, "outcome"), "goal_reached");
  EXPECT_NE(json.find("\"clearance_ok\":true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"verdict\":{\"pass\":true"), std::string::npos) << json;
  // 300 s of flight, a report a second.
  EXPECT_GT(json_number(json, "samples", "taut/contacts"), 250) << json;
  EXPECT_EQ(json_number(json, "samples_missing_by_seq", "taut/contacts"), 0) << json;
  expect_every_data_topic_recorded(json);
  std::printf("[ measure ] crossing with contacts at warp 4: %.1f s, clearance %.2f m\n",
              json_number(json, "travel_time_s"), json_number(json, "min_clearance_m"));
  EXPECT_TRUE(pids_with(dir).empty());
  fs::remove_all(dir);
}

// Fig. 6(a) at warp 4 with DDS Security: `taut security init` makes the material, and `taut run
// --security` hands each of the seven participants (five components, the recorder, the goal
// sender) its own identity. The goal is reached with the clearance and every data topic is
// recorded whole, through authenticated, encrypted endpoints. The reaction and deadline misses
// are printed beside the plain run's (Run.Fig6aReachesTheGoalWithClearanceAndStopsClean); their
// side-by-side budget is the perf tier's (tests/perf/security.sh).
TEST(Run, Fig6aWithSecurityReachesTheGoalAndRecordsEveryTopic) {
  const std::string dir = temp_dir("secure");
  const std::string material = dir + "-security";
  fs::remove_all(material);
  const auto init = run({bin("taut"), "security", "init", material, "--days", "2"});
  ASSERT_EQ(init.code, 0) << init.out << init.err;
  const auto r =
      run({bin("taut"), "run", mission("fig6a"), "--warp", "4", "--domain",
           std::to_string(private_domain(12)), "--out", dir, "--no-plots", "--security", material},
          280);
  std::printf("%s", r.out.c_str());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string json = slurp(dir + "/summary.json");
  EXPECT_EQ(json_text(json, "outcome"), "goal_reached");
  EXPECT_NE(json.find("\"clearance_ok\":true"), std::string::npos) << json;
  expect_every_data_topic_recorded(json);
  // The system file the run wrote names the material, so `taut launch` relaunches it secure.
  EXPECT_NE(slurp(dir + "/system.yaml")
                .find("security: \"" + fs::weakly_canonical(material).string() + "\""),
            std::string::npos);
  std::printf(
      "[ measure ] with security: reaction p50 %.2f ms, p99 %.2f ms; %g deadline misses "
      "per 10,000 samples\n",
      1e3 * json_number(json, "p50", "reaction_s"), 1e3 * json_number(json, "p99", "reaction_s"),
      json_number(json, "misses_per_10k"));
  EXPECT_TRUE(pids_with(dir).empty());
  fs::remove_all(dir);

  // A damaged identity is named before anything starts.
  fs::remove(material + "/autopilot/cert.pem");
  const auto bad =
      run({bin("taut"), "run", mission("fig6a"), "--warp", "4", "--domain",
           std::to_string(private_domain(12)), "--out", dir, "--no-plots", "--security", material},
          60);
  EXPECT_EQ(bad.code, 2) << bad.out << bad.err;
  EXPECT_NE(bad.err.find(fs::weakly_canonical(material).string() + "/autopilot/cert.pem"),
            std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/recording.sqlite"));
  EXPECT_EQ(bad.out.find("run folder"), std::string::npos) << "a folder it never made: " << bad.out;
  fs::remove_all(dir);
  fs::remove_all(material);
}

// A secure recording is the audit trail of what the vehicle was told: every goal is in it, the
// one `taut run` sends at the start and one `taut goal --security` sends mid-flight, although
// the handshakes of DDS Security can take seconds (before the recorder's goal reader was made
// durable and the goal waited for its readers, 3 of 3 secure runs recorded no goal). Runs:
// TAUT_SECURE_GOAL_RUNS (1 in the suite; 20 by hand for docs/results-recorder.md).
TEST(Run, SecureRecordingsHoldEveryGoalSent) {
  const char* env = std::getenv("TAUT_SECURE_GOAL_RUNS");
  const int runs = env ? std::max(1, std::atoi(env)) : 1;
  const std::string base = temp_dir("secure-goals");
  const std::string material = base + "-security";
  fs::remove_all(material);
  ASSERT_EQ(run({bin("taut"), "security", "init", material, "--days", "2"}).code, 0);
  const std::string domain = std::to_string(private_domain(14));
  int complete = 0;
  for (int i = 0; i < runs; ++i) {
    SCOPED_TRACE("run " + std::to_string(i + 1));
    const std::string dir = base + "/" + std::to_string(i);
    Process flight({bin("taut"), "run", mission("fig6a"), "--warp", "8", "--timeout", "200",
                    "--domain", domain, "--out", dir, "--no-plots", "--security", material});
    ASSERT_TRUE(wait_until(
        [&] { return flight.out().find("sent at sim") != std::string::npos || !flight.running(); },
        90))
        << flight.out() << flight.err();
    // A new goal mid-flight, kept for late joiners while it runs.
    Process turn({bin("taut"), "goal", "--to", "150,-150", "--mission", "turn", "--for", "30",
                  "--domain", domain, "--warp", "8", "--security", material});
    const int code = flight.wait(120);
    turn.signal(SIGINT);
    turn.wait(10);
    EXPECT_TRUE(code == 0 || code == 4) << code << flight.out() << flight.err();
    const auto goals =
        run({"/usr/bin/sqlite3", dir + "/recording.sqlite",
             "select g.writer || ' ' || length(g.cdr) from samples g join topics t on "
             "g.topic_id = t.id where t.name = 'taut/mission_goal'"});
    std::set<std::string> writers;
    std::istringstream lines(goals.out);
    for (std::string line; std::getline(lines, line);)
      writers.insert(line.substr(0, line.find(' ')));
    EXPECT_EQ(writers.size(), 2u) << "goals recorded: " << goals.out << goals.err;
    complete += writers.size() == 2u;
  }
  std::printf("[ measure ] secure runs with both goals recorded: %d of %d\n", complete, runs);
  fs::remove_all(base);
  fs::remove_all(material);
}

// The live view of a flying mission in a real browser: `taut run --view` starts the bridge
// beside the components; Debian's headless Chromium (puppeteer-core, tests/js/
// live_page_check.mjs) loads the page, sees the five components in the Health table and the
// vehicle move between two screenshots, which land in the run folder, and logs no error.
TEST(Run, Fig6aLiveViewInABrowserShowsTheVehicleMovingAndEveryComponent) {
  const std::string dir = temp_dir("view");
  const int port = 20000 + private_domain(13) * 10 + static_cast<int>(::getpid() % 10);
  Process run_proc({bin("taut"), "run", mission("fig6a"), "--warp", "4", "--domain",
                    std::to_string(private_domain(13)), "--out", dir, "--no-plots", "--view",
                    "--view-port", std::to_string(port), "--mcap"});
  ASSERT_TRUE(wait_until(
      [&] {
        return run_proc.out().find("live map at") != std::string::npos || !run_proc.running();
      },
      60))
      << run_proc.out() << run_proc.err();
  const std::string url = "http://127.0.0.1:" + std::to_string(port) + "/";
  EXPECT_NE(run_proc.out().find("live map at " + url), std::string::npos) << run_proc.out();
  // Foxglove's Map panel: the vehicle's LocationFix from the mission's datum (43.05 N, 5.95 E),
  // within a kilometre of it.
  const auto fox = run({"/usr/bin/env", "node", std::string(TAUT_JS_DIR) + "/bridge_client.mjs",
                        "ws://127.0.0.1:" + std::to_string(port), "2"},
                       60);
  ASSERT_EQ(fox.code, 0) << fox.err;
  const auto location = nlohmann::json::parse(fox.out)["channels"]["/location"];
  ASSERT_TRUE(location.contains("last")) << location.dump();
  EXPECT_NEAR(location["last"]["latitude"].get<double>(), 43.05, 0.01);
  EXPECT_NEAR(location["last"]["longitude"].get<double>(), 5.95, 0.01);
  // The page, until it says the mission ended.
  const auto page = run(
      {"/usr/bin/env", "node", std::string(TAUT_JS_DIR) + "/live_page_check.mjs", url, dir, "5"},
      300);
  ASSERT_EQ(page.code, 0) << page.err;
  const auto got = nlohmann::json::parse(page.out);
  std::printf("live page: %s\n", page.out.c_str());
  EXPECT_TRUE(got["errors"].empty()) << got["errors"].dump();
  std::set<std::string> components;
  for (const auto& c : got["components"]) components.insert(c.get<std::string>());
  EXPECT_EQ(components, (std::set<std::string>{"taut-autopilot", "taut-modeller", "taut-planner",
                                               "taut-sonar", "taut-vehicle"}));
  ASSERT_TRUE(got["first"].is_object() && got["second"].is_object()) << page.out;
  const auto& a = got["first"];
  const auto& b = got["second"];
  const double moved =
      std::hypot(b["vehicle"]["x"].get<double>() - a["vehicle"]["x"].get<double>(),
                 b["vehicle"]["y"].get<double>() - a["vehicle"]["y"].get<double>());
  const double moved_px = std::hypot(b["screen"][0].get<double>() - a["screen"][0].get<double>(),
                                     b["screen"][1].get<double>() - a["screen"][1].get<double>());
  // 5 s of wall time at warp 4 and 1.5 m/s: about 30 m.
  EXPECT_GT(moved, 10.0);
  EXPECT_GT(moved_px, 3.0) << "the marker did not move on the screen";
  EXPECT_GT(b["frames"].get<int>(), a["frames"].get<int>());
  EXPECT_GT(a["inked"].get<int>(), 1000) << "the map drew nothing";
  // The status strip mid-flight, read from the DOM, against the status the page was sent.
  const auto& strip = b["strip"];
  const auto& m = b["mission"];
  ASSERT_TRUE(m.is_object()) << b.dump();
  EXPECT_NEAR(m["warp"].get<double>(), 4.0, 1.0) << strip.dump();
  EXPECT_GT(m["sog_mps"].get<double>(), 0.8) << strip.dump();
  EXPECT_LT(m["sog_mps"].get<double>(), 2.5) << strip.dump();
  EXPECT_GT(m["stw_mps"].get<double>(), 1.0) << strip.dump();
  EXPECT_GE(m["heading_deg"].get<double>(), 0.0);
  EXPECT_LT(m["heading_deg"].get<double>(), 360.0);
  EXPECT_GT(m["goal_distance_m"].get<double>(), 10.0);
  EXPECT_GT(m["eta_s"].get<double>(), 1.0);
  EXPECT_EQ(m["outcome"], "flying");
  EXPECT_NE(strip["planner"].get<std::string>().find("OK"), std::string::npos) << strip.dump();
  EXPECT_NE(strip["sog"].get<std::string>().find(" m/s"), std::string::npos) << strip.dump();
  EXPECT_NE(strip["time"].get<std::string>().find("since the goal"), std::string::npos);
  EXPECT_EQ(strip["outcome"], "flying");
  // The side panel holds the Health table at 1400 and 1024 px.
  EXPECT_FALSE(got["clipped1400"].get<bool>());
  EXPECT_FALSE(got["clipped1024"].get<bool>());
  // At the end: the outcome, and every row greyed once Health stopped.
  const auto& end = got["end"];
  EXPECT_EQ(end["status"].get<std::string>().rfind("mission ended: goal reached", 0), 0u)
      << end.dump();
  EXPECT_EQ(end["strip"]["outcome"].get<std::string>().rfind("mission ended: goal reached", 0), 0u)
      << end.dump();
  EXPECT_EQ(end["stale"].size(), 5u) << end.dump();
  for (const auto& shot : got["screenshots"]) {
    EXPECT_GT(fs::file_size(shot.get<std::string>()), 10000u) << shot;
  }
  EXPECT_EQ(run_proc.wait(280), 0) << run_proc.out() << run_proc.err();
  EXPECT_EQ(json_text(slurp(dir + "/summary.json"), "outcome"), "goal_reached");
  EXPECT_TRUE(pids_with("--view-port " + std::to_string(port)).empty());
  EXPECT_TRUE(pids_with("bridge --port " + std::to_string(port)).empty())
      << "the bridge outlived the run";
  EXPECT_TRUE(fs::exists(dir + "/live-view-2.png"));
  // --mcap: the run folder's recording.mcap, which Taut's tools read too.
  const auto from_mcap = run(
      {bin("taut"), "export", dir + "/recording.mcap", "--topic", "taut/planned_path", "--json"},
      120);
  EXPECT_EQ(from_mcap.code, 0) << from_mcap.err;
  EXPECT_NE(from_mcap.out.find("\"status\":\"PATH_OK\""), std::string::npos);
  EXPECT_GT(std::count(from_mcap.out.begin(), from_mcap.out.end(), '\n'), 1000);
}

// 60 s at 15 Hz (warp 1): every deadline miss counts, raw, against a budget stated here and in
// docs/commands.md: at most 50 misses per 10,000 samples of the topics with a deadline (measured
// here: 0-1 in most minutes; 20 in one where the host stalled a CPU for 109 ms, since one late
// sample is a miss for its writer and for each reader). No sample may go missing from the
// recording, and the autopilot may not enter SAFE_HOLD. The host's stall profile is printed
// beside the figures as a diagnostic; it excuses nothing.
TEST(Run, SixtySecondSoakStaysWithinTheMissBudget) {
  constexpr double kBudgetPer10k = 50;
  const std::string dir = temp_dir("soak");
  const auto r = run({bin("taut"), "run", mission("fig6a"), "--warp", "1", "--timeout", "60",
                      "--domain", std::to_string(private_domain(4)), "--out", dir, "--no-plots"},
                     200);
  std::printf("%s", r.out.c_str());
  ASSERT_EQ(r.code, 4) << r.out << r.err;  // the run ends at its timeout
  const std::string json = slurp(dir + "/summary.json");
  EXPECT_EQ(json_text(json, "outcome"), "timeout");
  EXPECT_GE(json_number(json, "travel_time_s"), 60.0);
  const double per_10k = json_number(json, "misses_per_10k");
  std::printf(
      "[ measure ] 60 s soak: %g deadline misses over %g samples, %.1f per 10,000 (budget %g); "
      "host "
      "stalls %g, worst %.1f ms\n",
      json_number(json, "deadline_misses_total"), json_number(json, "deadline_samples"), per_10k,
      kBudgetPer10k, json_number(json, "host_stalls"),
      1e3 * json_number(json, "host_stall_worst_s"));
  EXPECT_LE(per_10k, kBudgetPer10k);
  EXPECT_EQ(json_number(json, "samples_lost"), 0);
  EXPECT_EQ(json_number(json, "safe_hold_entries", "autopilot"), 0);
  EXPECT_NE(json.find("\"host_wakeups\":[{"), std::string::npos) << "no stall profile recorded";
  for (const char* t : kDataTopics) {
    EXPECT_EQ(json_number(json, "samples_missing_by_seq", t), 0) << t;
    EXPECT_GT(json_number(json, "samples", t), 800) << t;  // 60 s at 15-20 Hz
    std::printf(
        "[ measure ] %s: offered %g, requested %g; recording gaps over the deadline %g, longest "
        "%.1f ms\n",
        t, json_number(json, "offered_deadline_misses", t),
        json_number(json, "requested_deadline_misses", t),
        json_number(json, "recording_gaps_over_deadline", t),
        1e3 * json_number(json, "max_reception_gap_s", t));
  }
  fs::remove_all(dir);
}

// `taut soak`: one launch flies the mission there and back; the same five processes fly every
// leg, each leg reaches its goal (the last may be cut by the end), nothing is lost from the
// recordings, and every process's CPU and RSS are charted from its Health.
TEST(Soak, OneLaunchFliesThereAndBackAndChartsEveryProcess) {
  const std::string dir = temp_dir("taut-soak");
  const auto shm_before = shm_files();
  const auto r = run({bin("taut"), "soak", "--minutes", "3", "--warp", "4", "--domain",
                      std::to_string(private_domain(6)), "--out", dir},
                     280);
  std::printf("%s", r.out.c_str());
  // 1: a deadline missed outside a host stall (asserted by the soak test above, not here).
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.code << r.out << r.err;
  const std::string json = slurp(dir + "/soak.json");
  EXPECT_EQ(json_number(json, "failed_legs"), 0) << json;
  EXPECT_EQ(json_number(json, "restarts"), 0) << json;
  EXPECT_GE(json_number(json, "goal_reached", "outcomes"), 2) << json;  // there and back
  for (const char* t : kDataTopics) {
    EXPECT_EQ(json_number(json, "samples_missing_by_seq", t), 0) << t;
  }
  // The way back ends at the start.
  const std::string back = slurp(dir + "/leg-2/summary.json");
  EXPECT_EQ(json_text(back, "outcome"), "goal_reached");
  EXPECT_LE(json_number(back, "final_distance_m"), 5.0);
  EXPECT_FALSE(fs::exists(dir + "/leg-1/recording.sqlite"));  // not kept by default

  // One process per component for the whole soak, charted from its start to its end.
  std::map<std::string, std::set<std::string>> pids;
  std::map<std::string, int> rows;
  std::istringstream csv(slurp(dir + "/processes.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t_s,component,host,pid,cpu_s,rss_kib");
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 6u) << line;
    pids[f[1]].insert(f[3]);
    ++rows[f[1]];
  }
  for (const char* c :
       {"taut-vehicle", "taut-sonar", "taut-modeller", "taut-planner", "taut-autopilot"}) {
    EXPECT_EQ(pids[c].size(), 1u) << c;
    EXPECT_GE(rows[c], 300) << c;  // Health at 1 Hz sim, warp 4, for about 3 minutes
    EXPECT_EQ(json_number(json, "incarnations", c), 1) << c;
    const double cpu = json_number(json, "cpu_percent", c);
    EXPECT_GT(cpu, 0.1) << c;
    EXPECT_LT(cpu, 200.0) << c;
    EXPECT_GT(json_number(json, "rss_last_kib", c), 1024) << c;
    EXPECT_GE(json_number(json, "span_s", c), 150) << c;
    std::printf("[ measure ] %s: CPU %.1f %%, RSS %.1f MiB, growth %+.2f MiB/h\n", c, cpu,
                json_number(json, "rss_last_kib", c) / 1024,
                json_number(json, "rss_growth_kib_per_h", c) / 1024);
  }
  for (const char* f : {"soak.txt", "rss.png", "rss.svg", "cpu.png", "cpu.svg", "system.yaml",
                        "logs/planner.log"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  }
  EXPECT_TRUE(pids_with(dir).empty());
  EXPECT_EQ(test::left_shm_files(shm_before), std::vector<std::string>{});
  fs::remove_all(dir);
}

// Kill the planner mid-mission: the launcher restarts it, the autopilot's safe mode covers the
// gap, and the mission still reaches its goal. Then kill the autopilot, whose counters the
// summary keeps over both lifetimes, and the vehicle simulator: the restarted one continues
// from its checkpoint, so the true track does not jump back to the start.
TEST(Run, KilledPlannerAutopilotAndVehicleAreRestartedAndTheMissionCompletes) {
  const std::string dir = temp_dir("kill");
  Process runp({bin("taut"), "run", mission("fig6a"), "--warp", "4", "--domain",
                std::to_string(private_domain(5)), "--out", dir, "--no-plots"});
  // Wait until the vehicle is under way (40 s of sim time after the goal).
  ASSERT_TRUE(wait_until(
      [&] { return std::regex_search(runp.out(), std::regex("t +[4-9][0-9]\\.[0-9] s")); }, 120))
      << runp.out() << runp.err();
  const auto planners = pids_with(dir + "/config/planner.yaml");
  ASSERT_EQ(planners.size(), 1u);
  // The components hold no socket of the runner's (they once inherited its DDS sockets).
  auto sockets = [](int pid) {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd")) {
      std::error_code ec;
      const std::string target = fs::read_symlink(e.path(), ec).string();
      if (!ec && target.rfind("socket:", 0) == 0) out.insert(target);
    }
    return out;
  };
  const auto runner_sockets = sockets(runp.pid());
  EXPECT_FALSE(runner_sockets.empty());
  for (const auto& s : sockets(planners[0])) EXPECT_EQ(runner_sockets.count(s), 0u) << s;
  ::kill(planners[0], SIGKILL);
  // Then the autopilot, after its Health reported the SAFE_HOLD entry the planner's absence
  // caused: its successor counts from 0, and the summary adds the two up by pid.
  ASSERT_TRUE(wait_until(
      [&] { return std::regex_search(runp.out(), std::regex("t +1[0-9][0-9]\\.[0-9] s")); }, 120))
      << runp.out() << runp.err();
  const auto autopilots = pids_with(dir + "/config/autopilot.yaml");
  ASSERT_EQ(autopilots.size(), 1u);
  ::kill(autopilots[0], SIGKILL);
  // And the vehicle simulator: the second autopilot stops the vehicle while no state comes.
  ASSERT_TRUE(wait_until(
      [&] {
        return std::regex_search(runp.out(), std::regex("t +(1[6-9]|2[0-9])[0-9]\\.[0-9] s"));
      },
      120))
      << runp.out() << runp.err();
  const auto vehicles = pids_with(dir + "/config/vehicle.yaml");
  ASSERT_EQ(vehicles.size(), 1u);
  ::kill(vehicles[0], SIGKILL);
  const int rc = runp.wait(280);
  std::printf("%s", runp.out().c_str());
  ASSERT_EQ(rc, 0) << runp.out() << runp.err();
  const std::string json = slurp(dir + "/summary.json");
  EXPECT_EQ(json_text(json, "outcome"), "goal_reached");
  EXPECT_EQ(json_number(json, "planner", "restarts"), 1) << json;
  EXPECT_EQ(json_number(json, "vehicle", "restarts"), 1) << json;
  EXPECT_EQ(json_number(json, "autopilot", "restarts"), 1) << json;
  EXPECT_GE(json_number(json, "safe_stop_entries"), 1) << json;  // the second autopilot's
  EXPECT_EQ(json_number(json, "track_jumps"), 0) << json;
  EXPECT_NE(slurp(dir + "/logs/vehicle.log").find("taut-vehicle: resumed from " + dir),
            std::string::npos);
  EXPECT_GE(json_number(json, "safe_hold_entries"), 1) << json;  // the first autopilot's
  EXPECT_GE(json_number(json, "resumes"), 1) << json;
  EXPECT_NE(json.find("\"clearance_ok\":true"), std::string::npos) << json;
  // The planner's absence is counted, and the verdict says the run broke its contract.
  const std::string pp = "taut/planned_path";
  EXPECT_GE(json_number(json, "requested_deadline_misses", pp), 5)
      << json;  // a restart takes far over 125 ms, 5 deadlines of 25 ms at warp 4 (52 in one run)
  EXPECT_NE(json.find("\"pass\":false"), std::string::npos) << json;
  EXPECT_NE(json.find("planner restarted 1 times"), std::string::npos) << json;
  EXPECT_NE(json.find("autopilot restarted 1 times"), std::string::npos) << json;
  EXPECT_NE(json.find("vehicle restarted 1 times"), std::string::npos) << json;
  EXPECT_TRUE(pids_with(dir).empty());
  fs::remove_all(dir);
}

// `taut sim` is deterministic for a seed: the same seed flies the same track to the bit; another
// seed (other sonar noise) flies a slightly different one.
TEST(Sim, SameSeedSameFlightOtherSeedDiffers) {
  auto fly = [&](const std::string& seed, const std::string& tag) {
    const std::string dir = temp_dir("sim-" + tag);
    const auto r = run(
        {bin("taut"), "sim", mission("fig6a"), "--seed", seed, "--out", dir, "--no-plots"}, 120);
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    const std::string json = slurp(dir + "/summary.json");
    fs::remove_all(dir);
    return json;
  };
  const std::string a = fly("1", "a"), b = fly("1", "b"), c = fly("3", "c");
  for (const char* k : {"travel_time_s", "path_length_m", "min_clearance_m", "final_distance_m"}) {
    EXPECT_EQ(json_number(a, k), json_number(b, k)) << k;
  }
  EXPECT_NE(json_number(a, "path_length_m"), json_number(c, "path_length_m"));
  EXPECT_EQ(json_text(a, "outcome"), "goal_reached");
  EXPECT_EQ(json_text(c, "outcome"), "goal_reached");
}

// At the goal the vehicle keeps station against the current instead of stopping the
// propeller (issue 22, item 5): Fig. 6(a)'s 1-knot (0.51 m/s) current, held 600 s after the
// goal was reached; the judge follows the truth all along and the hold distance (the largest
// true distance from the goal since it was first reached) stays within the goal tolerance.
TEST(Sim, HoldsStationAtTheGoalAgainstTheCurrent) {
  const std::string dir = temp_dir("sim-hold");
  const auto r = run({bin("taut"), "sim", mission("fig6a"), "--seed", "1", "--hold-s", "600",
                      "--out", dir, "--no-plots"},
                     240);
  std::printf("%s", r.out.c_str());
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  const std::string json = slurp(dir + "/summary.json");
  EXPECT_EQ(json_text(json, "outcome"), "goal_reached") << json;
  EXPECT_NE(json_text(json, "reason").find("for 600 s after reaching it"), std::string::npos)
      << json;
  const double hold = json_number(json, "goal_hold_m");
  std::printf("[ measure ] fig6a held 600 s at the goal: largest true distance %.2f m\n", hold);
  EXPECT_GE(hold, 0.0);
  EXPECT_LE(hold, 5.0);  // the mission's goal_tolerance_m
  EXPECT_EQ(json_number(json, "navigation_tolerance_m"), 1.0);
  // The hold was flown: more than 600 s of sim time after the goal was sent.
  EXPECT_GT(json_number(json, "travel_time_s"), 600.0);
  EXPECT_NE(r.out.find("reached by the navigation estimate"), std::string::npos) << r.out;
  fs::remove_all(dir);
  // A bad value is refused naming the option.
  const auto bad = run({bin("taut"), "sim", mission("fig6a"), "--hold-s", "-5", "--out", dir}, 30);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--hold-s"), std::string::npos) << bad.err;
  fs::remove_all(dir);
}

// A small batch of each family: every mission flown, none collides, the CSV has a row per
// mission, and the online travel time is close to (random fields) or within a bounded factor
// of (walls, d_c 40 m > 2 R_min) the optimum in the fully known map.
TEST(Sim, BatchesOfRandomFieldsAndWallsComplete) {
  const std::string dir = temp_dir("batch");
  const auto r = run({bin("taut"), "sim", "--batch", "4", "--jobs", "2", "--out", dir}, 280);
  std::printf("%s", r.out.c_str());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string csv = slurp(dir + "/batch.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // header + 4 missions
  EXPECT_NE(
      r.out.find("success 4 (100.0 %), collisions 0, timeouts 0, below the required clearance 0"),
      std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/ratio_histogram.png"));
  // Each drawn scenario, as a file `taut plan` takes.
  const auto again = run({bin("taut"), "plan", "--scenario", dir + "/scenarios/random-4.yaml"});
  EXPECT_EQ(again.code, 0) << again.err;
  const std::regex ratio_re(
      "competitive ratio \\([^)]*\\): min ([0-9.]+), p50 ([0-9.]+), p90 ([0-9.]+), max ([0-9.]+)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, ratio_re)) << r.out;
  // Both times end at the goal disc: the online flight cannot beat the offline optimum.
  EXPECT_GE(std::stod(m[1].str()), 1.0);
  EXPECT_LT(std::stod(m[4].str()), 1.3);
  fs::remove_all(dir);

  const auto w = run({bin("taut"), "sim", "--batch", "2", "--family", "wall", "--seed", "1",
                      "--jobs", "2", "--out", dir},
                     280);
  std::printf("%s", w.out.c_str());
  // Around the end of a long wall the vehicle's turn can take it inside d_c (seed 2 passes
  // 29.9 m from the wall with 39 m required; the code before this change did the same at
  // 32.7 m, unflagged). Such a mission is a failure in the table and the exit status.
  const std::regex counts_re(
      "success ([0-9]+) .*collisions ([0-9]+), timeouts ([0-9]+), below the required "
      "clearance ([0-9]+)");
  ASSERT_TRUE(std::regex_search(w.out, m, counts_re)) << w.out;
  const int ok = std::stoi(m[1].str()), too_close = std::stoi(m[4].str());
  EXPECT_EQ(ok + std::stoi(m[2].str()) + std::stoi(m[3].str()) + too_close, 2);
  EXPECT_EQ(w.code, too_close > 0 ? 1 : 0) << w.err;
  // The csv's verdict agrees with its clearance column (39 m required: d_c 40 less 1 m).
  std::istringstream rows(slurp(dir + "/batch.csv"));
  std::string line;
  std::getline(rows, line);
  int flagged = 0;
  while (std::getline(rows, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 18u) << line;
    EXPECT_EQ(f[12] == "1", std::stod(f[10]) >= 39.0) << line;
    EXPECT_EQ(f[17], "0") << "maps with an invalid shape: " << line;
    flagged += f[6] != "collision" && f[12] == "0";
  }
  EXPECT_EQ(flagged, too_close);
  if (ok > 0) {
    ASSERT_TRUE(std::regex_search(w.out, m, ratio_re)) << w.out;
    EXPECT_GE(std::stod(m[1].str()), 1.0);
    EXPECT_LT(std::stod(m[4].str()), 9.0);
  }
  fs::remove_all(dir);
}

// The encounter family (issue 36), one of each geometry (seeds 1-5: speed ratio 0.5, offset
// 0), the vessel reporting itself. Checked apart from the generator: each scenario written is
// a collision course for a vehicle that flew straight at its speed over ground (the vessel's
// true outline comes within 1 m of it), and every flight keeps the required clearance from it.
TEST(Sim, EncountersOfEveryGeometryKeepTheClearanceFromTheVessel) {
  const std::string dir = temp_dir("encounters");
  const auto r = run({bin("taut"), "sim", "--batch", "5", "--family", "encounters", "--contacts",
                      "--jobs", "2", "--out", dir},
                     280);
  std::printf("%s", r.out.c_str());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(
      r.out.find("success 5 (100.0 %), collisions 0, timeouts 0, below the required clearance 0"),
      std::string::npos);
  std::set<std::string> geometries;
  for (const auto& e : fs::directory_iterator(dir + "/scenarios")) {
    const auto sc = scenario::load_scenario(e.path().string());
    const auto moving = sc.moving_obstacles();
    ASSERT_EQ(moving.size(), 1u) << e.path();
    geometries.insert(sc.name.substr(0, sc.name.find("-r0.5")));
    double closest = 1e9;
    const double ground = 1.5 - 0.5144;  // against the 1-knot current
    for (double t = 2.0; t <= 2.0 + 300.0 / ground; t += 0.1) {
      const geometry::Point vehicle(ground * (t - 2.0), 0.0);
      closest = std::min(closest, boost::geometry::distance(vehicle, moving[0].shape_at(t)));
    }
    EXPECT_LT(closest, 1.0) << sc.name << ": not on a collision course";
  }
  EXPECT_EQ(geometries,
            (std::set<std::string>{"encounter-head-on", "encounter-crossing-from-starboard",
                                   "encounter-crossing-from-port", "encounter-overtaking",
                                   "encounter-overtaken"}));
  std::istringstream rows(slurp(dir + "/encounters.csv"));
  std::string line;
  std::getline(rows, line);
  int n = 0;
  while (std::getline(rows, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 9u) << line;
    EXPECT_EQ(f[3], "goal_reached") << line;
    EXPECT_GE(std::stod(f[4]), std::stod(f[5])) << "CPA below the required clearance: " << line;
    ++n;
  }
  EXPECT_EQ(n, 5);
  fs::remove_all(dir);
}

// Harsher water (issue 22): every mission of two families flown at sonar noise x1 and x4
// and navigation noise 0 and 1 m (the sweep's harshest). Budget: 0 collisions, and every
// true track keeps d_c less the stated tolerance (1 m, plus 2 sigma of the navigation noise).
// Before 240d9c9 the bay of walls seed 2 collided here at x4 and 1 m (0.80 m).
// And every map the modeller gave (tens of thousands per family) passes Boost.Geometry's
// is_valid, obstacle by obstacle and C-obstacle by C-obstacle (issue 33, item 3).
TEST(Sim, NoiseSweepOverRandomFieldsAndWallsAndBaysKeepsTheClearance) {
  for (const char* family : {"random", "walls"}) {
    const std::string dir = temp_dir(std::string("sweep-") + family);
    const auto r = run({bin("taut"), "sim", "--batch", "3", "--family", family, "--noise", "1,4",
                        "--nav-noise", "0,1", "--jobs", "2", "--out", dir},
                       600);
    std::printf("%s", r.out.c_str());
    EXPECT_EQ(r.code, 0) << family << ": " << r.out << r.err;
    EXPECT_TRUE(fs::exists(dir + "/sonar-noise-x4.yaml")) << "the level's sonar config is kept";
    std::istringstream rows(slurp(dir + "/batch.csv"));
    std::string line;
    std::getline(rows, line);
    std::map<std::string, int> flights;  // per level
    long maps = 0;
    while (std::getline(rows, line)) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
      ASSERT_EQ(f.size(), 18u) << line;
      maps += std::stol(f[16]);
      EXPECT_EQ(f[17], "0") << family << ": maps with an invalid shape: " << line;
      ++flights[f[0] + "/" + f[1]];
      EXPECT_NE(f[6], "collision") << family << ": " << line;
      EXPECT_GE(std::stod(f[10]), std::stod(f[11])) << family << ": " << line;
      EXPECT_DOUBLE_EQ(std::stod(f[11]), 10.0 - 1.0 - 2.0 * std::stod(f[1])) << line;
    }
    const std::map<std::string, int> expected{{"1/0", 3}, {"1/1", 3}, {"4/0", 3}, {"4/1", 3}};
    EXPECT_EQ(flights, expected) << family;
    EXPECT_GE(maps, 1000) << family;
    EXPECT_NE(
        r.out.find("maps with an invalid obstacle or C-obstacle (Boost.Geometry is_valid): 0 of " +
                   std::to_string(maps)),
        std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("by level"), std::string::npos) << r.out;
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace taut::test

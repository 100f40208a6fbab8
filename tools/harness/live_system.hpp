#pragma once
// The five components launched on this host from a folder's configs, every topic recorded
// into a RunDb, the host watched for stalls. `taut run` flies one mission with it; `taut soak`
// flies leg after leg with the same processes, one recording per leg.

#include <functional>
#include <memory>
#include <string>

#include "common/clock/clock.hpp"
#include "common/dds/participant.hpp"
#include "common/launch/supervisor.hpp"
#include "common/recording/run_db.hpp"
#include "common/scenario/mission.hpp"
#include "common/util/args.hpp"
#include "taut/msg/health.h"
#include "tools/harness/mission_setup.hpp"

namespace taut::harness {

struct LegResult {
  Outcome outcome = Outcome::kFailed;
  std::string reason;
  double goal_sim_s = 0, end_sim_s = 0;
};

// The recorder's participant profile from --recorder-profile: by default, with the components
// on the default profile (shared memory and loopback UDP) of our QoS file, loopback UDP only. A
// shared-memory reader shares a lock with each writer (its port), and the recorder runs below the
// components' SCHED_FIFO: a writer waiting on a port the preempted recorder holds is late (priority
// inversion). Over UDP a writer never waits on the recorder.
std::string recorder_profile(const util::Args& a);

// The participants of a flying Taut system already on the domain (components, runners, goal
// and replay writers; not monitors, which only read), found by listening for `wait_s`.
std::vector<std::string> flying_participants(const dds::ParticipantOptions& o, double wait_s);

class LiveSystem {
 public:
  struct Options {
    std::string dir;               // config/, logs/ and system.yaml are written here
    std::uint32_t seed = 0;        // non-zero: replaces every random seed in the configs
    int nice = -5;                 // niceness of the component processes
    int rt_priority = 20;          // 1-99: SCHED_FIFO for the component processes (0: normal)
    bool show_logs = false;        // also copy the components' output to stdout
    std::string runner = "run";    // recorded as the recordings' "runner"
    std::string label;             // progress line prefix, e.g. "leg 3"
    std::string recorder_profile;  // participant profile of the recorder (empty: the system's)
    bool shared_domain = false;    // skip the check that no other Taut system flies there
    ConfigFiles config_files;      // --config: files the components' configs start from
    bool contacts = false;         // --contacts: the vehicle simulator reports moving obstacles
    // The live view: `taut bridge` beside the components, serving the map page and Foxglove
    // at view_bind:view_port (-1: no bridge).
    int view_port = -1;
    std::string view_bind = "127.0.0.1";
    int view_max_clients = 16;
    std::string view_token;     // the bridge's token (beyond loopback); passed in its environment
    bool view_no_auth = false;  // beyond loopback without a token
    // Fault injection: the recorder takes nothing for this long [s, sim] from this long after
    // the goal (0: never).
    double pause_recorder_at_s = 0, pause_recorder_for_s = 0;
  };

  // Writes the configs for `mission` and system.yaml, opens `recording` and starts the
  // components. `a` carries the DDS options (--domain, --qos, --participant-profile, --warp).
  // Throws config::ConfigError on bad configs, std::runtime_error otherwise.
  LiveSystem(const util::Args& a, const scenario::Mission& mission, const Options& o,
             const std::string& recording);
  ~LiveSystem();
  LiveSystem(const LiveSystem&) = delete;
  LiveSystem& operator=(const LiveSystem&) = delete;

  // Waits for every component's Health (ACTIVE or DEGRADED). "" when all are up, else why not.
  std::string wait_ready(double timeout_wall_s);
  // Publishes `leg`'s goal and flies until the goal, a collision, timeout_sim_s after the goal,
  // a stop signal or a component that exited for good. Writes the leg's meta into the recording.
  LegResult fly(const scenario::Mission& leg, double timeout_sim_s);
  // Ends the recording's leg without flying it (e.g. the system never came up).
  void abandon(Outcome outcome, const std::string& reason);
  // Finishes the current recording (host stalls, restarts, losses since it opened) and records
  // into a new file from now on; the latest Health of every process is carried into it.
  void record_to(const std::string& path);
  void set_meta(const std::string& key, const std::string& value);
  // Stops the components, records what was still in flight and finishes the recording.
  // Returns the wall time the stop took [ms].
  double stop();

  void set_label(std::string label);
  // Called with every Health sample as it is recorded.
  void on_health(std::function<void(const msg::Health&)> f);
  const runtime::Clock& clock() const;
  std::vector<launch::ChildStatus> processes() const;
  std::uint64_t recorded() const;  // samples recorded, over every recording

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Has each --config file checked by its component (`taut-X --validate-config FILE`), before
// anything is removed, probed or launched; throws config::ConfigError with the component's
// message (file, line and key).
void validate_config_files(const ConfigFiles& files);

// The LiveSystem options `taut run` and `taut soak` share, from their command line: --seed,
// --nice, --rt-priority, --recorder-profile and --shared-domain; dir and runner as given.
LiveSystem::Options live_options(const util::Args& a, const std::string& dir,
                                 const std::string& runner);

// Writes `text` to `path`; throws std::runtime_error naming the file if it cannot.
void write_file(const std::string& path, const std::string& text);

}  // namespace taut::harness

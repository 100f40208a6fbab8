#pragma once
// The component lifecycle (PX4 modules, Nav2 lifecycle nodes): configure -> activate ->
// run (on a trigger from a reader, at a rate, or both: schedule.hpp) -> deactivate. A Component is
// a thin shell: it creates its readers and writers in configure() and hands samples to a pure
// library in cycle(). The Executor owns the participant, the clock and the Health writer, publishes
// Health at 1 Hz of sim time, and stops within a second of SIGINT or SIGTERM, deleting every
// DDS entity on the way out.

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "common/clock/clock.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/topics.hpp"
#include "common/dds/writer.hpp"
#include "common/status/schedule.hpp"
#include "common/status/status.hpp"
#include "common/util/stats.hpp"

namespace taut::runtime {

// What a component is, for --help, --print-interface and Health.
struct ComponentInfo {
  std::string name;     // binary and Health name, e.g. "taut-planner"
  std::string summary;  // one line
  std::vector<dds::TopicSpec> inputs;
  std::vector<dds::TopicSpec> outputs;  // Health is added by the runtime
};

// What a component's cycle gets: its participant and clock, and the Status it reports.
class Context : public Status {
 public:
  Context(dds::Participant& p, const Clock& c) : participant_(p), clock_(c) {}
  dds::Participant& participant() { return participant_; }
  const Clock& clock() const { return clock_; }
  double now() const { return clock_.now(); }

  // Wakes the run loop (pass as a reader's on_event).
  void trigger();
  bool consume_trigger() { return triggered_.exchange(false); }
  bool triggered() const { return triggered_.load(); }
  // Why the current cycle runs (set by the executor before cycle()).
  Wake wake() const { return wake_; }
  void set_wake(Wake w) { wake_ = w; }

 private:
  dds::Participant& participant_;
  const Clock& clock_;
  std::atomic<bool> triggered_{false};
  Wake wake_ = Wake::kRate;
};

class Component {
 public:
  virtual ~Component() = default;
  virtual Schedule schedule() const = 0;
  virtual void configure(Context& ctx) = 0;  // create readers and writers
  virtual void activate(Context& /*ctx*/) {}
  // One cycle; returns whether it found new input (schedule.hpp: what holds a triggered
  // schedule's watchdog off). ctx.wake() says why it runs.
  virtual bool cycle(Context& ctx, double now_s) = 0;
  virtual void deactivate(Context& /*ctx*/) {}
};

struct ExecutorOptions {
  dds::ParticipantOptions participant;
  double warp = 1.0;
  double epoch_unix_s = 0.0;
  double health_period_s = 1.0;  // sim time
  double max_run_s = 0.0;        // wall seconds; 0 = until stopped
};

// Runs one component to completion; returns the process exit code.
int run_component(const ComponentInfo& info, std::unique_ptr<Component> component,
                  const ExecutorOptions& options);

// What a component's logic reports (mode, errors, counters, latencies) into a Health sample;
// latencies go from sim time to wall time at `warp`, ages stay sim time. The executor's
// HealthReporter and `taut sim` share it.
void fill_status(msg::Health& h, const Status& st, double warp);

// Builds and publishes Health samples for a participant's endpoints.
class HealthReporter {
 public:
  HealthReporter(dds::Participant& p, std::string component_name);
  void publish(const Context& ctx, msg::ComponentState state, const util::Window& cycles);
  // Waits (bounded) until monitors acknowledged the samples written so far.
  void flush(double timeout_s) { writer_.flush(timeout_s); }

 private:
  dds::Writer<msg::Health> writer_;
  dds::Participant& participant_;
  std::string name_;
  std::string host_;
};

}  // namespace taut::runtime

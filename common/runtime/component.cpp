#include "common/runtime/component.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "common/runtime/signals.hpp"
#include "common/status/memory.hpp"

namespace taut::runtime {

void Context::trigger() {
  triggered_ = true;
  StopSignal::notify();
}

namespace {
std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}
}  // namespace

HealthReporter::HealthReporter(dds::Participant& p, std::string component_name)
    : writer_(p, dds::topics::kHealth),
      participant_(p),
      name_(std::move(component_name)),
      host_(host_name()) {}

void HealthReporter::publish(const Context& ctx, msg::ComponentState state,
                             const util::Window& cycles) {
  msg::Health h;
  const double now = ctx.now();
  h.component_name(name_);
  h.host(host_);
  h.pid(static_cast<std::uint32_t>(getpid()));
  h.state(state);
  for (const auto& e : participant_.endpoints()) {
    msg::TopicHealth t;
    t.topic(e->topic);
    t.is_writer(e->is_writer);
    t.matched(e->matched);
    t.samples(e->samples);
    t.deadline_misses(e->deadline_misses);
    t.liveliness_changes(e->liveliness_changes);
    t.alive_writers(e->alive_writers);
    t.lost(e->lost);
    t.rejected(e->rejected);
    const double last = e->last_sample_s;
    t.last_sample_age_s(last < 0.0 ? -1.0 : std::max(0.0, now - last));
    t.deadline_s(e->deadline_s);
    t.max_gap_s(e->max_gap_s);
    h.topics().push_back(std::move(t));
  }
  const auto s = cycles.summary();
  h.cycles(cycles.total_count());
  h.cycle_p50_s(s.p50);
  h.cycle_p99_s(s.p99);
  h.cycle_max_s(cycles.all_time_max());
  fill_status(h, ctx, ctx.clock().warp());
  // Every component: its process's usage, for soaks and monitors on any machine.
  const ProcessUsage use = process_usage();
  for (const auto& [name, value] :
       {std::pair{Counter::kCpuTimeMs, static_cast<std::uint64_t>(use.cpu_s * 1e3)},
        {Counter::kRssKib, use.rss_bytes / 1024},
        {Counter::kMajorPageFaults, use.major_faults}}) {
    msg::Counter c;
    c.name(std::string(to_string(name)));
    c.value(value);
    h.counters().push_back(std::move(c));
  }
  writer_.write(h, now, now, now);
}

void fill_status(msg::Health& h, const Status& st, double warp) {
  h.mode(st.mode());
  h.errors(st.errors());
  h.last_error(st.last_error());
  h.notes(st.notes());
  for (const auto& [name, value] : st.counters()) {
    msg::Counter c;
    c.name(name);
    c.value(value);
    h.counters().push_back(std::move(c));
  }
  for (const auto& l : st.latencies()) {
    msg::Latency m;
    m.name(l.name);
    m.count(l.count);
    // Components measure in sim time; a latency is compute and transport, so wall time; an age
    // stays sim time, as the limits it is held to are.
    const double w = l.age ? 1.0 : warp;
    m.sim_time(l.age);
    m.p50_s(l.p50_s / w);
    m.p99_s(l.p99_s / w);
    m.max_s(l.max_s / w);
    h.latencies().push_back(std::move(m));
  }
}

int run_component(const ComponentInfo& info, std::unique_ptr<Component> component,
                  const ExecutorOptions& options) {
  using std::chrono::system_clock;
  const Clock clock(options.warp, options.epoch_unix_s);
  dds::ParticipantOptions popts = options.participant;
  popts.warp = options.warp;
  if (popts.name.empty() || popts.name == "taut") popts.name = info.name;

  {
    dds::Participant participant(popts);
    Context ctx(participant, clock);
    HealthReporter health(participant, info.name);
    util::Window cycles(1000);
    // Owned here, so it goes before ctx and the participant on every path, exceptions too.
    const std::unique_ptr<Component> comp = std::move(component);

    health.publish(ctx, msg::STATE_UNCONFIGURED, cycles);
    comp->configure(ctx);
    health.publish(ctx, msg::STATE_INACTIVE, cycles);
    comp->activate(ctx);

    const Schedule sched = comp->schedule();
    CycleTimer timer(sched, clock.now());
    double next_health = clock.now();
    const auto started = std::chrono::steady_clock::now();
    // With no rate, wake now and then anyway to publish Health and notice stop requests.
    const double idle_s = 0.1 * options.warp;
    bool cycle_failed = false;  // the last cycle threw

    while (!StopSignal::requested()) {
      if (options.max_run_s > 0.0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() >=
              options.max_run_s) {
        break;
      }
      const double wake_at = std::min({next_health, timer.next_s(), clock.now() + idle_s});
      StopSignal::wait_until(clock.to_wall(wake_at),
                             [&] { return sched.on_trigger && ctx.triggered(); });
      if (StopSignal::requested()) break;

      double now = clock.now();
      const bool by_trigger = sched.on_trigger && ctx.consume_trigger();
      if (by_trigger || timer.due(now)) {
        const Wake why = by_trigger ? Wake::kInput : Wake::kRate;
        ctx.set_wake(why);
        const auto t0 = std::chrono::steady_clock::now();
        bool took_input = false;
        try {
          took_input = comp->cycle(ctx, now);
          cycle_failed = false;
        } catch (const std::exception& e) {
          // DEGRADED until a cycle succeeds: the error is in Health, the state says so too.
          ctx.report_error(std::string("cycle: ") + e.what());
          cycle_failed = true;
        }
        // A wake that found nothing did no work: it is not a cycle of the statistics.
        if (took_input || why == Wake::kRate) {
          cycles.add(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        timer.ran(now, why, took_input);
      }
      now = clock.now();
      if (now >= next_health) {
        health.publish(
            ctx, ctx.degraded() || cycle_failed ? msg::STATE_DEGRADED : msg::STATE_ACTIVE, cycles);
        next_health += options.health_period_s;
        if (next_health < now) next_health = now + options.health_period_s;
      }
    }
    comp->deactivate(ctx);
    health.publish(ctx, msg::STATE_FINALIZED, cycles);
    health.flush(0.3);  // the last word reaches the monitors before the entities go
  }
  if (StopSignal::signal_number() != 0) {
    std::fprintf(stderr, "%s: stopped by signal %d\n", info.name.c_str(),
                 StopSignal::signal_number());
  }
  return 0;
}

}  // namespace taut::runtime

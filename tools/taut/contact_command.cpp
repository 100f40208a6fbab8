// taut contact: publishes a moving obstacle on taut/contacts, as an AIS receiver or another
// vehicle would: once, or again every --every seconds (dead-reckoned from its velocity) until
// stopped, so that the planner and the modeller keep it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "common/clock/clock.hpp"
#include "common/dds/writer.hpp"
#include "common/runtime/signals.hpp"
#include "common/scenario/scenario.hpp"
#include "common/util/text.hpp"
#include "components/common/contacts.hpp"
#include "tool_support.hpp"

namespace taut::cli {

namespace {

// The Contact the options describe (stamped later), or nullopt after saying on stderr what is
// wrong.
std::optional<msg::Contact> contact_of(const util::Args& a, const std::string& id) {
  auto pair = [&](const char* key, double& x, double& y) {
    if (parse_pair(a.get(key), x, y)) return true;
    std::fprintf(stderr,
                 "taut contact: --%s: expected N,E in metres or metres per second, got '%s'\n", key,
                 a.get(key).c_str());
    return false;
  };
  msg::Contact c;
  c.id(id);
  double n = 0, e = 0;
  if (!a.has("at")) {
    std::fprintf(stderr, "taut contact: --at N,E is required (its position, world NED [m])\n");
    return std::nullopt;
  }
  if (!pair("at", n, e)) return std::nullopt;
  if (!(std::abs(n) <= scenario::kBound_m && std::abs(e) <= scenario::kBound_m)) {
    std::fprintf(stderr, "taut contact: --at %s is beyond the scenario bound of %g m\n",
                 a.get("at").c_str(), scenario::kBound_m);
    return std::nullopt;
  }
  c.position_m().x(n);
  c.position_m().y(e);
  if (!pair("velocity", n, e)) return std::nullopt;
  c.velocity_mps().x(n);
  c.velocity_mps().y(e);
  c.radius_m(a.get_double("radius"));
  if (!a.get("outline").empty()) {
    // "N,E;N,E;...": the outline at the stamp, world NED.
    for (const std::string& point : util::split(a.get("outline"), ';')) {
      msg::Vec2 p;
      if (!parse_pair(point, n, e)) {
        std::fprintf(stderr,
                     "taut contact: --outline: expected N,E;N,E;... in metres, got '%s' in '%s'\n",
                     point.c_str(), a.get("outline").c_str());
        return std::nullopt;
      }
      p.x(n);
      p.y(e);
      c.outline().points().push_back(p);
    }
    c.radius_m(0.0);
    // Either way round: Taut's rings run counter-clockwise in (north, east).
    double twice_area = 0;
    const auto& pts = c.outline().points();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto& p = pts[i];
      const auto& q = pts[(i + 1) % pts.size()];
      twice_area += p.x() * q.y() - q.x() * p.y();
    }
    if (twice_area < 0) std::reverse(c.outline().points().begin(), c.outline().points().end());
  }
  double sp = 0, sv = 0;
  if (!parse_pair(a.get("sigma"), sp, sv)) {
    std::fprintf(stderr, "taut contact: --sigma: expected POSITION_M,VELOCITY_MPS, got '%s'\n",
                 a.get("sigma").c_str());
    return std::nullopt;
  }
  c.position_sigma_m(sp);
  c.velocity_sigma_mps(sv);
  c.timeout_s(a.get_double("timeout"));
  // The planner's and the modeller's own check, so that what they would refuse is refused here.
  if (std::string why = components::invalid_contact(c); !why.empty()) {
    std::fprintf(stderr, "taut contact: %s\n", why.c_str());
    return std::nullopt;
  }
  return c;
}

// `c` moved on by its velocity over dt [s] (position and outline).
void dead_reckon(msg::Contact& c, double dt) {
  const double dn = c.velocity_mps().x() * dt, de = c.velocity_mps().y() * dt;
  c.position_m().x(c.position_m().x() + dn);
  c.position_m().y(c.position_m().y() + de);
  for (auto& p : c.outline().points()) {
    p.x(p.x() + dn);
    p.y(p.y() + de);
  }
}

}  // namespace

int contact(const std::vector<std::string>& args) {
  util::Args a;
  a.positional("ID", "the contact's id, 1-64 characters (an MMSI, a vehicle's name)")
      .option("at", "N,E", "its position at the first report [m, world NED] (required)")
      .option("velocity", "N,E", "its velocity over ground [m/s, world NED]", "0,0")
      .number("radius", "M", "its extent: a disc of this radius around --at [m]", "5", 0.0, 10000.0)
      .option("outline", "N,E;...",
              "its outline at the first report instead of a disc [m, world NED], a valid polygon",
              "")
      .option("sigma", "POSITION_M,VELOCITY_MPS",
              "1-sigma of the position and of each velocity component", "0,0")
      .number("timeout", "S", "the readers forget it this long after its last report [s]", "10",
              0.001, 3600.0)
      .number("every", "S",
              "report again every S seconds of sim time, moved on by its velocity (0: once)", "1",
              0.0, 3600.0)
      .number("for", "S", "stop after S wall seconds (0: until SIGINT)", "0", 0.0, 1000000000.0)
      .number("match-timeout", "S",
              "exit 1 if no reader of taut/contacts (a planner, a modeller, a recorder) has "
              "matched within S wall seconds",
              "30", 0.1, 3600.0);
  if (int rc = parse_or_exit(a, args, "taut contact ID --at N,E [options]",
                             "Publishes a contact (a moving obstacle with id ID) on taut/contacts, "
                             "once at least one reader has matched, and reports it again every "
                             "--every seconds where its velocity has taken it, until stopped. "
                             "Exit 0, 1 when no reader matched in time, 2 bad input.");
      rc >= 0) {
    return rc;
  }
  auto c = contact_of(a, a.positionals().at(0));
  if (!c) return 2;
  const double every_s = a.get_double("every"), seconds = a.get_double("for");
  try {
    const auto opts = runtime::runtime_options(a);
    const runtime::Clock clock(opts.warp, opts.epoch_unix_s);
    JoinLog joins;
    auto participant = tool_participant(a, "taut-contact", &joins, "contacts");
    auto writer = std::make_unique<dds::Writer<msg::Contact>>(*participant, dds::topics::kContacts);
    Rejoins rejoins("taut contact", a);
    auto rejoin = [&] {
      writer.reset();
      participant.reset();
      joins.forget();
      participant = tool_participant(a, "taut-contact", &joins, "contacts");
      writer = std::make_unique<dds::Writer<msg::Contact>>(*participant, dds::topics::kContacts);
    };
    const double match_s = a.get_double("match-timeout");
    const auto match_by = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(match_s));
    while (writer->counters().matched.load() == 0 && !runtime::StopSignal::requested() &&
           std::chrono::steady_clock::now() < match_by) {
      if (rejoins.due(joins)) rejoin();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (writer->counters().matched.load() == 0) {
      std::fprintf(stderr, "taut contact: no reader matched: %s\n",
                   nothing_found(a, match_s).c_str());
      return 1;
    }
    double stamp = clock.now();
    writer->write(*c, stamp, stamp, stamp);
    std::printf("contact '%s' published at (%g, %g) m, velocity (%g, %g) m/s, sim time %.3f s\n",
                c->id().c_str(), c->position_m().x(), c->position_m().y(), c->velocity_mps().x(),
                c->velocity_mps().y(), stamp);
    std::fflush(stdout);
    const auto until = std::chrono::system_clock::now() +
                       std::chrono::duration_cast<std::chrono::system_clock::duration>(
                           std::chrono::duration<double>(seconds > 0 ? seconds : 1e9));
    while (every_s > 0 && !runtime::StopSignal::requested() &&
           std::chrono::system_clock::now() < until) {
      runtime::StopSignal::wait_until(
          std::min(until, std::chrono::system_clock::now() + std::chrono::milliseconds(50)),
          [] { return false; });
      const double now = clock.now();
      if (now - stamp < every_s) continue;
      dead_reckon(*c, now - stamp);
      stamp = now;
      writer->write(*c, stamp, stamp, stamp);
    }
    writer->flush(0.5);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut contact: %s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace taut::cli

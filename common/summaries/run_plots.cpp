#include "common/summaries/run_plots.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "common/geometry/geometry.hpp"
#include "common/plot/figure.hpp"

namespace taut::analysis {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;
using plot::Color;
using plot::Points;
using plot::Style;

// Map coordinates: east to the right, north up.
std::array<double, 2> en(double north, double east) { return {east, north}; }

Points ring_points(const msg::Ring& r) {
  Points p;
  for (const auto& v : r.points()) p.push_back(en(v.x(), v.y()));
  return p;
}

Points ring_points(const geometry::Ring& r) {
  Points p;
  for (const auto& v : r) p.push_back(en(v.x(), v.y()));
  return p;
}

struct Box {
  double x0 = 1e18, x1 = -1e18, y0 = 1e18, y1 = -1e18;
  void add(const std::array<double, 2>& p) {
    x0 = std::min(x0, p[0]);
    x1 = std::max(x1, p[0]);
    y0 = std::min(y0, p[1]);
    y1 = std::max(y1, p[1]);
  }
};

// The state nearest in time to `t` (states are in time order).
const msg::VehicleState* state_at(const std::vector<msg::VehicleState>& s, double t) {
  if (s.empty()) return nullptr;
  auto it = std::lower_bound(s.begin(), s.end(), t, [](const msg::VehicleState& a, double v) {
    return a.header().stamp_s() < v;
  });
  if (it == s.end()) return &s.back();
  if (it != s.begin() && t - (it - 1)->header().stamp_s() < it->header().stamp_s() - t) --it;
  return &*it;
}

double unwrap(double prev_deg, double deg) {
  while (deg - prev_deg > 180) deg -= 360;
  while (deg - prev_deg < -180) deg += 360;
  return deg;
}

}  // namespace

std::vector<std::string> draw_run_plots(const RunData& d, const scenario::Mission& mission,
                                        const std::string& dir) {
  const auto& sc = mission.scenario;
  const double goal_sim = meta_number(d, "goal_sim_s");
  const double end_sim = meta_number(d, "end_sim_s") > 0 ? meta_number(d, "end_sim_s") : 1e18;
  std::vector<const msg::VehicleState*> track;
  for (const auto& s : d.states) {
    if (s.header().stamp_s() >= goal_sim && s.header().stamp_s() <= end_sim) track.push_back(&s);
  }

  // ---- Map (Fig. 6) ----
  const auto outcome = d.meta.find("outcome");
  plot::Figure map(1100, 850,
                   "Mission " + mission.params.name +
                       (outcome == d.meta.end() ? std::string() : " (" + outcome->second + ")"));
  map.set_labels("east [m]", "north [m]");
  Box box;
  box.add(en(sc.start.x(), sc.start.y()));
  box.add(en(sc.goal.x(), sc.goal.y()));
  // A moving obstacle is drawn where it was every 20 s of the mission (a trail, fading into
  // the past) and where it was at the end.
  std::vector<double> trail_times;
  const double trail_end = end_sim < 1e17  ? end_sim
                           : track.empty() ? goal_sim
                                           : track.back()->header().stamp_s();
  if (sc.has_moving()) {
    for (double t = goal_sim; t < trail_end; t += 20.0) trail_times.push_back(t);
    trail_times.push_back(trail_end);
  }
  for (const auto& o : sc.obstacles) {
    if (!o.moving()) {
      for (const auto& p : ring_points(o.shape.outer())) box.add(p);
      continue;
    }
    for (double t : trail_times) {
      for (const auto& p : ring_points(o.shape_at(t).outer())) box.add(p);
    }
  }
  for (const auto* s : track) box.add(en(s->truth().x_m(), s->truth().y_m()));
  const double pad = std::max(20.0, 0.08 * std::max(box.x1 - box.x0, box.y1 - box.y0));
  map.set_limits(box.x0 - pad, box.x1 + pad, box.y0 - pad, box.y1 + pad, true);

  const Style sonar{{0.2, 0.6, 0.3, 0.35}, {0.3, 0.8, 0.4, 0.06}, 0.6, {}};
  const Style truth_obstacle{{0.25, 0.25, 0.25, 1}, {0.45, 0.45, 0.45, 0.55}, 1.2, {}};
  const Style c_obstacle{{0.85, 0.2, 0.15, 0.9}, {0.95, 0.4, 0.3, 0.12}, 1.0, {5, 3}};
  const Style modelled{{0.1, 0.3, 0.9, 1}, {0.1, 0.3, 0.9, 0.15}, 1.4, {}};
  const Style old_path{{0.95, 0.55, 0.1, 0.8}, {0, 0, 0, 0}, 1.0, {}};
  const Style last_path{{0.95, 0.5, 0.0, 1}, {0, 0, 0, 0}, 2.0, {6, 3}};
  const Style track_style{{0, 0, 0, 1}, {0, 0, 0, 0}, 2.2, {}};
  // Sonar footprints, every 10 s of sim time.
  double next_ping = -1e18;
  for (double t : d.ping_stamps_s) {
    if (t < goal_sim || t > end_sim || t < next_ping) continue;
    next_ping = t + 10.0;
    const auto* s = state_at(d.states, t);
    if (!s) continue;
    const auto sec =
        geometry::sector(geometry::Point(s->nav().x_m(), s->nav().y_m()), s->nav().psi_rad(),
                         d.sonar_fov_rad / 2, 1.0, d.sonar_range_m, 12);
    map.polygon(ring_points(sec.outer()), sonar);
  }
  for (const auto& o : sc.obstacles) {
    if (!o.moving()) {
      map.polygon(ring_points(o.shape.outer()), truth_obstacle);
      continue;
    }
    for (std::size_t i = 0; i < trail_times.size(); ++i) {
      // Older positions fainter; the last as solid as a still obstacle.
      const double f = static_cast<double>(i + 1) / static_cast<double>(trail_times.size());
      Style faded = truth_obstacle;
      faded.stroke.a = 0.15 + 0.85 * f;
      faded.fill.a = 0.05 + 0.5 * f;
      map.polygon(ring_points(o.shape_at(trail_times[i]).outer()), faded);
    }
  }
  for (const auto& c : d.last_map.c_obstacles())
    map.polygon(ring_points(c.shape().outer()), c_obstacle);
  for (const auto& o : d.last_map.obstacles())
    map.polygon(ring_points(o.shape().outer()), modelled);
  // Planned paths over time: one every 10 s of sim time, then the last.
  double next_path = -1e18;
  const msg::PlannedPath* last = nullptr;
  for (const auto& p : d.paths) {
    if (p.header().stamp_s() < goal_sim || p.header().stamp_s() > end_sim || p.segments().empty())
      continue;
    last = &p;
    if (p.header().stamp_s() < next_path) continue;
    next_path = p.header().stamp_s() + 10.0;
    Points pts{en(p.segments().front().start_m().x(), p.segments().front().start_m().y())};
    for (const auto& s : p.segments()) pts.push_back(en(s.end_m().x(), s.end_m().y()));
    map.polyline(pts, old_path);
  }
  if (last) {
    Points pts{en(last->segments().front().start_m().x(), last->segments().front().start_m().y())};
    for (const auto& s : last->segments()) pts.push_back(en(s.end_m().x(), s.end_m().y()));
    map.polyline(pts, last_path);
  }
  Points tr;
  for (const auto* s : track) tr.push_back(en(s->truth().x_m(), s->truth().y_m()));
  map.polyline(tr, track_style);
  const auto st = en(sc.start.x(), sc.start.y());
  const auto gl = en(sc.goal.x(), sc.goal.y());
  map.marker(st[0], st[1], {{0, 0.5, 0, 1}, {0.2, 0.8, 0.2, 1}, 1.5, {}}, 10, "start");
  map.marker(gl[0], gl[1], {{0.6, 0, 0, 1}, {0.9, 0.1, 0.1, 1}, 1.5, {}}, 10, "goal");
  // Current arrow, top left: 1 m/s drawn as 10% of the map's width.
  const auto& cur = mission.params.current;
  if (cur.speed_mps > 0) {
    const double len = 0.1 * (box.x1 - box.x0 + 2 * pad) * cur.speed_mps;
    const double flow = cur.direction_deg / kDeg;
    const double ax = box.x0 - pad / 2 + len, ay = box.y1 + pad / 2 - len;
    char label[64];
    std::snprintf(label, sizeof label, "current %.2f m/s", cur.speed_mps);
    map.arrow(ax, ay, ax + len * std::sin(flow), ay + len * std::cos(flow),
              {{0.1, 0.4, 0.8, 1}, {0, 0, 0, 0}, 2.0, {}}, label);
  }
  map.legend("true obstacle", truth_obstacle);
  map.legend("modelled polygon", modelled);
  map.legend("C-obstacle (d_c)", c_obstacle);
  map.legend("sonar footprint", sonar);
  map.legend("planned path (every 10 s)", old_path);
  map.legend("last planned path", last_path);
  map.legend("true track", track_style);

  // ---- Headings (Fig. 7) ----
  plot::Figure heading(
      1100, 500,
      "Headings: desired course psi_d, heading reference psi_r (eq. 7), vehicle heading psi");
  heading.set_labels("time since the goal was sent [s, sim]", "angle [deg, clockwise from north]");
  Points psi, psi_d, psi_r;
  double lo = 1e18, hi = -1e18, prev = 0;
  bool first = true;
  auto add = [&](Points& pts, double t, double rad) {
    double deg = rad * kDeg;
    deg = pts.empty() ? (first ? deg : unwrap(prev, deg)) : unwrap(pts.back()[1], deg);
    first = false;
    prev = deg;
    pts.push_back({t - goal_sim, deg});
    lo = std::min(lo, deg);
    hi = std::max(hi, deg);
  };
  for (const auto* s : track) add(psi, s->header().stamp_s(), s->truth().psi_rad());
  for (const auto& p : d.paths) {
    if (p.header().stamp_s() >= goal_sim && p.header().stamp_s() <= end_sim &&
        p.status() != msg::PathStatus::PATH_NO_GOAL) {
      add(psi_d, p.header().stamp_s(), p.desired_heading_rad());
    }
  }
  for (const auto& c : d.commands) {
    if (c.header().stamp_s() >= goal_sim && c.header().stamp_s() <= end_sim &&
        c.mode() != msg::AutopilotMode::AUTOPILOT_IDLE) {
      add(psi_r, c.header().stamp_s(), c.heading_ref_rad());
    }
  }
  const double t_end = psi.empty() ? 1 : psi.back()[0];
  if (!(hi > lo)) {
    lo = -10;
    hi = 10;
  }
  heading.set_limits(0, std::max(1.0, t_end), lo - 10, hi + 10, false);
  const Style sd{{0.1, 0.3, 0.9, 1}, {0, 0, 0, 0}, 1.6, {}};
  const Style sr{{0.85, 0.2, 0.15, 1}, {0, 0, 0, 0}, 1.2, {5, 3}};
  const Style sp{{0, 0, 0, 1}, {0, 0, 0, 0}, 1.6, {}};
  heading.polyline(psi_d, sd);
  heading.polyline(psi_r, sr);
  heading.polyline(psi, sp);
  heading.legend("psi_d (planner, course to make good)", sd);
  heading.legend("psi_r (autopilot, after eq. 7)", sr);
  heading.legend("psi (vehicle, true)", sp);

  std::vector<std::string> files{dir + "/map.png", dir + "/map.svg", dir + "/heading.png",
                                 dir + "/heading.svg"};
  map.save_png(files[0]);
  map.save_svg(files[1]);
  heading.save_png(files[2]);
  heading.save_svg(files[3]);
  return files;
}

RunOutputs write_run_outputs(const RunData& data, const scenario::Mission& mission,
                             const std::string& dir, bool plots) {
  RunOutputs out;
  out.summary = summarize_run(data, mission);
  out.text = summary_text(out.summary);
  const std::pair<std::string, std::string> files[] = {
      {dir + "/summary.json", summary_json(out.summary)}, {dir + "/summary.txt", out.text}};
  for (const auto& [path, text] : files) {
    std::ofstream f(path);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + path);
  }
  if (plots) out.plots = draw_run_plots(data, mission, dir);
  return out;
}

}  // namespace taut::analysis

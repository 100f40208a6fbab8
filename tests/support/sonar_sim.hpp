#pragma once
// A scripted sonar survey for tests and benchmarks: the vehicle flies waypoints at constant
// speed, the emulator pings at a rate against a scenario's true obstacles, the modeller
// builds its map from the images, and the true hits the sonar could detect are collected as
// the seen boundary for the evaluation.
#include <cmath>
#include <vector>

#include "common/mapping/map_eval.hpp"
#include "common/mapping/modeller.hpp"
#include "common/scenario/scenario.hpp"
#include "common/sonar/sonar.hpp"

namespace taut::test {

inline mapping::SonarScan scan_of(const sonar::Frame& f, const sonar::SonarParams& p) {
  mapping::SonarScan s;
  s.beams = f.beams;
  s.bins = f.bins;
  s.range_min_m = f.range_min_m;
  s.range_resolution_m = f.range_resolution_m;
  s.range_max_m = f.range_max_m;
  s.fov_rad = p.fov_horizontal_deg * M_PI / 180.0;
  s.beam_angles_rad = f.beam_angles_rad.data();
  s.intensity = f.intensity.data();
  return s;
}

struct Survey {
  sonar::SonarParams sonar;
  mapping::ModellerParams modeller;
  double speed_mps = 1.5;
  double rate_hz = 15.0;
  double nav_noise_m = 0.0;        // white noise on the pose the modeller is given
  double detect_threshold = 50.0;  // seen boundary: true hits with a mean echo above this
};

struct SurveyResult {
  mapping::Map map;
  std::vector<geometry::Point> seen;
  mapping::EvalResult eval;
  int frames = 0;
};

inline std::vector<geometry::Polygon> shapes(const scenario::Scenario& s, bool known_only) {
  std::vector<geometry::Polygon> out;
  for (const auto& o : s.obstacles) {
    if (!known_only || o.known) out.push_back(o.shape);
  }
  return out;
}

inline SurveyResult fly_survey(const scenario::Scenario& sc,
                               const std::vector<geometry::Point>& waypoints, const Survey& cfg) {
  sonar::Emulator emu(cfg.sonar);
  const sonar::World world(shapes(sc, false));
  mapping::Modeller modeller(cfg.modeller, shapes(sc, true));
  mapping::SeenBoundary seen;
  std::mt19937_64 rng(99);
  std::normal_distribution<double> noise(0.0, 1.0);
  SurveyResult r;
  const double dt = 1.0 / cfg.rate_hz;
  double t = 0.0;
  for (std::size_t w = 0; w + 1 < waypoints.size(); ++w) {
    const auto& a = waypoints[w];
    const auto& b = waypoints[w + 1];
    const double len = std::hypot(b.x() - a.x(), b.y() - a.y());
    const double psi = std::atan2(b.y() - a.y(), b.x() - a.x());
    const int steps = static_cast<int>(len / (cfg.speed_mps * dt));
    for (int i = 0; i < steps; ++i) {
      const double s = i * cfg.speed_mps * dt;
      const sonar::Pose truth{a.x() + s * std::cos(psi), a.y() + s * std::sin(psi), psi};
      const sonar::Frame f = emu.ping(truth, t, world);
      for (int k = 0; k < f.beams; ++k) {
        const auto kb = static_cast<std::size_t>(k);
        if (f.true_echo_mean[kb] < cfg.detect_threshold) continue;
        const double bearing = psi + static_cast<double>(f.beam_angles_rad[kb]);
        seen.add({truth.x_m + f.true_range_m[kb] * std::cos(bearing),
                  truth.y_m + f.true_range_m[kb] * std::sin(bearing)});
      }
      mapping::Pose nav{truth.x_m + cfg.nav_noise_m * noise(rng),
                        truth.y_m + cfg.nav_noise_m * noise(rng), psi};
      modeller.update(scan_of(f, cfg.sonar), nav, t);
      ++r.frames;
      t += dt;
    }
  }
  r.map = modeller.map();
  r.seen = seen.points();
  std::vector<mapping::TruthObstacle> truth;
  for (const auto& o : sc.obstacles) truth.push_back({o.name, o.shape});
  std::vector<geometry::Point> seen_unknown;  // known obstacles are on the map by definition
  for (const auto& p : r.seen) {
    bool on_known = false;
    for (const auto& o : sc.obstacles)
      on_known = on_known || (o.known && boost::geometry::distance(p, o.shape) < 0.5);
    if (!on_known) seen_unknown.push_back(p);
  }
  r.seen = std::move(seen_unknown);
  r.eval = mapping::evaluate(r.map, truth, r.seen);
  return r;
}

}  // namespace taut::test

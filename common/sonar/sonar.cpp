#include "common/sonar/sonar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace taut::sonar {

World::World(const std::vector<geometry::Polygon>& obstacles) {
  for (const auto& p : obstacles) add(p);
}

void World::add(const geometry::Polygon& obstacle) {
  auto add_ring = [&](const geometry::Ring& r) {
    for (std::size_t i = 0; i + 1 < r.size(); ++i) {
      edges_.push_back({r[i].x(), r[i].y(), r[i + 1].x(), r[i + 1].y()});
    }
  };
  add_ring(obstacle.outer());
  for (const auto& h : obstacle.inners()) add_ring(h);
}

void World::edges_near(double x, double y, double radius, std::vector<const Edge*>& out) const {
  out.clear();
  for (const auto& e : edges_) {
    if (std::max(e.ax, e.bx) < x - radius || std::min(e.ax, e.bx) > x + radius ||
        std::max(e.ay, e.by) < y - radius || std::min(e.ay, e.by) > y + radius) {
      continue;
    }
    out.push_back(&e);
  }
}

Hit cast_ray(double x, double y, double a, double max_range,
             const std::vector<const World::Edge*>& edges) {
  const double dx = std::cos(a), dy = std::sin(a);
  Hit best{std::numeric_limits<double>::infinity(), 0.0};
  for (const World::Edge* e : edges) {
    // Solve (x, y) + t (dx, dy) = A + s (B - A), t >= 0, s in [0, 1].
    const double ex = e->bx - e->ax, ey = e->by - e->ay;
    const double denom = dx * ey - dy * ex;
    if (std::abs(denom) < 1e-12) continue;  // parallel: grazing rays see nothing
    const double wx = e->ax - x, wy = e->ay - y;
    const double t = (wx * ey - wy * ex) / denom;
    const double s = (wx * dy - wy * dx) / denom;
    if (t < 0.0 || t > max_range || s < 0.0 || s > 1.0 || t >= best.range_m) continue;
    const double len = std::hypot(ex, ey);
    // Edge normal (-ey, ex)/len; incidence cosine against the ray direction.
    best = {t, std::abs(dx * -ey + dy * ex) / len};
  }
  return best;
}

Emulator::Emulator(SonarParams p)
    : p_(p),
      state_(0x9E3779B97F4A7C15ull ^
             (static_cast<std::uint64_t>(p.seed) * 0xBF58476D1CE4E5B9ull + 1)),
      gauss_rng_(p.seed) {
  // Inverse CDF of Rayleigh with E[x^2] = 2 sigma^2 = 1: x = sqrt(-ln(1 - u)), at bin centres.
  for (std::size_t i = 0; i < rayleigh_table_.size(); ++i) {
    const double u = (static_cast<double>(i) + 0.5) / static_cast<double>(rayleigh_table_.size());
    rayleigh_table_[i] = static_cast<float>(std::sqrt(-std::log(1.0 - u)));
  }
}

double Emulator::mean_echo(double r, double cos_incidence) const {
  const double r_max = p_.range_max_m;
  return p_.echo_at_max_range * std::pow(r_max / r, p_.spreading_exponent) *
         std::pow(10.0, -p_.absorption_db_per_m * 2.0 * (r - r_max) / 20.0) *
         std::pow(cos_incidence, p_.incidence_exponent);
}

double Emulator::uniform() {
  state_ ^= state_ >> 12;
  state_ ^= state_ << 25;
  state_ ^= state_ >> 27;
  return static_cast<double>((state_ * 0x2545F4914F6CDD1Dull) >> 11) * 0x1.0p-53;
}

double Emulator::rayleigh_unit() {
  state_ ^= state_ >> 12;
  state_ ^= state_ << 25;
  state_ ^= state_ >> 27;
  return rayleigh_table_[((state_ * 0x2545F4914F6CDD1Dull) >> 52) & 0xFFF];
}

Frame Emulator::ping(const Pose& pose, double stamp_s, const World& world) {
  Frame f;
  f.ping_stamp_s = stamp_s;
  f.pose = pose;
  f.beams = p_.beams;
  f.bins = p_.bins;
  f.range_min_m = p_.range_min_m;
  f.range_max_m = p_.range_max_m;
  f.range_resolution_m = (p_.range_max_m - p_.range_min_m) / p_.bins;
  const auto nb = static_cast<std::size_t>(p_.beams), nr = static_cast<std::size_t>(p_.bins);
  f.beam_angles_rad.resize(nb);
  f.intensity.resize(nb * nr);
  f.true_range_m.resize(nb);
  f.true_echo_mean.assign(nb, 0.0);
  const double fov = p_.fov_horizontal_deg * std::numbers::pi / 180.0;
  world.edges_near(pose.x_m, pose.y_m, p_.range_max_m, scratch_);

  // Additive noise over the whole image first (the dominant cost: a table and xorshift).
  const float sigma_noise =
      static_cast<float>(p_.noise_sigma * std::sqrt(2.0));  // table is E[x^2]=1
  for (auto& px : f.intensity) {
    px = static_cast<std::uint8_t>(
        std::min(255.0f, sigma_noise * static_cast<float>(rayleigh_unit())));
  }
  auto echo = [&](std::size_t beam, double range, double mean) {
    const double pos = (range - p_.range_min_m) / f.range_resolution_m;
    if (pos < 0.0 || pos >= static_cast<double>(nr)) return;
    const auto first = static_cast<std::size_t>(pos);
    for (int k = 0; k < p_.echo_bins; ++k) {
      const std::size_t bin = first + static_cast<std::size_t>(k);
      if (bin >= nr) break;
      const double a = mean * rayleigh_unit();
      auto& px = f.intensity[beam * nr + bin];
      px = static_cast<std::uint8_t>(std::clamp(std::max(a, static_cast<double>(px)), 0.0, 255.0));
    }
  };
  const double r_max = p_.range_max_m;
  for (std::size_t b = 0; b < nb; ++b) {
    const double rel = -fov / 2.0 + fov * (static_cast<double>(b) + 0.5) / static_cast<double>(nb);
    f.beam_angles_rad[b] = static_cast<float>(rel);
    const Hit hit = cast_ray(pose.x_m, pose.y_m, pose.psi_rad + rel, r_max, scratch_);
    f.true_range_m[b] = hit.range_m;
    const bool dropped = uniform() < p_.dropout_rate;
    if (std::isfinite(hit.range_m) && hit.range_m >= p_.range_min_m) {
      const double r =
          std::max(hit.range_m + p_.range_jitter_m * normal_(gauss_rng_), p_.range_min_m);
      f.true_echo_mean[b] = mean_echo(hit.range_m, hit.cos_incidence);
      if (!dropped) echo(b, r, mean_echo(r, hit.cos_incidence));
      // Shadow: behind the first hit only noise (already there).
    }
    if (uniform() < p_.false_return_rate) {
      const double r = p_.range_min_m + uniform() * (r_max - p_.range_min_m);
      if (!(r > hit.range_m)) echo(b, r, p_.echo_at_max_range * 1.5);  // not inside a shadow
    }
  }
  return f;
}

}  // namespace taut::sonar

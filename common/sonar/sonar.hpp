#pragma once
// A 2D forward-looking imaging sonar (paper, section II-C: 90 x 20 deg, 100 m, up to 15 Hz)
// as an emulator: one ray per beam against the true obstacle edges, the first hit wins and
// shadows everything behind it; the image is an amplitude image, beam-major, as imaging
// sonars publish. Obstacles are taken to span the water column, so the 20 deg vertical
// field of view only scales nothing here; it is carried in the image for consumers.
//
// Physics per beam (../shared/reference/remus100.md, "Forward-looking sonar"):
//   mean echo amplitude A(r, i) = echo_at_max_range * (R_max / r)^spreading
//                                  * 10^(-absorption * 2 (r - R_max) / 20) * cos(i)^incidence
//   speckle: A * Rayleigh(E[x^2] = 1); additive noise: Rayleigh(sigma = noise_sigma);
//   range jitter: N(0, range_jitter_m); beam dropouts and false returns at given rates.
// Randomness comes from one seeded generator: the same seed and inputs give the same image.

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "common/geometry/geometry.hpp"

namespace taut::sonar {

struct SonarParams {
  int beams = 256;
  int bins = 500;
  double fov_horizontal_deg = 90.0;
  double fov_vertical_deg = 20.0;
  double range_min_m = 1.0;
  double range_max_m = 100.0;
  double sound_speed_mps = 1500.0;
  double echo_at_max_range = 140.0;    // mean amplitude of a normal-incidence echo at R_max
  double spreading_exponent = 1.0;     // amplitude ~ r^-n (after the sonar's own gain)
  double absorption_db_per_m = 0.035;  // one-way, about 900 kHz
  double incidence_exponent = 1.0;     // amplitude ~ cos(incidence)^m (Lambert-like)
  double noise_sigma = 8.0;            // additive Rayleigh noise, amplitude units
  double range_jitter_m = 0.1;
  double dropout_rate = 0.02;        // per beam and ping: the beam returns noise only
  double false_return_rate = 0.005;  // per beam and ping: a spurious echo at a random range
  int echo_bins = 2;                 // bins an echo spans (pulse length)
  unsigned seed = 1;

  template <class V>
  void describe(V& v) {
    v.integer("beams", beams, 8, 2048, "number of beams N");
    v.integer("bins", bins, 16, 4096, "range bins per beam M");
    v.number("fov_horizontal_deg", fov_horizontal_deg, 1.0, 180.0,
             "horizontal field of view [deg]");
    v.number("fov_vertical_deg", fov_vertical_deg, 1.0, 90.0, "vertical field of view [deg]");
    v.number("range_min_m", range_min_m, 0.0, 50.0, "near edge of bin 0 [m]");
    v.number("range_max_m", range_max_m, 1.0, 500.0, "far edge of the last bin [m]");
    v.number("sound_speed_mps", sound_speed_mps, 1400.0, 1600.0, "sound speed [m/s]");
    v.number("echo_at_max_range", echo_at_max_range, 1.0, 255.0,
             "mean amplitude of a normal-incidence echo at range_max_m [0..255]");
    v.number("spreading_exponent", spreading_exponent, 0.0, 4.0, "amplitude falls as r^-n");
    v.number("absorption_db_per_m", absorption_db_per_m, 0.0, 1.0, "one-way absorption [dB/m]");
    v.number("incidence_exponent", incidence_exponent, 0.0, 4.0,
             "amplitude falls as cos(incidence)^m");
    v.number("noise_sigma", noise_sigma, 0.0, 100.0, "additive Rayleigh noise sigma [amplitude]");
    v.number("range_jitter_m", range_jitter_m, 0.0, 5.0,
             "standard deviation of the echo range [m]");
    v.number("dropout_rate", dropout_rate, 0.0, 1.0, "probability a beam returns noise only");
    v.number("false_return_rate", false_return_rate, 0.0, 1.0,
             "probability a beam carries a spurious echo");
    v.integer("echo_bins", echo_bins, 1, 16, "range bins an echo spans");
    v.integer("seed", seed, 0, 4294967295, "random seed");
  }
};

struct Pose {
  double x_m = 0, y_m = 0, psi_rad = 0;  // world NED
};

// One ping: the image plus what the emulator knows to be true (for evaluation only).
struct Frame {
  double ping_stamp_s = 0.0;
  Pose pose;  // true pose at the ping
  int beams = 0, bins = 0;
  double range_min_m = 0, range_resolution_m = 0, range_max_m = 0;
  std::vector<float> beam_angles_rad;   // body bearings, port negative
  std::vector<std::uint8_t> intensity;  // beams x bins, beam-major
  std::vector<double> true_range_m;     // per beam: first true hit, +inf if none within range
  std::vector<double> true_echo_mean;   // per beam: mean echo amplitude of that hit (0: none)
};

// Obstacle edges prepared for ray casting.
class World {
 public:
  World() = default;
  explicit World(const std::vector<geometry::Polygon>& obstacles);
  // One more obstacle's edges (a moving one, placed for this ping).
  void add(const geometry::Polygon& obstacle);
  struct Edge {
    double ax, ay, bx, by;
  };
  const std::vector<Edge>& edges() const { return edges_; }
  // Edges with a point within `radius` of (x, y) (bounding-box test).
  void edges_near(double x, double y, double radius, std::vector<const Edge*>& out) const;

 private:
  std::vector<Edge> edges_;
};

// Nearest hit of a ray from (x, y) along bearing `a` (NED) within `max_range`; returns the
// range (+inf if none) and the cosine of the incidence angle.
struct Hit {
  double range_m;
  double cos_incidence;
};
Hit cast_ray(double x, double y, double a, double max_range,
             const std::vector<const World::Edge*>& edges);

class Emulator {
 public:
  explicit Emulator(SonarParams p);
  // One ping from `pose` at `stamp_s` against the world.
  Frame ping(const Pose& pose, double stamp_s, const World& world);
  const SonarParams& params() const { return p_; }
  // The ping repetition rate one single-ping sonar can reach: c / (2 R_max).
  double max_ping_rate_hz() const { return p_.sound_speed_mps / (2.0 * p_.range_max_m); }
  // Mean echo amplitude of a hit at range r with the given incidence cosine (before speckle).
  double mean_echo(double r_m, double cos_incidence) const;

 private:
  double uniform();        // [0, 1)
  double rayleigh_unit();  // Rayleigh with E[x^2] = 1
  SonarParams p_;
  std::uint64_t state_;  // xorshift64* state
  std::mt19937_64 gauss_rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::array<float, 4096> rayleigh_table_{};  // quantiles of Rayleigh(E[x^2] = 1)
  std::vector<const World::Edge*> scratch_;
};

}  // namespace taut::sonar

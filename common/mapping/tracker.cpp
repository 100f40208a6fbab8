#include "common/mapping/tracker.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <tuple>
#include <unordered_map>

namespace taut::mapping {
namespace bg = boost::geometry;
using geometry::Point;

namespace {

// Union-find over echo indices.
struct Sets {
  std::vector<std::size_t> parent;
  explicit Sets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

std::int64_t cell_key(std::int64_t x, std::int64_t y) { return (x << 32) ^ (y & 0xffffffff); }

// The box round the echoes, half a metre out (4 vertices: the planner tests every link
// against it at each instant, and a hull of many echoes cost it 15 times the time).
geometry::Polygon hull_of(const std::vector<Point>& points) {
  double lo_x = points[0].x(), hi_x = lo_x, lo_y = points[0].y(), hi_y = lo_y;
  for (const Point& p : points) {
    lo_x = std::min(lo_x, p.x());
    hi_x = std::max(hi_x, p.x());
    lo_y = std::min(lo_y, p.y());
    hi_y = std::max(hi_y, p.y());
  }
  return geometry::make_polygon({{lo_x - 0.5, lo_y - 0.5},
                                 {hi_x + 0.5, lo_y - 0.5},
                                 {hi_x + 0.5, hi_y + 0.5},
                                 {lo_x - 0.5, hi_y + 0.5}});
}

// The echoes where the evidence holds an obstacle (those whose emptiness later says it moved).
std::vector<Point> held_points(const std::vector<Point>& points, const Tracker::View& view) {
  std::vector<Point> out;
  for (const Point& p : points) {
    if (view.held(p)) out.push_back(p);
  }
  return out;
}

}  // namespace

double Track::speed_mps() const { return std::hypot(x[2], x[3]); }
double Track::position_sigma_m() const { return std::sqrt(std::max(P[0], P[5])); }
double Track::velocity_sigma_mps() const { return std::sqrt(std::max(P[10], P[15])); }

std::vector<Blob> blobs_of(const std::vector<Point>& echoes, double link_m,
                           std::vector<std::size_t>* blob_of_echo) {
  // Echoes hashed into cells of link_m: a pair within link_m lies in the same or a
  // neighbouring cell.
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  auto cell_of = [&](const Point& p) {
    return std::pair<std::int64_t, std::int64_t>{
        static_cast<std::int64_t>(std::floor(p.x() / link_m)),
        static_cast<std::int64_t>(std::floor(p.y() / link_m))};
  };
  for (std::size_t i = 0; i < echoes.size(); ++i) {
    const auto [cx, cy] = cell_of(echoes[i]);
    cells[cell_key(cx, cy)].push_back(i);
  }
  Sets sets(echoes.size());
  const double link2 = link_m * link_m;
  for (std::size_t i = 0; i < echoes.size(); ++i) {
    const auto [cx, cy] = cell_of(echoes[i]);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find(cell_key(cx + dx, cy + dy));
        if (it == cells.end()) continue;
        for (std::size_t j : it->second) {
          if (j <= i) continue;
          const double ex = echoes[i].x() - echoes[j].x(), ey = echoes[i].y() - echoes[j].y();
          if (ex * ex + ey * ey <= link2) sets.join(i, j);
        }
      }
    }
  }
  std::unordered_map<std::size_t, std::size_t> blob_of_root;
  std::vector<Blob> out;
  if (blob_of_echo) blob_of_echo->assign(echoes.size(), 0);
  for (std::size_t i = 0; i < echoes.size(); ++i) {
    const std::size_t root = sets.find(i);
    auto [it, fresh] = blob_of_root.try_emplace(root, out.size());
    if (fresh) out.emplace_back();
    out[it->second].points.push_back(echoes[i]);
    if (blob_of_echo) (*blob_of_echo)[i] = it->second;
  }
  for (Blob& b : out) {
    double sx = 0, sy = 0;
    double lo_x = b.points[0].x(), hi_x = lo_x, lo_y = b.points[0].y(), hi_y = lo_y;
    for (const Point& p : b.points) {
      sx += p.x();
      sy += p.y();
      lo_x = std::min(lo_x, p.x());
      hi_x = std::max(hi_x, p.x());
      lo_y = std::min(lo_y, p.y());
      hi_y = std::max(hi_y, p.y());
    }
    const double n = static_cast<double>(b.points.size());
    b.centroid = Point(sx / n, sy / n);
    b.extent_m = std::hypot(hi_x - lo_x, hi_y - lo_y);
  }
  return out;
}

void Tracker::predict(Track& t, double to_s) const {
  const double dt = to_s - t.t_s;
  if (dt <= 0) return;
  auto& x = t.x;
  x[0] += dt * x[2];
  x[1] += dt * x[3];
  // P = F P F' + Q, F = [I dt I; 0 I], Q the white-acceleration model per axis.
  std::array<double, 16> F{1, 0, dt, 0, 0, 1, 0, dt, 0, 0, 1, 0, 0, 0, 0, 1};
  std::array<double, 16> FP{}, FPFt{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) FP[i * 4 + j] += F[i * 4 + k] * t.P[k * 4 + j];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) FPFt[i * 4 + j] += FP[i * 4 + k] * F[j * 4 + k];
  const double q = p_.accel_sigma_mps2 * p_.accel_sigma_mps2;
  const double q11 = q * dt * dt * dt / 3.0, q12 = q * dt * dt / 2.0, q22 = q * dt;
  FPFt[0] += q11;
  FPFt[5] += q11;
  FPFt[2] += q12;
  FPFt[8] += q12;
  FPFt[7] += q12;
  FPFt[13] += q12;
  FPFt[10] += q22;
  FPFt[15] += q22;
  t.P = FPFt;
  t.t_s = to_s;
}

void Tracker::correct(Track& t, const Point& z) const {
  // H = [I 0]: S = P[0:2, 0:2] + R, K = P[:, 0:2] S^-1.
  const double r = p_.measurement_sigma_m * p_.measurement_sigma_m;
  const double s00 = t.P[0] + r, s01 = t.P[1], s10 = t.P[4], s11 = t.P[5] + r;
  const double det = s00 * s11 - s01 * s10;
  const double i00 = s11 / det, i01 = -s01 / det, i10 = -s10 / det, i11 = s00 / det;
  std::array<double, 8> K{};  // 4 x 2
  for (int i = 0; i < 4; ++i) {
    const double p0 = t.P[i * 4 + 0], p1 = t.P[i * 4 + 1];
    K[i * 2 + 0] = p0 * i00 + p1 * i10;
    K[i * 2 + 1] = p0 * i01 + p1 * i11;
  }
  const double y0 = z.x() - t.x[0], y1 = z.y() - t.x[1];
  for (int i = 0; i < 4; ++i) t.x[i] += K[i * 2] * y0 + K[i * 2 + 1] * y1;
  // P = (I - K H) P
  std::array<double, 16> P = t.P;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      P[i * 4 + j] = t.P[i * 4 + j] - K[i * 2] * t.P[0 * 4 + j] - K[i * 2 + 1] * t.P[1 * 4 + j];
  // Kept symmetric against rounding.
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      P[i * 4 + j] = P[j * 4 + i] = 0.5 * (P[i * 4 + j] + P[j * 4 + i]);
  t.P = P;
}

bool Tracker::is_moving(const Track& t) const {
  if (!t.confirmed) return false;
  const double v = t.speed_mps(), sigma = t.velocity_sigma_mps();
  if (t.moving) return v > 0.5 * p_.moving_speed_mps;
  return v > p_.moving_speed_mps && v > 3.0 * sigma && std::popcount(t.vacated_bits & 0x3ff) >= 6;
}

bool Tracker::vacated(const Track& t, const View& view) const {
  // Its echoes of when it was vacated_m back at its speed (1 to 10 s ago).
  const double v = std::max(t.speed_mps(), 1e-3);
  const double age = std::clamp(p_.vacated_m / v, 1.0, 10.0);
  const std::vector<Point>* then = nullptr;
  for (const auto& [at, points] : t.history) {
    if (t.t_s - at >= age) then = &points;  // the newest old enough
  }
  // Else the oldest, once a second old.
  if (!then && !t.history.empty() && t.t_s - t.history.front().first >= 1.0)
    then = &t.history.front().second;
  if (!then) return false;
  int seen = 0, through = 0;
  for (const Point& p : *then) {
    if (!view.in_view(p)) continue;
    ++seen;
    through += view.seen_through(p) ? 1 : 0;
  }
  return through >= 3 && through >= p_.vacated_share * seen;
}

std::vector<std::uint32_t> Tracker::update(const std::vector<Point>& echoes, double t_s,
                                           const View& view) {
  std::vector<std::size_t> blob_of_echo;  // to hand back the moving tracks' echoes
  std::vector<Blob> blobs = blobs_of(echoes, p_.link_m, &blob_of_echo);
  for (Track& t : tracks_) predict(t, t_s);
  const auto trackable = [&](const Blob& b) {
    return static_cast<int>(b.points.size()) >= p_.min_echoes && b.extent_m <= p_.max_extent_m;
  };
  // Candidate pairs within the gate, nearest first; each track and blob taken once.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t ti = 0; ti < tracks_.size(); ++ti) {
    const Track& t = tracks_[ti];
    const double gate = p_.gate_m + 3.0 * t.position_sigma_m();
    for (std::size_t bi = 0; bi < blobs.size(); ++bi) {
      const Blob& b = blobs[bi];
      if (!trackable(b)) continue;
      const double d = std::hypot(b.centroid.x() - t.x[0], b.centroid.y() - t.x[1]);
      if (d <= gate) pairs.emplace_back(d, ti, bi);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> blob_track(blobs.size(), -1);
  std::vector<int> track_blob(tracks_.size(), -1);
  std::vector<std::uint32_t> blob_moving_id(blobs.size(), 0);
  for (const auto& [d, ti, bi] : pairs) {
    if (track_blob[ti] >= 0 || blob_track[bi] >= 0) continue;
    track_blob[ti] = static_cast<int>(bi);
    blob_track[bi] = static_cast<int>(ti);
  }
  for (std::size_t ti = 0; ti < tracks_.size(); ++ti) {
    Track& t = tracks_[ti];
    if (track_blob[ti] < 0) {
      if (view.in_view(Point(t.x[0], t.x[1]))) ++t.misses;
      continue;
    }
    const auto bi = static_cast<std::size_t>(track_blob[ti]);
    correct(t, blobs[bi].centroid);
    ++t.hits;
    t.misses = 0;
    t.last_hit_s = t_s;
    t.points = blobs[bi].points;
    t.shape = hull_of(t.points);
    t.confirmed = t.confirmed || t.hits >= p_.confirm_hits;
    t.vacated_bits = (t.vacated_bits << 1) | (vacated(t, view) ? 1u : 0u);
    if (t.history.empty() || t_s - t.history.back().first >= 0.5)
      t.history.emplace_back(t_s, t.points);
    while (!t.history.empty() && t_s - t.history.front().first > 10.5)
      t.history.erase(t.history.begin());
    const bool was = t.moving;
    t.moving = is_moving(t);
    if (t.moving && !was && t.first_moving_s < 0) t.first_moving_s = t_s;
    if (t.moving) blob_moving_id[bi] = t.id;
  }
  std::erase_if(tracks_, [&](const Track& t) {
    return t.misses >= p_.drop_misses || t_s - t.last_hit_s > p_.coast_s;
  });
  // Births: the blobs no track took.
  for (std::size_t bi = 0; bi < blobs.size(); ++bi) {
    const Blob& b = blobs[bi];
    if (blob_track[bi] >= 0 || !trackable(b)) continue;
    Track t;
    t.id = next_id_++;
    t.x = {b.centroid.x(), b.centroid.y(), 0, 0};
    const double r = p_.measurement_sigma_m * p_.measurement_sigma_m;
    const double v0 = 4.0;  // [m/s]^2: up to about 2 m/s either way before the first fix
    t.P = {r, 0, 0, 0, 0, r, 0, 0, 0, 0, v0, 0, 0, 0, 0, v0};
    t.hits = 1;
    t.born_s = t.last_hit_s = t.t_s = t_s;
    t.points = b.points;
    t.shape = hull_of(t.points);
    t.history.emplace_back(t_s, held_points(t.points, view));
    tracks_.push_back(std::move(t));
  }
  // The echoes of moving tracks' blobs.
  std::vector<std::uint32_t> out(echoes.size(), 0);
  for (std::size_t i = 0; i < echoes.size(); ++i) out[i] = blob_moving_id[blob_of_echo[i]];
  // And every echo within link_m of a moving track's box where its velocity puts it now: a
  // vessel seen close splits into blobs, and its other pieces are not standing obstacles.
  for (const Track& t : tracks_) {
    if (!t.moving) continue;
    geometry::Box box;
    bg::envelope(t.shape, box);
    const double dt = t_s - t.last_hit_s;
    const double lo_x = box.min_corner().x() + t.x[2] * dt - p_.link_m;
    const double hi_x = box.max_corner().x() + t.x[2] * dt + p_.link_m;
    const double lo_y = box.min_corner().y() + t.x[3] * dt - p_.link_m;
    const double hi_y = box.max_corner().y() + t.x[3] * dt + p_.link_m;
    for (std::size_t i = 0; i < echoes.size(); ++i) {
      const Point& e = echoes[i];
      if (out[i] == 0 && e.x() >= lo_x && e.x() <= hi_x && e.y() >= lo_y && e.y() <= hi_y)
        out[i] = t.id;
    }
  }
  return out;
}

}  // namespace taut::mapping

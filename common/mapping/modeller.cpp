#include "common/mapping/modeller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <unordered_set>

namespace taut::mapping {
namespace bg = boost::geometry;
using geometry::MultiPolygon;
using geometry::Point;
using geometry::Polygon;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

std::int64_t key_of(std::int32_t ix, std::int32_t iy) {
  return (static_cast<std::int64_t>(ix) << 32) ^
         static_cast<std::int64_t>(static_cast<std::uint32_t>(iy));
}
std::int32_t kx(std::int64_t k) { return static_cast<std::int32_t>(k >> 32); }
std::int32_t ky(std::int64_t k) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(k & 0xffffffff));
}

// Outline tracing of a bitmap (w x h, row-major by iy, cells (ix, iy) at origin ox, oy):
// boundary edges with the filled cell on the left, linked into rings; at a vertex where two
// cells touch only diagonally the left turn keeps them apart (4-connectivity). Outer rings
// come out counter-clockwise, holes clockwise.
std::vector<std::vector<std::array<int, 2>>> trace(const std::vector<std::uint8_t>& bm, int w,
                                                   int h) {
  auto filled = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && bm[static_cast<std::size_t>(y * w + x)] != 0;
  };
  struct Edge {
    int x0, y0, x1, y1;
    bool used = false;
  };
  std::vector<Edge> edges;
  std::unordered_map<std::int64_t, std::vector<int>> from;
  auto add = [&](int x0, int y0, int x1, int y1) {
    from[key_of(x0, y0)].push_back(static_cast<int>(edges.size()));
    edges.push_back({x0, y0, x1, y1});
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!filled(x, y)) continue;
      if (!filled(x, y - 1)) add(x, y, x + 1, y);
      if (!filled(x + 1, y)) add(x + 1, y, x + 1, y + 1);
      if (!filled(x, y + 1)) add(x + 1, y + 1, x, y + 1);
      if (!filled(x - 1, y)) add(x, y + 1, x, y);
    }
  }
  std::vector<std::vector<std::array<int, 2>>> rings;
  for (std::size_t s = 0; s < edges.size(); ++s) {
    if (edges[s].used) continue;
    std::vector<std::array<int, 2>> ring;
    int e = static_cast<int>(s);
    while (e >= 0 && !edges[static_cast<std::size_t>(e)].used) {
      Edge& cur = edges[static_cast<std::size_t>(e)];
      cur.used = true;
      ring.push_back({cur.x0, cur.y0});
      const int dx = cur.x1 - cur.x0, dy = cur.y1 - cur.y0;
      int next = -1, best_turn = -2;
      for (int cand : from[key_of(cur.x1, cur.y1)]) {
        const Edge& c = edges[static_cast<std::size_t>(cand)];
        if (c.used && cand != static_cast<int>(s)) continue;
        const int cx = c.x1 - c.x0, cy = c.y1 - c.y0;
        const int cross = dx * cy - dy * cx;  // +1 left, 0 straight, -1 right
        if (cross > best_turn) {
          best_turn = cross;
          next = cand;
        }
      }
      if (next == static_cast<int>(s)) break;
      e = next;
    }
    // Drop collinear vertices.
    std::vector<std::array<int, 2>> clean;
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = ring[(i + n - 1) % n];
      const auto& b = ring[i];
      const auto& c = ring[(i + 1) % n];
      if ((b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) != 0) clean.push_back(b);
    }
    if (clean.size() >= 4) rings.push_back(std::move(clean));
  }
  return rings;
}

}  // namespace

struct Modeller::Grid {
  struct Cell {
    double log_odds = 0;
    bool confirmed = false;
    std::uint64_t hit_frame = 0;
    double last_hit_s = 0;
    double updated_s = 0;           // log_odds decayed to this time
    std::uint32_t faded_round = 0;  // the confirmed list's round that last visited it
    std::uint32_t id = 0;           // the cluster it was labelled into (confirmed cells)
    std::uint64_t confirmed_frame = 0;
  };
  // Cells are also filed by tile of 2^kTileBits cells a side, so a frame visits only the tiles
  // under its footprint, never the whole map.
  static constexpr int kTileBits = 4;
  static std::int64_t tile_of(std::int64_t k) {
    return key_of(kx(k) >> kTileBits, ky(k) >> kTileBits);
  }

  Cell& at(std::int64_t k) {
    auto [it, fresh] = cells.try_emplace(k);
    if (fresh) {
      tiles[tile_of(k)].push_back(k);
      unconfirmed.insert(k);
    }
    return it->second;
  }
  void erase(std::int64_t k) {
    auto t = tiles.find(tile_of(k));
    if (t != tiles.end()) {
      std::erase(t->second, k);
      if (t->second.empty()) tiles.erase(t);
    }
    unconfirmed.erase(k);
    cells.erase(k);
  }
  Cell* find(std::int64_t k) {
    auto it = cells.find(k);
    return it == cells.end() ? nullptr : &it->second;
  }

  std::unordered_map<std::int64_t, Cell> cells;
  std::unordered_map<std::int64_t, std::vector<std::int64_t>> tiles;
  std::unordered_set<std::int64_t> unconfirmed;  // only these age out
  // Confirmed cells, visited a slice per frame so that cells out of sight fade too.
  std::vector<std::int64_t> confirmed_list;
  std::size_t fade_cursor = 0;
  std::uint32_t fade_round = 1;
  std::uint64_t frame = 0;
  // Since the last labelling: cells confirmed, and clusters that lost a confirmed cell.
  std::vector<std::int64_t> dirty;
  std::unordered_set<std::uint32_t> dirty_ids;
  // Per cluster id, its cells at the last labelling.
  std::unordered_map<std::uint32_t, std::vector<std::int64_t>> members;
};

Modeller::Modeller(ModellerParams p, std::vector<Polygon> known)
    : p_(std::move(p)),
      grid_(std::make_unique<Grid>()),
      c_obstacles_(p_.clearance_m, p_.points_per_circle) {
  map_.clearance_m = p_.clearance_m;
  for (auto& k : known) {
    ModelledObstacle o;
    o.id = next_id_++;
    bg::correct(k);
    o.shape = std::move(k);
    o.confirmed = true;
    o.known_a_priori = true;
    geometry::Box box;
    bg::envelope(o.shape, box);
    bg::expand(box, Point(box.min_corner().x() - p_.cell_m, box.min_corner().y() - p_.cell_m));
    bg::expand(box, Point(box.max_corner().x() + p_.cell_m, box.max_corner().y() + p_.cell_m));
    known_boxes_.push_back(box);
    known_.push_back(std::move(o));
  }
  map_.obstacles = known_;
  if (!known_.empty()) {
    rebuild_c_obstacles();
    map_.version = 1;
  }
}

Modeller::~Modeller() = default;
Modeller::Modeller(Modeller&&) noexcept = default;
Modeller& Modeller::operator=(Modeller&&) noexcept = default;

bool Modeller::seen_through(const SonarScan& scan, const Pose& pose, const Point& q,
                            double far_limit_m) const {
  const double dx = q.x() - pose.x_m, dy = q.y() - pose.y_m, r = std::hypot(dx, dy);
  if (r <= scan.range_min_m || r >= far_limit_m) return false;
  const float* angles = scan.beam_angles_rad;
  const int nb = scan.beams;
  const auto rel = static_cast<float>(wrap(std::atan2(dy, dx) - pose.psi_rad));
  if (rel < angles[0] || rel > angles[nb - 1]) return false;
  const int b = static_cast<int>(std::lower_bound(angles, angles + nb, rel) - angles);
  // Seen through: every beam within one sigma of the position error saw past the cell by
  // one sigma. (Two sigma kept the scatter of a wall's echoes, which reaches two sigma in
  // front of it, from ever being seen through: the wall grew by its error band, and a
  // channel 3 d_c wide closed in C-space under 1 m of navigation noise.)
  const double reach_m = p_.position_sigma_m;
  const double spacing = scan.fov_rad / nb;
  const int w =
      1 + (reach_m > 0.0 ? static_cast<int>(std::ceil(std::atan2(reach_m, r) / spacing)) : 0);
  const double beyond = r + p_.cell_m + reach_m;
  for (int k = std::max(0, b - w); k <= std::min(nb - 1, b + w); ++k) {
    if (!(shadow_[static_cast<std::size_t>(k)] > beyond)) return false;
  }
  return true;
}

bool Modeller::near_known(const Point& p) const {
  for (std::size_t i = 0; i < known_.size(); ++i) {
    const auto& b = known_boxes_[i];
    if (p.x() < b.min_corner().x() || p.x() > b.max_corner().x() || p.y() < b.min_corner().y() ||
        p.y() > b.max_corner().y()) {
      continue;
    }
    if (bg::distance(p, known_[i].shape) <= p_.cell_m) return true;
  }
  return false;
}

void Modeller::detect(const SonarScan& s, const Pose& pose) {
  detections_.clear();
  detection_beams_.clear();
  detection_ranges_.clear();
  const auto nr = static_cast<std::size_t>(s.bins);
  const bool cfar = p_.detector == "cfar";
  // The detector's false-alarm rate per bin in Rayleigh noise. CA-CFAR on amplitude: the
  // threshold is `scale` x the mean of 2 N training bins, about a power ratio T = scale^2
  // pi / 4 over the noise power, and P_fa = (1 + T / 2N)^-2N whatever the noise level. The
  // threshold: P_fa = exp(-threshold^2 / 2 sigma^2), sigma from the frame's median amplitude
  // (most bins hold noise only; the Rayleigh median is sigma sqrt(2 ln 2)).
  if (cfar) {
    const double n = 2.0 * p_.cfar_training_bins;
    const double ratio = p_.cfar_scale * p_.cfar_scale * std::numbers::pi / 4.0;
    false_alarm_bin_ = std::pow(1.0 + ratio / n, -n);
  } else {
    std::array<std::size_t, 256> histogram{};
    const std::size_t total = nr * static_cast<std::size_t>(s.beams);
    for (std::size_t i = 0; i < total; ++i) ++histogram[s.intensity[i]];
    std::size_t below = 0;
    int median = 0;
    while (median < 255 && (below += histogram[static_cast<std::size_t>(median)]) < total / 2)
      ++median;
    const double sigma = std::max(0.5, median + 0.5) / std::sqrt(2.0 * std::numbers::ln2);
    false_alarm_bin_ = std::exp(-p_.threshold * p_.threshold / (2.0 * sigma * sigma));
  }
  false_alarm_bin_ = std::max(false_alarm_bin_, p_.false_alarm_floor);
  std::vector<double> prefix(nr + 1);
  for (int b = 0; b < s.beams; ++b) {
    const std::uint8_t* row = s.intensity + static_cast<std::size_t>(b) * nr;
    const double bearing = pose.psi_rad + static_cast<double>(s.beam_angles_rad[b]);
    const double cb = std::cos(bearing), sb = std::sin(bearing);
    bool in_echo = false;
    if (cfar) {
      prefix[0] = 0;
      for (std::size_t i = 0; i < nr; ++i) prefix[i + 1] = prefix[i] + row[i];
    }
    for (std::size_t i = 0; i < nr; ++i) {
      bool hit;
      if (cfar) {
        const auto g = static_cast<std::size_t>(p_.cfar_guard_bins);
        const auto t = static_cast<std::size_t>(p_.cfar_training_bins);
        double sum = 0;
        std::size_t cnt = 0;
        if (i > g) {
          const std::size_t lo = i > g + t ? i - g - t : 0, hi = i - g;  // [lo, hi)
          sum += prefix[hi] - prefix[lo];
          cnt += hi - lo;
        }
        if (i + g + 1 < nr) {
          const std::size_t lo = i + g + 1, hi = std::min(nr, i + g + 1 + t);
          sum += prefix[hi] - prefix[lo];
          cnt += hi - lo;
        }
        const double mean = cnt ? sum / static_cast<double>(cnt) : 0.0;
        hit = row[i] > p_.cfar_scale * std::max(mean, 1.0);
      } else {
        hit = row[i] >= p_.threshold;
      }
      if (hit && !in_echo) {
        const double r = s.range_min_m + (static_cast<double>(i) + 0.5) * s.range_resolution_m;
        detections_.emplace_back(pose.x_m + r * cb, pose.y_m + r * sb);
        detection_beams_.push_back(b);
        detection_ranges_.push_back(r);
      }
      in_echo = hit;
    }
  }
}

double Modeller::false_alarm(const SonarScan& scan, double r, double cells) const {
  // The cell spans c / dr range bins and, at range r, c / (r dtheta) beams (at least one of
  // each); a false alarm in any of them is a false hit of the cell. A hit spread over `cells`
  // cells (the position error) is a false hit of each of them when a false alarm falls in
  // any: near the vehicle, where a cell spans many beams, that makes a spread hit worth
  // nothing, instead of noise that confirms cells around the vehicle.
  const double c = p_.cell_m;
  const double bins = std::max(1.0, c / scan.range_resolution_m);
  const double beams = std::max(1.0, c / (std::max(r, c) * scan.fov_rad / scan.beams));
  return -std::expm1(bins * beams * cells * std::log1p(-false_alarm_bin_));
}

double Modeller::hit_evidence(const SonarScan& scan, double r, double cells) const {
  return std::clamp(std::log(p_.detection_probability / false_alarm(scan, r, cells)), 0.0, 1.0);
}

double Modeller::miss_evidence(const SonarScan& scan, double r) const {
  const double p_d = p_.detection_probability;
  return std::min(0.0, std::log((1.0 - p_d) / (1.0 - false_alarm(scan, r, 1.0))));
}

UpdateStats Modeller::update(const SonarScan& scan, const Pose& pose, double t) {
  UpdateStats st;
  Grid& g = *grid_;
  ++g.frame;
  detect(scan, pose);
  st.detections = detections_.size();
  const double c = p_.cell_m;
  bool changed = false;

  // Evidence fades toward "unknown" with the half-life (applied when a cell is next touched).
  const auto fade = [&](Grid::Cell& cell) {
    if (t > cell.updated_s) {
      cell.log_odds *= std::exp2(-(t - cell.updated_s) / p_.evidence_half_life_s);
      cell.updated_s = t;
    }
  };
  const auto cell_of = [&](const Point& q) {
    return key_of(static_cast<std::int32_t>(std::floor(q.x() / c)),
                  static_cast<std::int32_t>(std::floor(q.y() / c)));
  };
  const double top = 2.0 * p_.confirm_log_odds;  // saturation

  // Shadows: a beam is blind beyond its first echo in a cell already believed occupied (half
  // the evidence of a confirmation).
  // Echoes in cells with no such belief (noise, a false return, an obstacle's first frame)
  // do not stop the beam's pass-through evidence.
  shadow_.assign(static_cast<std::size_t>(scan.beams), kInf);
  const double credible = half_confirmed();
  for (std::size_t i = 0; i < detections_.size(); ++i) {
    auto& sh = shadow_[static_cast<std::size_t>(detection_beams_[i])];
    if (detection_ranges_[i] >= sh) continue;
    Grid::Cell* cell = g.find(cell_of(detections_[i]));
    if ((cell && (cell->confirmed || cell->log_odds >= credible)) || near_known(detections_[i]))
      sh = detection_ranges_[i];
  }

  // Hits: the strongest per cell per frame. With a stated position error a hit lands, with a
  // Gaussian weight, in every cell within two sigma of where it was seen. Echoes from an
  // obstacle on the prior map belong to it.
  const double sigma = p_.position_sigma_m;
  const int spread = sigma > 0.0 ? static_cast<int>(std::ceil(2.0 * sigma / c)) : 0;
  // The nearest echoes of neighbouring beams closer than bridge_m are one surface: the cells
  // between them are hit too (a wall at grazing incidence is hit a beam spacing apart, which
  // at 60 m and 10 deg is 2 m).
  std::vector<std::pair<Point, double>> points;  // world point, range
  std::vector<std::size_t> nearest(static_cast<std::size_t>(scan.beams), detections_.size());
  for (std::size_t i = 0; i < detections_.size(); ++i) {
    points.emplace_back(detections_[i], detection_ranges_[i]);
    auto& n = nearest[static_cast<std::size_t>(detection_beams_[i])];
    if (n == detections_.size() || detection_ranges_[i] < detection_ranges_[n]) n = i;
  }
  for (std::size_t b = 0; p_.bridge_m > 0.0 && b + 1 < nearest.size(); ++b) {
    const std::size_t i = nearest[b], j = nearest[b + 1];
    if (i == detections_.size() || j == detections_.size()) continue;
    const Point &a = detections_[i], &e = detections_[j];
    const double gap = bg::distance(a, e);
    if (gap > p_.bridge_m) continue;
    const int steps = static_cast<int>(gap / (0.5 * c));
    for (int k = 1; k < steps; ++k) {
      const double f = static_cast<double>(k) / steps;
      points.emplace_back(Point(a.x() + f * (e.x() - a.x()), a.y() + f * (e.y() - a.y())),
                          detection_ranges_[i] + f * (detection_ranges_[j] - detection_ranges_[i]));
    }
  }
  // The cells within the spread's radius (1 without one): a hit's false-alarm rate is theirs.
  const double spread_cells =
      spread > 0 ? std::max(1.0, std::numbers::pi * 4.0 * sigma * sigma / (c * c)) : 1.0;
  std::unordered_map<std::int64_t, double> frame_hits;
  std::vector<std::int64_t> hit;  // the cells the echoes fell in
  for (const auto& [d, range] : points) {
    if (near_known(d)) continue;
    const double l = hit_evidence(scan, range, spread_cells);
    const std::int64_t centre = cell_of(d);
    hit.push_back(centre);
    for (int ddx = -spread; ddx <= spread; ++ddx) {
      for (int ddy = -spread; ddy <= spread; ++ddy) {
        const std::int64_t k = key_of(kx(centre) + ddx, ky(centre) + ddy);
        double wl = l;
        if (spread > 0) {
          const double ex = (kx(k) + 0.5) * c - d.x(), ey = (ky(k) + 0.5) * c - d.y();
          const double d2 = ex * ex + ey * ey;
          if (d2 > 4.0 * sigma * sigma + c * c) continue;
          wl = l * std::exp(-d2 / (2.0 * sigma * sigma));
        }
        double& best = frame_hits[k];
        best = std::max(best, wl);
      }
    }
  }
  for (const auto& [k, l] : frame_hits) {
    if (l <= 0.0) continue;
    auto& cell = g.at(k);
    fade(cell);
    cell.hit_frame = g.frame;
    cell.log_odds = std::min(cell.log_odds + l, top);
    cell.last_hit_s = t;
    if (!cell.confirmed && cell.log_odds >= p_.confirm_log_odds) {
      cell.confirmed = true;
      cell.confirmed_frame = g.frame;
      g.unconfirmed.erase(k);
      g.confirmed_list.push_back(k);
      g.dirty.push_back(k);
      changed = true;
    }
  }
  std::sort(hit.begin(), hit.end());
  hit.erase(std::unique(hit.begin(), hit.end()), hit.end());

  // Pass-through: cells under the footprint, not hit, that this frame's beams saw through,
  // found by tile. Unconfirmed cells with no belief left go, confirmed ones below the
  // release level.
  std::vector<std::int64_t> gone;
  const auto going = [&](std::int64_t k, const Grid::Cell& cell) {
    if (cell.confirmed ? cell.log_odds < p_.release_log_odds : cell.log_odds <= 0.0)
      gone.push_back(k);
  };
  const double r = scan.range_max_m + c;
  double x0 = pose.x_m, x1 = pose.x_m, y0 = pose.y_m, y1 = pose.y_m;
  for (int i = 0; i <= 16; ++i) {
    const double a = pose.psi_rad - scan.fov_rad / 2 + scan.fov_rad * i / 16.0;
    // The arc between two samples bulges out by at most r (1 - cos(fov / 32)) < r / 100.
    const double px = pose.x_m + 1.01 * r * std::cos(a), py = pose.y_m + 1.01 * r * std::sin(a);
    x0 = std::min(x0, px);
    x1 = std::max(x1, px);
    y0 = std::min(y0, py);
    y1 = std::max(y1, py);
  }
  const auto tile_index = [&](double v) {
    return static_cast<std::int32_t>(std::floor(v / c)) >> Grid::kTileBits;
  };
  for (std::int32_t tx = tile_index(x0); tx <= tile_index(x1); ++tx) {
    for (std::int32_t ty = tile_index(y0); ty <= tile_index(y1); ++ty) {
      auto tile = g.tiles.find(key_of(tx, ty));
      if (tile == g.tiles.end()) continue;
      for (std::int64_t k : tile->second) {
        auto& cell = g.cells.at(k);
        if (cell.hit_frame == g.frame) continue;
        const Point centre((kx(k) + 0.5) * c, (ky(k) + 0.5) * c);
        if (!seen_through(scan, pose, centre, scan.range_max_m - c)) continue;
        fade(cell);
        const double range = std::hypot(centre.x() - pose.x_m, centre.y() - pose.y_m);
        cell.log_odds = std::max(cell.log_odds + miss_evidence(scan, range), -top);
        going(k, cell);
      }
    }
  }
  // Unconfirmed cells not hit for a while age out; a slice of the confirmed ones fades, so
  // that every confirmed cell is looked at about every 10 s whatever the map's size.
  for (std::int64_t k : g.unconfirmed) {
    if (t - g.cells.at(k).last_hit_s > p_.age_out_s) gone.push_back(k);
  }
  auto& list = g.confirmed_list;
  const std::size_t slice = std::min(list.size(), std::max<std::size_t>(64, list.size() / 150));
  for (std::size_t n = 0; n < slice && !list.empty(); ++n) {
    if (g.fade_cursor >= list.size()) {
      g.fade_cursor = 0;
      ++g.fade_round;
    }
    const std::int64_t k = list[g.fade_cursor];
    Grid::Cell* cell = g.find(k);
    if (!cell || !cell->confirmed || cell->faded_round == g.fade_round) {
      list[g.fade_cursor] = list.back();  // erased since, or listed twice: drop the entry
      list.pop_back();
      continue;
    }
    cell->faded_round = g.fade_round;
    fade(*cell);
    going(k, *cell);
    ++g.fade_cursor;
  }
  for (std::int64_t k : gone) {
    const Grid::Cell* cell = g.find(k);
    if (!cell) continue;  // listed twice
    // A confirmed cell, or a supporting one an outline was traced through, changes it.
    if (cell->confirmed || cell->id != 0) {
      changed = true;
      if (cell->id != 0) g.dirty_ids.insert(cell->id);
    }
    g.erase(k);
  }
  st.cells = g.cells.size();

  // Per-obstacle detection counts use the cells' ids from the last labelling.
  std::unordered_set<std::uint32_t> seen_ids;
  for (std::int64_t k : hit) {
    if (const Grid::Cell* cell = g.find(k); cell && cell->id != 0) seen_ids.insert(cell->id);
  }
  for (auto& o : map_.obstacles) {
    if (seen_ids.count(owner(o.id))) {
      ++o.hits;
      o.last_seen_s = t;
    }
  }

  const std::uint64_t before = map_.version;
  if (changed) rebuild_obstacles(scan, pose, t);
  add_footprint(scan, pose);
  st.changed = map_.version != before;
  return st;
}

std::vector<std::vector<std::int64_t>> Modeller::clusters_from(
    const std::vector<std::int64_t>& seeds) const {
  Grid& g = *grid_;
  const int L = p_.link_cells;
  std::vector<std::vector<std::int64_t>> out;
  std::unordered_set<std::int64_t> done;
  // Cells with half the evidence of a confirmation join the obstacles they touch: a wall
  // seen at grazing incidence, confirmed in stretches, stays one outline.
  const double support = half_confirmed();
  const auto member = [&](const Grid::Cell* cell) {
    return cell && (cell->confirmed || cell->log_odds >= support);
  };
  for (std::int64_t seed : seeds) {
    const Grid::Cell* s = g.find(seed);
    if (!s || !s->confirmed || !done.insert(seed).second) continue;
    std::vector<std::int64_t> cluster{seed};
    for (std::size_t i = 0; i < cluster.size(); ++i) {
      const std::int32_t x = kx(cluster[i]), y = ky(cluster[i]);
      for (int ddx = -L; ddx <= L; ++ddx) {
        for (int ddy = -L; ddy <= L; ++ddy) {
          const std::int64_t k = key_of(x + ddx, y + ddy);
          const Grid::Cell* cell = g.find(k);
          if (!member(cell) || !done.insert(k).second) continue;
          cluster.push_back(k);
        }
      }
    }
    out.push_back(std::move(cluster));
  }
  return out;
}

std::vector<Polygon> Modeller::outlines(const std::vector<std::int64_t>& cluster) const {
  const double c = p_.cell_m;
  const int L = p_.link_cells;
  std::int32_t x0 = std::numeric_limits<std::int32_t>::max(), y0 = x0,
               x1 = std::numeric_limits<std::int32_t>::min(), y1 = x1;
  for (auto k : cluster) {
    x0 = std::min(x0, kx(k));
    x1 = std::max(x1, kx(k));
    y0 = std::min(y0, ky(k));
    y1 = std::max(y1, ky(k));
  }
  // Bitmap with a margin, closed (dilate, then erode) to bridge gaps within L; then every
  // 2 x 2 block whose cells touch only diagonally is filled, so diagonal steps of a
  // slanted wall stay one outline under the 4-connected tracing.
  const int rad = L / 2;
  const int pad = L + 1;
  const int w = x1 - x0 + 1 + 2 * pad, h = y1 - y0 + 1 + 2 * pad;
  std::vector<std::uint8_t> bm(static_cast<std::size_t>(w * h), 0);
  auto at = [&](int x, int y) -> std::uint8_t& { return bm[static_cast<std::size_t>(y * w + x)]; };
  for (auto k : cluster) at(kx(k) - x0 + pad, ky(k) - y0 + pad) = 1;
  if (rad > 0) {
    auto morph = [&](const std::vector<std::uint8_t>& in, bool dilate) {
      std::vector<std::uint8_t> out(in.size(), 0);
      for (int y = rad; y < h - rad; ++y) {
        for (int x = rad; x < w - rad; ++x) {
          bool any = false, all = true;
          for (int dy = -rad; dy <= rad; ++dy) {
            for (int dx = -rad; dx <= rad; ++dx) {
              const bool v = in[static_cast<std::size_t>((y + dy) * w + x + dx)] != 0;
              any = any || v;
              all = all && v;
            }
          }
          out[static_cast<std::size_t>(y * w + x)] = (dilate ? any : all) ? 1 : 0;
        }
      }
      return out;
    };
    const auto closed = morph(morph(bm, true), false);
    for (std::size_t i = 0; i < bm.size(); ++i)
      bm[i] = static_cast<std::uint8_t>(bm[i] | closed[i]);
  }
  for (int y = 0; y + 1 < h; ++y) {
    for (int x = 0; x + 1 < w; ++x) {
      const bool a = at(x, y), b = at(x + 1, y), cc = at(x, y + 1), d = at(x + 1, y + 1);
      if ((a && d && !b && !cc) || (b && cc && !a && !d)) at(x + 1, y) = 1;
    }
  }
  // Outlines: every outer ring with the holes inside it. After the dilation a cluster is
  // normally one outline; should it not be, each piece becomes an obstacle of its own.
  const auto rings = trace(bm, w, h);
  auto to_world = [&](const std::vector<std::array<int, 2>>& r) {
    std::vector<std::array<double, 2>> pts;
    for (const auto& v : r) pts.push_back({(v[0] + x0 - pad) * c, (v[1] + y0 - pad) * c});
    return pts;
  };
  std::vector<Polygon> pieces;
  std::vector<Polygon> holes;
  for (const auto& r : rings) {
    auto pts = to_world(r);
    if (geometry::signed_area(pts) > 0) {
      pieces.push_back(geometry::make_polygon(pts));
    } else {
      holes.push_back(geometry::make_polygon(pts));
    }
  }
  std::sort(pieces.begin(), pieces.end(),
            [](const Polygon& a, const Polygon& b) { return bg::area(a) > bg::area(b); });
  for (auto& hp : holes) {
    for (auto& piece : pieces) {
      if (bg::within(hp.outer().front(), piece)) {
        piece.inners().emplace_back(hp.outer().rbegin(), hp.outer().rend());
        break;
      }
    }
  }
  return pieces;
}

ModelledObstacle Modeller::model_piece(Polygon poly, std::uint32_t piece_id, const SonarScan& scan,
                                       const Pose& pose, double t,
                                       const ModelledObstacle* previous) {
  const double c = p_.cell_m;
  bg::correct(poly);
  if (!geometry::validity_problem(poly).empty()) poly.inners().clear();
  // Bounded vertex count.
  double tol = p_.simplify_m;
  Polygon simple = geometry::simplify(poly, tol);
  while (geometry::vertex_count(simple) > static_cast<std::size_t>(p_.max_vertices) && tol < 50.0) {
    tol = std::max(tol * 1.5, c);
    simple = geometry::simplify(poly, tol);
  }
  // Convex as in the paper, unless the hull covers water seen free (sticky per obstacle).
  // The hull of the unsimplified outline holds every cell.
  Polygon hull;
  bg::convex_hull(poly, hull);
  bool& concave = concave_[piece_id];
  const double extra = bg::area(hull) - bg::area(simple);
  if (!concave && extra > 2.0 * c * c) {
    geometry::Box box;
    bg::envelope(hull, box);
    const double bw = box.max_corner().x() - box.min_corner().x();
    const double bh = box.max_corner().y() - box.min_corner().y();
    const double step = std::max(c, std::sqrt(bw * bh / 2000.0));
    int free_samples = 0;
    for (double x = box.min_corner().x() + step / 2; x < box.max_corner().x() && free_samples < 2;
         x += step) {
      for (double y = box.min_corner().y() + step / 2; y < box.max_corner().y(); y += step) {
        const Point q(x, y);
        if (!bg::within(q, hull) || bg::distance(q, simple) < c) continue;
        if (seen_through(scan, pose, q, scan.range_max_m)) ++free_samples;
      }
    }
    if (free_samples >= 2) concave = true;
  }
  const bool use_hull = !concave && geometry::vertex_count(hull) >= 3 &&
                        geometry::vertex_count(hull) <= static_cast<std::size_t>(p_.max_vertices);
  ModelledObstacle o;
  if (previous) o = *previous;
  o.id = piece_id;
  o.shape = use_hull ? hull : simple;
  o.convex = use_hull;
  o.outline_tolerance_m =
      use_hull ? 0.0 : (geometry::vertex_count(simple) < geometry::vertex_count(poly) ? tol : 0.0);
  o.confirmed = true;
  if (o.first_seen_s == 0.0) o.first_seen_s = t;
  if (o.hits == 0) o.hits = 1;
  if (o.last_seen_s == 0.0) o.last_seen_s = t;
  return o;
}

std::uint32_t Modeller::owner(std::uint32_t obstacle_id) const {
  const auto it = owner_.find(obstacle_id);
  return it == owner_.end() ? obstacle_id : it->second;
}

void Modeller::rebuild_obstacles(const SonarScan& scan, const Pose& pose, double t) {
  Grid& g = *grid_;
  const int L = p_.link_cells;
  // The clusters that may have changed: those that lost a confirmed cell, and those within
  // L of a newly confirmed one. Only they are labelled again; every other obstacle stays.
  std::unordered_set<std::uint32_t> touched = g.dirty_ids;
  std::vector<std::int64_t> seeds;
  for (std::int64_t k : g.dirty) {
    if (const Grid::Cell* cell = g.find(k); cell && cell->confirmed) seeds.push_back(k);
    for (int ddx = -L; ddx <= L; ++ddx) {
      for (int ddy = -L; ddy <= L; ++ddy) {
        const Grid::Cell* n = g.find(key_of(kx(k) + ddx, ky(k) + ddy));
        if (n && n->confirmed && n->id != 0) touched.insert(n->id);
      }
    }
  }
  for (std::uint32_t id : touched) {
    if (auto it = g.members.find(id); it != g.members.end())
      seeds.insert(seeds.end(), it->second.begin(), it->second.end());
  }
  const auto clusters = clusters_from(seeds);
  for (const auto& cluster : clusters) {
    for (auto k : cluster) {
      if (const auto id = g.cells.at(k).id; id != 0) touched.insert(id);
    }
  }
  g.dirty.clear();
  g.dirty_ids.clear();

  std::unordered_map<std::uint32_t, ModelledObstacle> previous;
  std::vector<ModelledObstacle> result = known_;
  std::unordered_set<std::uint32_t> taken;
  for (auto& o : map_.obstacles) {
    if (o.known_a_priori) continue;
    if (touched.count(owner(o.id))) {
      previous.emplace(o.id, std::move(o));
    } else {
      taken.insert(owner(o.id));
      result.push_back(std::move(o));
    }
  }
  for (const auto& cluster : clusters) {
    // Its id: the most common previous id among its cells that no cluster labelled before it
    // took.
    std::unordered_map<std::uint32_t, int> votes;
    for (auto k : cluster) {
      if (const auto id = g.cells.at(k).id; id != 0) ++votes[id];
    }
    std::uint32_t id = 0;
    int best = 0;
    for (const auto& [vid, n] : votes) {
      if (!taken.count(vid) && (n > best || (n == best && vid < id))) {
        best = n;
        id = vid;
      }
    }
    if (id == 0) id = next_id_++;
    taken.insert(id);
    bool unchanged = votes.size() == 1 && votes.count(id) && cluster_cells_[id] == cluster.size();
    for (auto k : cluster) {
      auto& cell = g.cells.at(k);
      unchanged = unchanged && cell.confirmed_frame != g.frame;
      cell.id = id;
    }
    cluster_cells_[id] = cluster.size();
    g.members[id] = cluster;
    if (unchanged) {
      if (auto it = previous.find(id); it != previous.end()) {
        result.push_back(it->second);  // same cells as last time: same outline
        continue;
      }
    }
    auto pieces = outlines(cluster);
    // A cluster of several pieces is rebuilt every time (reuse keeps one obstacle per id).
    if (pieces.size() > 1) cluster_cells_[id] = std::numeric_limits<std::size_t>::max();
    for (std::size_t pi = 0; pi < pieces.size(); ++pi) {
      const std::uint32_t piece_id = pi == 0 ? id : next_id_++;
      owner_[piece_id] = id;
      const auto it = previous.find(piece_id);
      result.push_back(model_piece(std::move(pieces[pi]), piece_id, scan, pose, t,
                                   it == previous.end() ? nullptr : &it->second));
    }
  }
  for (std::uint32_t id : touched) {
    if (!taken.count(id)) g.members.erase(id);
  }
  std::stable_sort(result.begin(), result.end(), [](const auto& a, const auto& b) {
    return a.known_a_priori != b.known_a_priori ? a.known_a_priori : a.id < b.id;
  });
  map_.obstacles = std::move(result);
  // Per-id state of obstacles that are gone.
  std::unordered_set<std::uint32_t> alive;
  for (const auto& o : map_.obstacles) alive.insert(o.id);
  std::erase_if(concave_, [&](const auto& kv) { return !alive.count(kv.first); });
  std::erase_if(cluster_cells_, [&](const auto& kv) { return !alive.count(kv.first); });
  std::erase_if(owner_, [&](const auto& kv) { return !alive.count(kv.first); });
  rebuild_c_obstacles();
  ++map_.version;
}

void Modeller::set_clearance(double d) {
  if (d == p_.clearance_m) return;
  p_.clearance_m = d;
  map_.clearance_m = d;
  c_obstacles_.set_clearance(d);
  rebuild_c_obstacles();
  ++map_.version;
}

void Modeller::rebuild_c_obstacles() {
  std::vector<CObstacleBuilder::Input> in;
  for (const auto& o : map_.obstacles) in.push_back({o.id, &o.shape, o.outline_tolerance_m});
  map_.c_obstacles = c_obstacles_.build(in);
}

void Modeller::add_footprint(const SonarScan& s, const Pose& pose) {
  if (have_footprint_pose_) {
    const double moved = std::hypot(pose.x_m - footprint_pose_.x_m, pose.y_m - footprint_pose_.y_m);
    const double turned =
        std::abs(wrap(pose.psi_rad - footprint_pose_.psi_rad)) * 180.0 / std::numbers::pi;
    if (moved < p_.known_area_min_move_m && turned < p_.known_area_min_turn_deg) return;
  }
  have_footprint_pose_ = true;
  footprint_pose_ = pose;
  const Polygon fp = geometry::sector({pose.x_m, pose.y_m}, pose.psi_rad, s.fov_rad / 2.0,
                                      s.range_min_m, s.range_max_m, 13);
  // Only the tiles under the footprint change. Each keeps its part of the known area over the
  // tile widened by a margin (simplification moves edges inward by at most its tolerance, so
  // the widened part still covers the tile), and publishes that part cut to the tile exactly.
  const double tol = p_.known_area_simplify_m;
  const double margin = 2.0 * tol + 1.0;
  geometry::Box fb;
  bg::envelope(fp, fb);
  const auto tile_index = [](double v) {
    return static_cast<std::int32_t>(std::floor(v / kKnownTile_m));
  };
  for (std::int32_t tx = tile_index(fb.min_corner().x()); tx <= tile_index(fb.max_corner().x());
       ++tx) {
    for (std::int32_t ty = tile_index(fb.min_corner().y()); ty <= tile_index(fb.max_corner().y());
         ++ty) {
      const geometry::Box box(Point(tx * kKnownTile_m, ty * kKnownTile_m),
                              Point((tx + 1) * kKnownTile_m, (ty + 1) * kKnownTile_m));
      const geometry::Box wide(Point(box.min_corner().x() - margin, box.min_corner().y() - margin),
                               Point(box.max_corner().x() + margin, box.max_corner().y() + margin));
      MultiPolygon part;
      bg::intersection(fp, wide, part);
      if (part.empty()) continue;
      KnownTile& tile = known_tiles_[key_of(tx, ty)];
      tile.wide = tile.wide.empty() ? part : geometry::unite(tile.wide, part);
      tile.wide = geometry::simplify(tile.wide, tol);
      tile.piece.clear();
      bg::intersection(tile.wide, box, tile.piece);
    }
  }
  map_.known_area.clear();
  for (const auto& [key, tile] : known_tiles_)
    map_.known_area.insert(map_.known_area.end(), tile.piece.begin(), tile.piece.end());
  ++map_.version;
}

void PoseHistory::add(double t, const Pose& p) {
  if (!items_.empty() && t <= items_.back().first) return;
  items_.emplace_back(t, p);
  while (items_.size() > 2 && items_.front().first < t - keep_s_) items_.erase(items_.begin());
}

bool PoseHistory::at(double t, Pose& out, double max_extra) const {
  if (items_.empty()) return false;
  if (t <= items_.front().first) {
    out = items_.front().second;
    return items_.front().first - t <= max_extra;
  }
  if (t >= items_.back().first) {
    out = items_.back().second;
    return t - items_.back().first <= max_extra;
  }
  auto hi = std::lower_bound(items_.begin(), items_.end(), t,
                             [](const auto& item, double v) { return item.first < v; });
  auto lo = hi - 1;
  const double f = (t - lo->first) / (hi->first - lo->first);
  out.x_m = lo->second.x_m + f * (hi->second.x_m - lo->second.x_m);
  out.y_m = lo->second.y_m + f * (hi->second.y_m - lo->second.y_m);
  out.psi_rad = wrap(lo->second.psi_rad + f * wrap(hi->second.psi_rad - lo->second.psi_rad));
  return true;
}

}  // namespace taut::mapping

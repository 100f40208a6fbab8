#include "common/mapping/evidence_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "common/mapping/cell_key.hpp"

namespace taut::mapping {
namespace bg = boost::geometry;
using geometry::Point;

bool FrameView::seen_through(const Point& q, double far_limit_m) const {
  const double dx = q.x() - pose_.x_m, dy = q.y() - pose_.y_m, r = std::hypot(dx, dy);
  if (r <= scan_.range_min_m || r >= far_limit_m) return false;
  const float* angles = scan_.beam_angles_rad;
  const int nb = scan_.beams;
  const auto rel = static_cast<float>(
      std::remainder(std::atan2(dy, dx) - pose_.psi_rad, 2.0 * std::numbers::pi));
  if (rel < angles[0] || rel > angles[nb - 1]) return false;
  const int b = static_cast<int>(std::lower_bound(angles, angles + nb, rel) - angles);
  // Seen through: every beam within one sigma of the position error saw past the cell by
  // one sigma. (Two sigma kept the scatter of a wall's echoes, which reaches two sigma in
  // front of it, from ever being seen through: the wall grew by its error band, and a
  // channel 3 d_c wide closed in C-space under 1 m of navigation noise.)
  const double reach_m = sigma_m_;
  const double spacing = scan_.fov_rad / nb;
  const int w =
      1 + (reach_m > 0.0 ? static_cast<int>(std::ceil(std::atan2(reach_m, r) / spacing)) : 0);
  const double beyond = r + cell_m_ + reach_m;
  for (int k = std::max(0, b - w); k <= std::min(nb - 1, b + w); ++k) {
    if (!(shadow[static_cast<std::size_t>(k)] > beyond)) return false;
  }
  return true;
}

std::int64_t EvidenceGrid::tile_of(std::int64_t k) {
  return key_of(kx(k) >> kTileBits, ky(k) >> kTileBits);
}

EvidenceGrid::Cell& EvidenceGrid::at(std::int64_t k) {
  auto [it, fresh] = cells.try_emplace(k);
  if (fresh) {
    tiles_[tile_of(k)].push_back(k);
    unconfirmed_.insert(k);
  }
  return it->second;
}

void EvidenceGrid::erase(std::int64_t k) {
  auto t = tiles_.find(tile_of(k));
  if (t != tiles_.end()) {
    std::erase(t->second, k);
    if (t->second.empty()) tiles_.erase(t);
  }
  unconfirmed_.erase(k);
  cells.erase(k);
}

bool EvidenceGrid::forget(std::int64_t k) {
  const Cell* cell = find(k);
  if (!cell) return false;
  const bool changes = cell->confirmed || cell->id != 0;
  if (cell->id != 0) dirty_ids.insert(cell->id);
  erase(k);
  return changes;
}

EvidenceGrid::Cell* EvidenceGrid::find(std::int64_t k) {
  auto it = cells.find(k);
  return it == cells.end() ? nullptr : &it->second;
}

const EvidenceGrid::Cell* EvidenceGrid::find(std::int64_t k) const {
  auto it = cells.find(k);
  return it == cells.end() ? nullptr : &it->second;
}

// Evidence fades toward "unknown" with the half-life (applied when a cell is next touched).
void EvidenceGrid::fade(Cell& cell, double t) const {
  if (t > cell.updated_s) {
    cell.log_odds *= std::exp2(-(t - cell.updated_s) / p_.evidence_half_life_s);
    cell.updated_s = t;
  }
}

bool EvidenceGrid::going(const Cell& cell) const {
  return cell.confirmed ? cell.log_odds < p_.release_log_odds : cell.log_odds <= 0.0;
}

std::vector<std::int64_t> EvidenceGrid::update(const Detections& d, FrameView& view, double t,
                                               const KnownTest& near_known, bool& changed) {
  ++frame;
  const SensorModel model(p_, view.scan(), d.false_alarm_bin);
  cast_shadows(d, view, near_known);
  std::vector<std::int64_t> hit = add_hits(d, view.scan().beams, model, t, near_known, changed);
  for (std::int64_t k : clear_seen(view, model, t)) {
    const Cell* cell = find(k);
    if (!cell) continue;  // listed twice
    // A confirmed cell, or a supporting one an outline was traced through, changes it.
    if (cell->confirmed || cell->id != 0) {
      changed = true;
      if (cell->id != 0) dirty_ids.insert(cell->id);
    }
    erase(k);
  }
  return hit;
}

void EvidenceGrid::cast_shadows(const Detections& d, FrameView& view, const KnownTest& near_known) {
  const double credible = half_confirmed();
  for (std::size_t i = 0; i < d.size(); ++i) {
    auto& sh = view.shadow[static_cast<std::size_t>(d.beams[i])];
    if (d.ranges_m[i] >= sh) continue;
    const Cell* cell = find(cell_key(d.points[i].x(), d.points[i].y(), p_.cell_m));
    if ((cell && (cell->confirmed || cell->log_odds >= credible)) || near_known(d.points[i]))
      sh = d.ranges_m[i];
  }
}

std::vector<std::int64_t> EvidenceGrid::add_hits(const Detections& det, int beams,
                                                 const SensorModel& model, double t,
                                                 const KnownTest& near_known, bool& changed) {
  const double c = p_.cell_m;
  const double sigma = p_.position_sigma_m;
  const int spread = sigma > 0.0 ? static_cast<int>(std::ceil(2.0 * sigma / c)) : 0;
  // The echoes, and the points between the nearest echoes of neighbouring beams closer than
  // bridge_m (a wall at grazing incidence is hit a beam spacing apart: 2 m at 60 m, 10 deg).
  const std::size_t none = det.size();
  std::vector<std::pair<Point, double>> points;  // world point, range
  std::vector<std::size_t> nearest(static_cast<std::size_t>(beams), none);
  for (std::size_t i = 0; i < det.size(); ++i) {
    points.emplace_back(det.points[i], det.ranges_m[i]);
    auto& n = nearest[static_cast<std::size_t>(det.beams[i])];
    if (n == none || det.ranges_m[i] < det.ranges_m[n]) n = i;
  }
  for (std::size_t b = 0; p_.bridge_m > 0.0 && b + 1 < nearest.size(); ++b) {
    const std::size_t i = nearest[b], j = nearest[b + 1];
    if (i == none || j == none) continue;
    const Point &a = det.points[i], &e = det.points[j];
    const double gap = bg::distance(a, e);
    if (gap > p_.bridge_m) continue;
    const int steps = static_cast<int>(gap / (0.5 * c));
    for (int k = 1; k < steps; ++k) {
      const double f = static_cast<double>(k) / steps;
      points.emplace_back(Point(a.x() + f * (e.x() - a.x()), a.y() + f * (e.y() - a.y())),
                          det.ranges_m[i] + f * (det.ranges_m[j] - det.ranges_m[i]));
    }
  }
  // The cells within the spread's radius (1 without one): a hit's false-alarm rate is theirs.
  const double spread_cells =
      spread > 0 ? std::max(1.0, std::numbers::pi * 4.0 * sigma * sigma / (c * c)) : 1.0;
  std::unordered_map<std::int64_t, double> frame_hits;
  std::vector<std::int64_t> hit;  // the cells the echoes fell in
  for (const auto& [d, range] : points) {
    if (near_known(d)) continue;
    const double l = model.hit_evidence(range, spread_cells);
    const std::int64_t centre = cell_key(d.x(), d.y(), c);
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
  const double top = saturation();
  for (const auto& [k, l] : frame_hits) {
    if (l <= 0.0) continue;
    auto& cell = at(k);
    fade(cell, t);
    cell.hit_frame = frame;
    cell.log_odds = std::min(cell.log_odds + l, top);
    cell.last_hit_s = t;
    if (!cell.confirmed && cell.log_odds >= p_.confirm_log_odds) {
      cell.confirmed = true;
      cell.confirmed_frame = frame;
      unconfirmed_.erase(k);
      confirmed_list_.push_back(k);
      dirty.push_back(k);
      changed = true;
    }
  }
  std::sort(hit.begin(), hit.end());
  hit.erase(std::unique(hit.begin(), hit.end()), hit.end());
  return hit;
}

std::vector<std::int64_t> EvidenceGrid::clear_seen(const FrameView& view, const SensorModel& model,
                                                   double t) {
  // Pass-through: cells under the footprint, not hit, that this frame's beams saw through,
  // found by tile. Unconfirmed cells with no belief left go, confirmed ones below the
  // release level.
  const double c = p_.cell_m;
  const double top = saturation();
  const SonarScan& scan = view.scan();
  const Pose& pose = view.pose();
  std::vector<std::int64_t> gone;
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
    return static_cast<std::int32_t>(std::floor(v / c)) >> kTileBits;
  };
  for (std::int32_t tx = tile_index(x0); tx <= tile_index(x1); ++tx) {
    for (std::int32_t ty = tile_index(y0); ty <= tile_index(y1); ++ty) {
      auto tile = tiles_.find(key_of(tx, ty));
      if (tile == tiles_.end()) continue;
      for (std::int64_t k : tile->second) {
        auto& cell = cells.at(k);
        if (cell.hit_frame == frame) continue;
        const Point centre((kx(k) + 0.5) * c, (ky(k) + 0.5) * c);
        if (!view.seen_through(centre, scan.range_max_m - c)) continue;
        fade(cell, t);
        const double range = std::hypot(centre.x() - pose.x_m, centre.y() - pose.y_m);
        cell.log_odds = std::max(cell.log_odds + model.miss_evidence(range), -top);
        if (going(cell)) gone.push_back(k);
      }
    }
  }
  // Unconfirmed cells not hit for a while age out.
  for (std::int64_t k : unconfirmed_) {
    if (t - cells.at(k).last_hit_s > p_.age_out_s) gone.push_back(k);
  }
  fade_slice(t, gone);
  return gone;
}

// A slice of the confirmed cells fades, so that every confirmed cell is looked at about every
// 10 s whatever the map's size.
void EvidenceGrid::fade_slice(double t, std::vector<std::int64_t>& gone) {
  auto& list = confirmed_list_;
  const std::size_t slice = std::min(list.size(), std::max<std::size_t>(64, list.size() / 150));
  for (std::size_t n = 0; n < slice && !list.empty(); ++n) {
    if (fade_cursor_ >= list.size()) {
      fade_cursor_ = 0;
      ++fade_round_;
    }
    const std::int64_t k = list[fade_cursor_];
    Cell* cell = find(k);
    if (!cell || !cell->confirmed || cell->faded_round == fade_round_) {
      list[fade_cursor_] = list.back();  // erased since, or listed twice: drop the entry
      list.pop_back();
      continue;
    }
    cell->faded_round = fade_round_;
    fade(*cell, t);
    if (going(*cell)) gone.push_back(k);
    ++fade_cursor_;
  }
}

}  // namespace taut::mapping

#include "common/mapping/modeller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <unordered_set>

#include "common/mapping/cell_key.hpp"
#include "common/mapping/detection.hpp"
#include "common/mapping/outline.hpp"

namespace taut::mapping {
namespace bg = boost::geometry;
using geometry::MultiPolygon;
using geometry::Point;
using geometry::Polygon;

namespace {

// A shape Boost.Geometry calls invalid becomes its convex hull: valid, and holding all of the
// shape, so that no point of it comes nearer anything. True if it was replaced.
bool make_valid(Polygon& p) {
  if (geometry::validity_problem(p).empty()) return false;
  Polygon hull;
  bg::convex_hull(p, hull);
  p = std::move(hull);
  return true;
}

}  // namespace

Modeller::Modeller(ModellerParams p, std::vector<Polygon> known)
    : p_(std::move(p)),
      grid_(p_),
      c_obstacles_(p_.clearance_m, p_.points_per_circle),
      known_area_({p_.known_area_simplify_m, p_.known_area_min_move_m, p_.known_area_min_turn_deg}),
      tracker_(p_.tracking) {
  map_.clearance_m = p_.clearance_m;
  for (auto& k : known) {
    ModelledObstacle o;
    o.id = next_id_++;
    bg::correct(k);
    o.shape = std::move(k);
    if (make_valid(o.shape)) ++repaired_;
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

std::size_t Modeller::drop_masked(Detections& d, const std::vector<geometry::Polygon>& masks) {
  std::vector<geometry::Box> boxes;
  boxes.reserve(masks.size());
  for (const auto& m : masks) boxes.push_back(bg::return_envelope<geometry::Box>(m));
  std::size_t kept = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    bool inside = false;
    for (std::size_t k = 0; k < masks.size() && !inside; ++k) {
      inside = bg::covered_by(d.points[i], boxes[k]) && bg::covered_by(d.points[i], masks[k]);
    }
    if (inside) continue;
    d.points[kept] = d.points[i];
    d.beams[kept] = d.beams[i];
    d.ranges_m[kept] = d.ranges_m[i];
    ++kept;
  }
  const std::size_t dropped = d.size() - kept;
  d.points.resize(kept);
  d.beams.resize(kept);
  d.ranges_m.resize(kept);
  return dropped;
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

UpdateStats Modeller::update(const SonarScan& scan, const Pose& pose, double t,
                             const std::vector<geometry::Polygon>& moving) {
  UpdateStats st;
  detect(p_, scan, pose, detections_);
  st.detections = detections_.size();
  if (!moving.empty()) st.masked = drop_masked(detections_, moving);
  bool changed = p_.track_moving && track(scan, pose, t, st);
  FrameView view(p_, scan, pose);
  const auto hit = grid_.update(
      detections_, view, t, [this](const Point& q) { return near_known(q); }, changed);
  st.cells = grid_.cells.size();
  count_sightings(hit, t);
  const std::uint64_t before = map_.version;
  if (changed) rebuild_obstacles(view, t);
  add_footprint(scan, pose);
  st.changed = map_.version != before;
  return st;
}

// The tracker on this frame's echoes: a moving track's echoes leave the detections (they are
// not evidence of a standing obstacle), and the moving tracks become map_.moving.
bool Modeller::track(const SonarScan& scan, const Pose& pose, double t, UpdateStats& st) {
  const int nb = scan.beams;
  if (nb <= 0) return false;
  const float* angles = scan.beam_angles_rad;
  Tracker::View view;
  view.in_view = [&](const Point& q) {
    const double dx = q.x() - pose.x_m, dy = q.y() - pose.y_m, r = std::hypot(dx, dy);
    const auto rel = static_cast<float>(
        std::remainder(std::atan2(dy, dx) - pose.psi_rad, 2.0 * std::numbers::pi));
    return r >= scan.range_min_m && r <= scan.range_max_m && rel >= angles[0] &&
           rel <= angles[nb - 1];
  };
  // Empty now, by the evidence so far: no cell within a cell of it holds the evidence of an
  // obstacle (the beams that saw past it took it away, or it aged out unconfirmed). A face
  // that is still there keeps its cells however its seen part shifts.
  const double c = p_.cell_m;
  // The strongest evidence within a cell of q (0 where there is none).
  const auto evidence_near = [&](const Point& q) {
    double most = 0.0;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        if (const auto* cell = grid_.find(cell_key(q.x() + dx * c, q.y() + dy * c, c)))
          most = std::max(most, cell->log_odds);
      }
    }
    return most;
  };
  const double credible = grid_.half_confirmed();
  view.held = [&](const Point& q) { return evidence_near(q) >= credible; };
  view.seen_through = [&](const Point& q) { return evidence_near(q) < p_.release_log_odds; };
  const std::vector<std::uint32_t> ids = tracker_.update(detections_.points, t, view);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] != 0) continue;
    detections_.points[kept] = detections_.points[i];
    detections_.beams[kept] = detections_.beams[i];
    detections_.ranges_m[kept] = detections_.ranges_m[i];
    ++kept;
  }
  st.tracked = ids.size() - kept;
  detections_.points.resize(kept);
  detections_.beams.resize(kept);
  detections_.ranges_m.resize(kept);
  const bool had = !map_.moving.empty();
  map_.moving.clear();
  bool forgot = false;
  for (const Track& tr : tracker_.tracks()) {
    if (!tr.moving) continue;
    if (tr.first_moving_s == t) {
      // Called moving now: the evidence its echoes left while it was not yet is no standing
      // obstacle (no trail behind it).
      for (const auto& [at, points] : tr.history) {
        for (const Point& q : points) {
          for (int dx = -1; dx <= 1; ++dx) {
            for (int dy = -1; dy <= 1; ++dy)
              forgot |= grid_.forget(cell_key(q.x() + dx * c, q.y() + dy * c, c));
          }
        }
      }
    }
    ModelledObstacle o;
    o.id = tr.id;
    o.shape = tr.shape;
    o.hits = static_cast<std::uint32_t>(tr.hits);
    o.confirmed = true;
    o.first_seen_s = tr.born_s;
    o.last_seen_s = o.stamp_s = tr.last_hit_s;
    o.moving = true;
    o.velocity_mps = {tr.x[2], tr.x[3]};
    o.velocity_cov = {tr.P[10], tr.P[11], tr.P[15]};
    o.position_sigma_m = tr.position_sigma_m();
    map_.moving.push_back(std::move(o));
  }
  if (had || !map_.moving.empty()) ++map_.version;
  return forgot;
}

// Per-obstacle detection counts, by the cells' ids from the last labelling.
void Modeller::count_sightings(const std::vector<std::int64_t>& hit, double t) {
  std::unordered_set<std::uint32_t> seen_ids;
  for (std::int64_t k : hit) {
    if (const auto* cell = grid_.find(k); cell && cell->id != 0) seen_ids.insert(cell->id);
  }
  for (auto& o : map_.obstacles) {
    if (seen_ids.count(owner(o.id))) {
      ++o.hits;
      o.last_seen_s = t;
    }
  }
}

std::vector<std::vector<std::int64_t>> Modeller::clusters_from(
    const std::vector<std::int64_t>& seeds) const {
  const EvidenceGrid& g = grid_;
  const int L = p_.link_cells;
  std::vector<std::vector<std::int64_t>> out;
  std::unordered_set<std::int64_t> done;
  // Cells with half the evidence of a confirmation join the obstacles they touch: a wall
  // seen at grazing incidence, confirmed in stretches, stays one outline.
  const double support = g.half_confirmed();
  const auto member = [&](const EvidenceGrid::Cell* cell) {
    return cell && (cell->confirmed || cell->log_odds >= support);
  };
  for (std::int64_t seed : seeds) {
    const EvidenceGrid::Cell* s = g.find(seed);
    if (!s || !s->confirmed || !done.insert(seed).second) continue;
    std::vector<std::int64_t> cluster{seed};
    for (std::size_t i = 0; i < cluster.size(); ++i) {
      const std::int32_t x = kx(cluster[i]), y = ky(cluster[i]);
      for (int ddx = -L; ddx <= L; ++ddx) {
        for (int ddy = -L; ddy <= L; ++ddy) {
          const std::int64_t k = key_of(x + ddx, y + ddy);
          const EvidenceGrid::Cell* cell = g.find(k);
          if (!member(cell) || !done.insert(k).second) continue;
          cluster.push_back(k);
        }
      }
    }
    out.push_back(std::move(cluster));
  }
  return out;
}

ModelledObstacle Modeller::model_piece(Polygon poly, std::uint32_t piece_id, const FrameView& view,
                                       double t, const ModelledObstacle* previous) {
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
        if (view.seen_through(q, view.scan().range_max_m)) ++free_samples;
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
  if (make_valid(o.shape)) ++repaired_;
  return o;
}

std::uint32_t Modeller::owner(std::uint32_t obstacle_id) const {
  const auto it = owner_.find(obstacle_id);
  return it == owner_.end() ? obstacle_id : it->second;
}

// The clusters that may have changed: those that lost a confirmed cell, and those within
// link_cells of a newly confirmed one. Only they are labelled again; every other obstacle
// stays. `touched`: the ids of the clusters they were.
std::vector<std::vector<std::int64_t>> Modeller::changed_clusters(
    std::unordered_set<std::uint32_t>& touched) {
  EvidenceGrid& g = grid_;
  const int L = p_.link_cells;
  touched = g.dirty_ids;
  std::vector<std::int64_t> seeds;
  for (std::int64_t k : g.dirty) {
    if (const EvidenceGrid::Cell* cell = g.find(k); cell && cell->confirmed) seeds.push_back(k);
    for (int ddx = -L; ddx <= L; ++ddx) {
      for (int ddy = -L; ddy <= L; ++ddy) {
        const EvidenceGrid::Cell* n = g.find(key_of(kx(k) + ddx, ky(k) + ddy));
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
  return clusters;
}

// One changed cluster: its id (the most common previous id among its cells that no cluster
// labelled before it took), then its pieces as obstacles into `result`.
void Modeller::label(const std::vector<std::int64_t>& cluster,
                     const std::unordered_map<std::uint32_t, ModelledObstacle>& previous,
                     std::unordered_set<std::uint32_t>& taken, const FrameView& view, double t,
                     std::vector<ModelledObstacle>& result) {
  EvidenceGrid& g = grid_;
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
      return;
    }
  }
  auto pieces = outline_pieces(cluster, p_.cell_m, p_.link_cells);
  // A cluster of several pieces is rebuilt every time (reuse keeps one obstacle per id).
  if (pieces.size() > 1) cluster_cells_[id] = std::numeric_limits<std::size_t>::max();
  for (std::size_t pi = 0; pi < pieces.size(); ++pi) {
    const std::uint32_t piece_id = pi == 0 ? id : next_id_++;
    owner_[piece_id] = id;
    const auto it = previous.find(piece_id);
    result.push_back(model_piece(std::move(pieces[pi]), piece_id, view, t,
                                 it == previous.end() ? nullptr : &it->second));
  }
}

void Modeller::rebuild_obstacles(const FrameView& view, double t) {
  std::unordered_set<std::uint32_t> touched;
  const auto clusters = changed_clusters(touched);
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
  for (const auto& cluster : clusters) label(cluster, previous, taken, view, t, result);
  for (std::uint32_t id : touched) {
    if (!taken.count(id)) grid_.members.erase(id);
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
  for (auto& c : map_.c_obstacles)
    if (make_valid(c.shape)) ++repaired_;
}

void Modeller::add_footprint(const SonarScan& s, const Pose& pose) {
  if (!known_area_.add(s, pose)) return;
  map_.known_area = known_area_.pieces();
  ++map_.version;
}

}  // namespace taut::mapping

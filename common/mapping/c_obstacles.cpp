#include "common/mapping/c_obstacles.hpp"

#include <algorithm>
#include <map>

#include <boost/geometry/index/rtree.hpp>

namespace taut::mapping {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

void CObstacleBuilder::set_clearance(double clearance_m) {
  if (clearance_m == clearance_m_) return;
  clearance_m_ = clearance_m;
  grown_.clear();
  meets_.clear();
  unions_.clear();
}

std::vector<CObstacle> CObstacleBuilder::build(const std::vector<Input>& obstacles) {
  stats_ = {};
  const auto order = regrow(obstacles);
  return unite(order, group(order));
}

// Grows what changed, and what has a door (corners that face a neighbour across nearly 2 d)
// that changed with its neighbours; forgets what is gone. The grown obstacles in input order.
std::vector<std::pair<std::uint32_t, CObstacleBuilder::Grown*>> CObstacleBuilder::regrow(
    const std::vector<Input>& obstacles) {
  geometry::GrowOptions go;
  go.points_per_circle = points_per_circle_;
  // Neighbours: obstacles whose shapes come within both growths and their corners' tolerance
  // of each other (boxes of the shapes, each widened by its own reach), for doors.
  const std::size_t n_in = obstacles.size();
  using Entry = std::pair<geometry::Box, std::size_t>;
  std::vector<Entry> reach_boxes;
  for (std::size_t i = 0; i < n_in; ++i) {
    const double d = clearance_m_ + obstacles[i].slack_m;
    const double r = d + geometry::corner_tolerance(d, points_per_circle_);
    reach_boxes.push_back(
        {geometry::widened(bg::return_envelope<geometry::Box>(*obstacles[i].shape), r), i});
  }
  const bgi::rtree<Entry, bgi::rstar<16>> reach_tree(reach_boxes.begin(), reach_boxes.end());
  std::vector<bool> changed(n_in);
  for (std::size_t i = 0; i < n_in; ++i) {
    const auto& o = obstacles[i];
    auto it = grown_.find(o.id);
    changed[i] = it == grown_.end() || it->second.slack_m != o.slack_m ||
                 !geometry::identical(it->second.shape, *o.shape);
  }
  std::unordered_map<std::uint32_t, Grown> grown;
  std::vector<std::pair<std::uint32_t, Grown*>> order;
  std::vector<Entry> near;
  for (std::size_t i = 0; i < n_in; ++i) {
    const auto& o = obstacles[i];
    near.clear();
    reach_tree.query(bgi::intersects(reach_boxes[i].first), std::back_inserter(near));
    std::vector<std::uint32_t> ids;
    bool neighbour_changed = false;
    for (const auto& [b, j] : near) {
      if (j == i) continue;
      ids.push_back(obstacles[j].id);
      neighbour_changed = neighbour_changed || changed[j];
    }
    std::sort(ids.begin(), ids.end());
    auto it = grown_.find(o.id);
    const bool kept = !changed[i] && it != grown_.end();
    Grown g;
    if (kept) g = std::move(it->second);
    const double d = clearance_m_ + o.slack_m;
    geometry::Polygon corrected = *o.shape;
    bg::correct(corrected);  // as grow() takes it: door_corners' vertex order
    std::vector<bool> doors = g.doors;
    if (!kept || neighbour_changed || ids != g.neighbours) {
      geometry::MultiPolygon others;
      for (const auto& [b, j] : near)
        if (j != i) others.push_back(*obstacles[j].shape);
      doors = geometry::door_corners(corrected, d, others, points_per_circle_);
    }
    if (kept && doors == g.doors) {
      g.neighbours = std::move(ids);
      g.fresh = false;
    } else {
      g.shape = *o.shape;
      g.slack_m = o.slack_m;
      g.neighbours = std::move(ids);
      go.stats = &stats_.growth;
      g.grown = geometry::grow(corrected, d, doors, go);
      g.doors = std::move(doors);
      bg::envelope(g.grown, g.box);
      g.fresh = true;
      ++stats_.regrown;
    }
    auto [at, inserted] = grown.insert_or_assign(o.id, std::move(g));
    order.push_back({o.id, &at->second});
  }
  grown_ = std::move(grown);  // the elements stay where they are: `order` still points at them
  return order;
}

// Overlapping pairs through an R-tree of the grown boxes (a pair's verdict kept while neither
// was regrown); groups by union-find, each a list of indices into `order`.
std::vector<std::vector<std::size_t>> CObstacleBuilder::group(
    const std::vector<std::pair<std::uint32_t, Grown*>>& order) {
  using Entry = std::pair<geometry::Box, std::size_t>;
  std::vector<Entry> near;

  const std::size_t n = order.size();
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<Entry> boxes;
  for (std::size_t i = 0; i < n; ++i) boxes.push_back({order[i].second->box, i});
  const bgi::rtree<Entry, bgi::rstar<16>> tree(boxes.begin(), boxes.end());
  std::unordered_map<std::uint64_t, bool> meets;
  for (std::size_t i = 0; i < n; ++i) {
    const Grown& a = *order[i].second;
    near.clear();
    tree.query(bgi::intersects(a.box), std::back_inserter(near));
    for (const auto& [box, j] : near) {
      if (j <= i) continue;
      const Grown& b = *order[j].second;
      const std::uint32_t ia = order[i].first, ib = order[j].first;
      const std::uint64_t key =
          (static_cast<std::uint64_t>(std::min(ia, ib)) << 32) | std::max(ia, ib);
      bool m;
      if (auto it = meets_.find(key); it != meets_.end() && !a.fresh && !b.fresh) {
        m = it->second;
      } else {
        m = bg::intersects(a.grown, b.grown);
      }
      meets[key] = m;
      if (m) parent[find(i)] = find(j);
    }
  }
  meets_ = std::move(meets);

  std::map<std::size_t, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < n; ++i) groups[find(i)].push_back(i);
  std::vector<std::vector<std::size_t>> out;
  for (auto& [root, members] : groups) out.push_back(std::move(members));
  return out;
}

// Each group's union, kept while its members and their growths are the same.
std::vector<CObstacle> CObstacleBuilder::unite(
    const std::vector<std::pair<std::uint32_t, Grown*>>& order,
    const std::vector<std::vector<std::size_t>>& groups) {
  std::map<std::vector<std::uint32_t>, geometry::MultiPolygon> unions;
  for (const auto& members : groups) {
    std::vector<std::uint32_t> ids;
    bool any_fresh = false;
    for (auto i : members) {
      ids.push_back(order[i].first);
      any_fresh = any_fresh || order[i].second->fresh;
    }
    std::sort(ids.begin(), ids.end());
    auto it = unions_.find(ids);
    if (!any_fresh && it != unions_.end()) {
      unions.emplace(std::move(ids), std::move(it->second));
      continue;
    }
    // Checked: every member's obstacle grown by its own d_c + slack is held by the union.
    std::vector<geometry::MultiPolygon> parts;
    std::vector<geometry::Clearance> hold;
    for (auto i : members) {
      parts.push_back(order[i].second->grown);
      hold.push_back({&order[i].second->shape, clearance_m_ + order[i].second->slack_m});
    }
    geometry::MultiPolygon acc =
        members.size() == 1 ? std::move(parts.front())
                            : geometry::unite_grown(std::move(parts), hold, &stats_.growth);
    ++stats_.united;
    unions.emplace(std::move(ids), std::move(acc));
  }
  unions_ = std::move(unions);
  std::vector<CObstacle> out;
  for (const auto& [ids, mp] : unions_) {
    for (const auto& poly : mp) out.push_back({poly, ids});
  }
  return out;
}

}  // namespace taut::mapping

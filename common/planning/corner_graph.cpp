#include "common/planning/corner_graph.hpp"

#include <algorithm>
#include <bit>
#include <unordered_set>

namespace taut::planning {
namespace bg = boost::geometry;
using geometry::Point;

namespace {

// Versions of additions kept for patching; a list older than that is rebuilt.
constexpr std::size_t kAddedVersionsKept = 64;

std::uint64_t mix(std::uint64_t h, double v) {
  h ^= std::bit_cast<std::uint64_t>(v + 0.0);  // +0.0: -0 and 0 hash alike
  return h * 0x100000001b3ull;
}

std::uint64_t hash_ring(std::uint64_t h, const geometry::Ring& r) {
  for (const auto& p : r) h = mix(mix(h, p.x()), p.y());
  return mix(h, static_cast<double>(r.size()));
}

std::uint64_t hash_polygon(const geometry::Polygon& p) {
  std::uint64_t h = hash_ring(0xcbf29ce484222325ull, p.outer());
  for (const auto& r : p.inners()) h = hash_ring(h, r);
  return h;
}

std::uint64_t hash_corner(const FreeSpace::Corner& c) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const Point* p : {&c.p, &c.prev, &c.next}) h = mix(mix(h, p->x()), p->y());
  return h;
}

bool both_tangent(const FreeSpace::Corner& a, const FreeSpace::Corner& b) {
  return tangent(a, b.p) && tangent(b, a.p);
}

std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

}  // namespace

void CornerGraph::reset() {
  corners_.clear();
  is_alive_.clear();
  alive_ids_.clear();
  id_of_key_.clear();
  partners_.clear();
  partners_version_.clear();
  added_.clear();
  link_free_.clear();
}

void CornerGraph::update(const geometry::MultiPolygon& cb) {
  if (space_ && geometry::identical(cb, space_->cb())) return;
  ++version_;
  ++stats_.versions;
  // The obstacles that appeared or went away: links across their boxes are judged again.
  std::vector<std::uint64_t> hashes;
  std::vector<geometry::Box> boxes;
  for (const auto& p : cb) {
    hashes.push_back(hash_polygon(p));
    geometry::Box b;
    bg::envelope(p, b);
    boxes.push_back(b);
  }
  const std::unordered_multiset<std::uint64_t> old_set(poly_hashes_.begin(), poly_hashes_.end()),
      new_set(hashes.begin(), hashes.end());
  std::vector<geometry::Box> changed;
  for (std::size_t i = 0; i < hashes.size(); ++i)
    if (!old_set.count(hashes[i])) changed.push_back(boxes[i]);
  for (std::size_t i = 0; i < poly_hashes_.size(); ++i)
    if (!new_set.count(poly_hashes_[i])) changed.push_back(poly_boxes_[i]);
  poly_hashes_ = std::move(hashes);
  poly_boxes_ = std::move(boxes);
  space_ = std::make_unique<FreeSpace>(cb);

  // Mostly retired ids: start afresh rather than carry them.
  if (corners_.size() > 2 * alive_ids_.size() + 1024) reset();

  // Corners keep their ids while their vertex and its two neighbours are unchanged.
  std::vector<bool> claimed(corners_.size(), false);
  std::vector<std::uint32_t> added;
  std::unordered_map<std::uint64_t, std::uint32_t> id_of_key;
  for (const auto& c : space_->corners()) {
    const std::uint64_t key = hash_corner(c);
    auto it = id_of_key_.find(key);
    std::uint32_t id;
    if (it != id_of_key_.end() && !claimed[it->second] && is_alive_[it->second]) {
      id = it->second;
    } else {
      id = static_cast<std::uint32_t>(corners_.size());
      corners_.push_back(c);
      is_alive_.push_back(true);
      partners_.emplace_back();
      partners_version_.push_back(0);
      claimed.push_back(false);
      added.push_back(id);
    }
    claimed[id] = true;
    id_of_key.emplace(key, id);
  }
  id_of_key_ = std::move(id_of_key);
  alive_ids_.clear();
  for (std::uint32_t id = 0; id < corners_.size(); ++id) {
    is_alive_[id] = claimed[id];
    if (claimed[id]) {
      alive_ids_.push_back(id);
    } else {
      partners_[id].clear();
      partners_[id].shrink_to_fit();
      partners_version_[id] = 0;
    }
  }
  added_.emplace_back(version_, std::move(added));
  if (added_.size() > kAddedVersionsKept) added_.erase(added_.begin());

  // Verdicts stay unless an end retired or the segment meets a changed obstacle's box.
  std::erase_if(link_free_, [&](const auto& kv) {
    const auto a = static_cast<std::uint32_t>(kv.first >> 32);
    const auto b = static_cast<std::uint32_t>(kv.first & 0xffffffffu);
    bool drop = !is_alive_[a] || !is_alive_[b];
    if (!drop && !changed.empty()) {
      const geometry::Segment s(corners_[a].p, corners_[b].p);
      for (const auto& box : changed) {
        if (bg::intersects(s, box)) {
          drop = true;
          break;
        }
      }
    }
    ++(drop ? stats_.links_dropped : stats_.links_kept);
    return drop;
  });
}

const std::vector<std::uint32_t>& CornerGraph::partners(std::uint32_t id) {
  auto& list = partners_[id];
  std::uint64_t& at = partners_version_[id];
  if (at == version_) return list;
  const FreeSpace::Corner& c = corners_[id];
  if (at == 0 || added_.empty() || at + 1 < added_.front().first) {
    list.clear();
    for (std::uint32_t v : alive_ids_) {
      if (v != id && both_tangent(c, corners_[v])) list.push_back(v);
    }
    ++stats_.rebuilt_lists;
  } else {
    std::erase_if(list, [&](std::uint32_t v) { return !is_alive_[v]; });
    for (const auto& [version, ids] : added_) {
      if (version <= at) continue;
      for (std::uint32_t v : ids) {
        if (v != id && is_alive_[v] && both_tangent(c, corners_[v])) list.push_back(v);
      }
    }
    ++stats_.patched_lists;
  }
  at = version_;
  return list;
}

bool CornerGraph::link_free(std::uint32_t a, std::uint32_t b) {
  const auto [it, fresh] = link_free_.try_emplace(pair_key(a, b), false);
  if (fresh) {
    ++stats_.links_tested;
    it->second = !space_->enters(corners_[a].p, corners_[b].p);
  }
  return it->second;
}

}  // namespace taut::planning

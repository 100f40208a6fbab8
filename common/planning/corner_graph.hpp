#pragma once
// The part of the VRBVG that does not depend on q_init or q_goal: the corners of CB and the
// links among them (tangent at both ends, in free space), kept from one planning cycle to the
// next. A new map usually differs from the last by a few obstacles: corners keep their ids
// across versions, each corner's list of tangent partners is patched with the corners added
// since it was built, and a link's verdict (free or blocked) is kept unless the link's
// segment meets the box of an obstacle that appeared or went away.

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "common/geometry/geometry.hpp"
#include "common/planning/free_space.hpp"

namespace taut::planning {

class CornerGraph {
 public:
  // Takes this cycle's CB (cheap when it is the last one).
  void update(const geometry::MultiPolygon& cb);
  const FreeSpace& space() const { return *space_; }

  // Corner ids run 0 .. id_count() - 1; some are retired (their obstacle changed).
  std::size_t id_count() const { return corners_.size(); }
  const std::vector<std::uint32_t>& alive() const { return alive_ids_; }
  const FreeSpace::Corner& corner(std::uint32_t id) const { return corners_[id]; }
  // The corners that `id` can be linked to: tangent at both ends (their segments may still
  // be blocked: see link_free).
  const std::vector<std::uint32_t>& partners(std::uint32_t id);
  // The segment between two corners lies in free space (remembered across cycles).
  bool link_free(std::uint32_t a, std::uint32_t b);

  struct Stats {
    std::uint64_t versions = 0, rebuilt_lists = 0, patched_lists = 0, links_tested = 0,
                  links_kept = 0, links_dropped = 0;
  };
  const Stats& stats() const { return stats_; }

 private:
  void reset();

  std::unique_ptr<FreeSpace> space_;
  std::vector<std::uint64_t> poly_hashes_;
  std::vector<geometry::Box> poly_boxes_;
  std::uint64_t version_ = 0;

  std::vector<FreeSpace::Corner> corners_;
  std::vector<bool> is_alive_;
  std::vector<std::uint32_t> alive_ids_;
  std::unordered_map<std::uint64_t, std::uint32_t> id_of_key_;
  // Per corner: its tangent partners, and the version they were brought up to (0: never).
  std::vector<std::vector<std::uint32_t>> partners_;
  std::vector<std::uint64_t> partners_version_;
  // The corners each recent version added, oldest first.
  std::vector<std::pair<std::uint64_t, std::vector<std::uint32_t>>> added_;
  std::unordered_map<std::uint64_t, bool> link_free_;
  Stats stats_;
};

}  // namespace taut::planning

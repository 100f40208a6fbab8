#pragma once
// Contacts (taut/contacts, idl/contact.idl): moving obstacles reported from outside the sonar.
// Checked as they come (a malformed one is refused and counted, never used), kept newest per
// id until their timeout, and placed where they will be (constant velocity from the stamp).
#include <map>
#include <string>
#include <vector>

#include "common/geometry/geometry.hpp"
#include "taut/msg/contact.h"

namespace taut::components {

// No contact moves faster than this [m/s] (scenario::kMaxObstacleSpeed_mps's value).
inline constexpr double kMaxContactSpeed_mps = 30.0;

// Why `c` cannot be used ("" if it can): an empty or long id, a non-finite number, a speed
// above kMaxContactSpeed_mps, a negative sigma, no extent (radius <= 0 without an outline, or
// above 10 km), an outline that is not a valid polygon, a timeout not in (0, 3600] s.
std::string invalid_contact(const msg::Contact& c);

// Its outline at its stamp: the given ring, or a 16-gon of radius_m around position_m.
geometry::Polygon contact_shape(const msg::Contact& c);
// Its outline where its velocity puts it at t_s.
geometry::Polygon contact_shape_at(const msg::Contact& c, double t_s);

// The newest report per id, forgotten past its timeout.
class ContactBook {
 public:
  // Takes a report, or refuses it: returns why (invalid_contact), "" when taken. An older
  // report of a known id does not replace a newer one.
  std::string take(const msg::Contact& c);
  // Forgets the contacts whose last report is older than their timeout at `now_s`.
  void expire(double now_s);
  const std::map<std::string, msg::Contact>& contacts() const { return by_id_; }
  bool empty() const { return by_id_.empty(); }

 private:
  std::map<std::string, msg::Contact> by_id_;
};

}  // namespace taut::components

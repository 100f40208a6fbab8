#pragma once
// Generic operations on IDL samples built on reflect.hpp: JSON and readable text, content
// validation of samples received from the network, and deterministic test samples.

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <type_traits>

#include "common/dds/reflect.hpp"
#include "common/util/json.hpp"

namespace taut::dds {

namespace detail {

class JsonVisitor {
 public:
  explicit JsonVisitor(util::JsonWriter& w) : w_(w) {}
  template <class X>
  void field(std::string_view name, X& x) {
    w_.key(name);
    value(x);
  }
  template <class X>
  void value(X& x) {
    if constexpr (std::is_same_v<X, bool>) {
      w_.value(x);
    } else if constexpr (std::is_enum_v<X>) {
      w_.value(msg::enum_name(x));
    } else if constexpr (std::is_floating_point_v<X>) {
      w_.value(static_cast<double>(x));
    } else if constexpr (std::is_integral_v<X> && std::is_signed_v<X>) {
      w_.value(static_cast<std::int64_t>(x));
    } else if constexpr (std::is_integral_v<X>) {
      w_.value(static_cast<std::uint64_t>(x));
    } else if constexpr (std::is_same_v<X, std::string>) {
      w_.value(std::string_view(x));
    } else if constexpr (IsVector<X>::value) {
      w_.begin_array();
      for (auto& e : x) value(e);
      w_.end_array();
    } else {
      w_.begin_object();
      msg::visit(*this, x);
      w_.end_object();
    }
  }

 private:
  util::JsonWriter& w_;
};

// YAML-like indented text; long arrays are abbreviated.
class TextVisitor {
 public:
  TextVisitor(std::ostringstream& out, int indent, std::size_t max_array)
      : out_(out), indent_(indent), max_array_(max_array) {}
  template <class X>
  void field(std::string_view name, X& x) {
    out_ << std::string(static_cast<std::size_t>(indent_), ' ') << name << ":";
    if constexpr (is_scalar<X>()) {
      out_ << ' ';
      scalar(x);
      out_ << '\n';
    } else if constexpr (IsVector<X>::value) {
      using E = typename X::value_type;
      if constexpr (is_scalar<E>()) {
        out_ << " [";
        const std::size_t n = std::min(x.size(), max_array_);
        for (std::size_t i = 0; i < n; ++i) {
          if (i) out_ << ", ";
          scalar(x[i]);
        }
        if (x.size() > n) out_ << ", ... (" << x.size() << " values)";
        out_ << "]\n";
      } else {
        out_ << (x.empty() ? " []\n" : "\n");
        for (std::size_t i = 0; i < x.size(); ++i) {
          if (i == max_array_) {
            out_ << std::string(static_cast<std::size_t>(indent_ + 2), ' ') << "... (" << x.size()
                 << " entries)\n";
            break;
          }
          out_ << std::string(static_cast<std::size_t>(indent_ + 2), ' ') << "- [" << i << "]\n";
          TextVisitor inner(out_, indent_ + 4, max_array_);
          msg::visit(inner, x[i]);
        }
      }
    } else {
      out_ << '\n';
      TextVisitor inner(out_, indent_ + 2, max_array_);
      msg::visit(inner, x);
    }
  }

 private:
  template <class X>
  static constexpr bool is_scalar() {
    return std::is_arithmetic_v<X> || std::is_enum_v<X> || std::is_same_v<X, std::string>;
  }
  template <class X>
  void scalar(const X& x) {
    if constexpr (std::is_same_v<X, bool>) {
      out_ << (x ? "true" : "false");
    } else if constexpr (std::is_enum_v<X>) {
      out_ << msg::enum_name(x);
    } else if constexpr (std::is_same_v<X, std::string>) {
      out_ << '"' << util::json_escape(x) << '"';
    } else if constexpr (std::is_same_v<X, std::uint8_t> || std::is_same_v<X, char>) {
      out_ << static_cast<unsigned>(x);
    } else if constexpr (std::is_floating_point_v<X>) {
      out_ << util::format_double(static_cast<double>(x));
    } else {
      out_ << x;
    }
  }
  std::ostringstream& out_;
  int indent_;
  std::size_t max_array_;
};

// Finds the first non-finite floating-point field, the first beyond the bound of its unit, or
// an out-of-range enumerator. The unit is in the field's name (IDL convention): a field without
// one (a Vec2's x and y) takes its parent's, and polygon points, under no unit, the metres'.
class ContentCheck {
 public:
  template <class X>
  void field(std::string_view name, X& x) {
    if (!problem.empty()) return;
    const std::size_t mark = path_.size();
    const double outer = bound_;
    if (const double b = unit_bound(name); b > 0) bound_ = b;
    if (!path_.empty()) path_ += '.';
    path_ += name;
    check(x);
    path_.resize(mark);
    bound_ = outer;
  }
  std::string problem;

  // The largest magnitude a value of the unit its name ends in may have; 0: no unit.
  static constexpr double unit_bound(std::string_view name) {
    auto ends = [&](std::string_view u) { return name.size() > u.size() && name.ends_with(u); };
    if (ends("_m")) return kMaxMetres;  // the scenario bound (scenario::kBound_m)
    if (ends("_mps")) return 1e4;       // speeds, sound speed included
    if (ends("_radps")) return 100;     // turn rates
    if (ends("_rad")) return 1e3;       // angles, unwrapped ones included
    if (ends("_s")) return 1e12;        // stamps and durations
    if (ends("_n")) return 1e6;         // forces
    return 0;
  }
  static constexpr double kMaxMetres = 1e6;

 private:
  double bound_ = kMaxMetres;
  template <class X>
  void check(X& x) {
    if constexpr (std::is_floating_point_v<X>) {
      if (!std::isfinite(x)) {
        problem = path_ + " is not finite";
      } else if (std::abs(static_cast<double>(x)) > bound_) {
        problem = path_ + " is " + util::format_double(static_cast<double>(x)) + ", beyond " +
                  util::format_double(bound_) + " in magnitude";
      }
    } else if constexpr (std::is_enum_v<X>) {
      if (static_cast<std::size_t>(x) >= msg::enum_names(x).size()) {
        problem = path_ + " has no enumerator " + std::to_string(static_cast<std::uint64_t>(x));
      }
    } else if constexpr (std::is_arithmetic_v<X> || std::is_same_v<X, std::string>) {
    } else if constexpr (IsVector<X>::value) {
      using E = typename X::value_type;
      if constexpr (std::is_integral_v<E> || std::is_same_v<E, std::string>) {
        // Nothing to check, and sonar intensities are 10^5 of them.
      } else if constexpr (std::is_floating_point_v<E>) {
        for (std::size_t i = 0; i < x.size(); ++i) {
          if (!std::isfinite(x[i]) || std::abs(static_cast<double>(x[i])) > bound_) {
            problem =
                path_ + "[" + std::to_string(i) + "] is " +
                (std::isfinite(x[i]) ? "beyond " + util::format_double(bound_) + " in magnitude"
                                     : std::string("not finite"));
            return;
          }
        }
      } else {
        for (std::size_t i = 0; i < x.size() && problem.empty(); ++i) {
          const std::size_t mark = path_.size();
          path_ += '[';
          path_ += std::to_string(i);
          path_ += ']';
          check(x[i]);
          path_.resize(mark);
        }
      }
    } else {
      msg::visit(*this, x);
    }
  }
  std::string path_;
};

// Gives every field a distinct value derived from a seed (vectors get 1 to 3 entries).
class Filler {
 public:
  explicit Filler(std::uint64_t seed) : n_(seed) {}
  template <class X>
  void field(std::string_view /*name*/, X& x) {
    fill(x);
  }

 private:
  template <class X>
  void fill(X& x) {
    ++n_;
    if constexpr (std::is_same_v<X, bool>) {
      x = (n_ % 2) == 1;
    } else if constexpr (std::is_enum_v<X>) {
      x = static_cast<X>(n_ % msg::enum_names(x).size());
    } else if constexpr (std::is_floating_point_v<X>) {
      x = static_cast<X>(static_cast<double>(n_) * 0.25 - 3.0);
    } else if constexpr (std::is_integral_v<X>) {
      x = static_cast<X>(n_ % 250 + 1);
    } else if constexpr (std::is_same_v<X, std::string>) {
      x = "s" + std::to_string(n_);
    } else if constexpr (IsVector<X>::value) {
      x.resize(1 + n_ % 3);
      for (auto& e : x) fill(e);
    } else {
      msg::visit(*this, x);
    }
  }
  std::uint64_t n_;
};

}  // namespace detail

template <class T>
std::string to_json(T sample) {
  util::JsonWriter w;
  detail::JsonVisitor v(w);
  v.value(sample);
  return w.str();
}

template <class T>
std::string to_text(T sample, std::size_t max_array = 16) {
  std::ostringstream out;
  detail::TextVisitor v(out, 0, max_array);
  msg::visit(v, sample);
  return out.str();
}

// Type-specific consistency checks beyond finiteness.
inline std::string check_consistency(const msg::SonarImage& s) {
  const std::uint64_t cells = static_cast<std::uint64_t>(s.beam_count()) * s.bin_count();
  if (s.intensity().size() != cells) {
    return "intensity has " + std::to_string(s.intensity().size()) +
           " cells, expected beam_count x bin_count = " + std::to_string(cells);
  }
  if (s.beam_angles_rad().size() != s.beam_count()) {
    return "beam_angles_rad has " + std::to_string(s.beam_angles_rad().size()) +
           " entries, expected beam_count = " + std::to_string(s.beam_count());
  }
  if (s.beam_count() == 0 || s.bin_count() == 0)
    return "an empty image (beam_count or bin_count is 0)";
  for (std::size_t i = 1; i < s.beam_angles_rad().size(); ++i) {
    if (!(s.beam_angles_rad()[i] > s.beam_angles_rad()[i - 1])) {
      return "beam_angles_rad must increase from port to starboard (entry " + std::to_string(i) +
             ")";
    }
  }
  if (!(s.range_resolution_m() > 0.0) || !(s.range_max_m() > s.range_min_m())) {
    return "range_resolution_m must be > 0 and range_max_m > range_min_m";
  }
  return {};
}
// What a mission may ask for: the ranges of a mission file (scenario::MissionParams).
inline std::string check_consistency(const msg::MissionGoal& g) {
  if (!(g.desired_speed_mps() >= 0.1 && g.desired_speed_mps() <= 2.5))
    return "desired_speed_mps " + util::format_double(g.desired_speed_mps()) +
           " is outside 0.1 to 2.5 m/s";
  if (!(g.clearance_m() >= 0 && g.clearance_m() <= 500))
    return "clearance_m " + util::format_double(g.clearance_m()) + " is outside 0 to 500 m";
  if (!(g.goal_tolerance_m() >= 0.1 && g.goal_tolerance_m() <= 1000))
    return "goal_tolerance_m " + util::format_double(g.goal_tolerance_m()) +
           " is outside 0.1 to 1000 m";
  if (!(g.current_speed_mps() >= 0 && g.current_speed_mps() <= 5))
    return "current_speed_mps " + util::format_double(g.current_speed_mps()) +
           " is outside 0 to 5 m/s";
  if (g.has_datum() &&
      !(std::abs(g.datum_latitude_deg()) <= 90 && std::abs(g.datum_longitude_deg()) <= 180))
    return "datum " + util::format_double(g.datum_latitude_deg()) + ", " +
           util::format_double(g.datum_longitude_deg()) +
           " is not a latitude within 90 deg and a longitude within 180 deg";
  return {};
}

template <class T>
std::string check_consistency(const T&) {
  return {};
}

// Why a received sample must be rejected, or empty when it is acceptable.
template <class T>
std::string validate_sample(const T& sample) {
  detail::ContentCheck check;
  msg::visit(check, const_cast<T&>(sample));  // visit is read-only here
  if (!check.problem.empty()) return check.problem;
  return check_consistency(sample);
}

inline void make_consistent(msg::SonarImage& s) {
  s.beam_count(static_cast<std::uint32_t>(s.beam_angles_rad().size()));
  s.intensity().resize(static_cast<std::size_t>(s.beam_count()) * s.bin_count(), 7);
}
inline void make_consistent(msg::MissionGoal& g) {  // within check_consistency's ranges
  g.desired_speed_mps(0.1 + std::fmod(std::abs(g.desired_speed_mps()), 2.4));
  g.clearance_m(std::fmod(std::abs(g.clearance_m()), 500.0));
  g.goal_tolerance_m(0.1 + std::fmod(std::abs(g.goal_tolerance_m()), 999.0));
  g.current_speed_mps(std::fmod(std::abs(g.current_speed_mps()), 5.0));
  g.datum_latitude_deg(std::fmod(g.datum_latitude_deg(), 90.0));
  g.datum_longitude_deg(std::fmod(g.datum_longitude_deg(), 180.0));
}
template <class T>
void make_consistent(T&) {}

// A valid sample with every field set to a distinct value, for exchange tests.
template <class T>
T filled_sample(std::uint64_t seed) {
  T s;
  detail::Filler f(seed);
  msg::visit(f, s);
  make_consistent(s);
  return s;
}

}  // namespace taut::dds

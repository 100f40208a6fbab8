#pragma once
// The obstacle modeller's parameters (the modeller component's `modeller:` section), one
// struct for every part of the modeller (modeller.hpp).

#include <string>

#include "common/geometry/geometry.hpp"
#include "common/mapping/tracker.hpp"

namespace taut::mapping {

enum class Detector { kThreshold, kCfar };

struct ModellerParams {
  Detector detector = Detector::kCfar;
  double threshold = 50.0;     // amplitude for "threshold"
  double cfar_scale = 5.0;     // detection when amplitude > scale x training mean
  int cfar_training_bins = 8;  // each side
  int cfar_guard_bins = 2;     // each side
  double cell_m = 0.5;         // evidence grid resolution
  // The sensor model: a frame's detection in a cell adds log(P_d / P_fa) to its log-odds
  // (at most 1), a beam that saw through it adds log((1 - P_d) / (1 - P_fa)); P_fa is the
  // detector's false-alarm rate over the cell's range bins and beams.
  double detection_probability = 0.5;   // P_d: an obstacle in a cell is detected in a frame
  double false_alarm_floor = 1e-4;      // least P_fa per range bin (false returns, clutter)
  double confirm_log_odds = 2.5;        // an obstacle from this log-odds up (3 clean hits)...
  double release_log_odds = 0.5;        // ...until it falls below this
  double evidence_half_life_s = 600.0;  // log-odds decay toward "unknown"
  double age_out_s = 4.0;               // unconfirmed cells not hit for this long go
  double position_sigma_m = 0.0;        // the navigation's stated 1-sigma position error
  double bridge_m = 3.0;                // nearest echoes of neighbouring beams: one surface
  int link_cells = 2;                   // cells this close (Chebyshev) belong to one obstacle
  double simplify_m = 0.4;              // outline simplification tolerance
  int max_vertices = 48;                // per obstacle outline
  double clearance_m = geometry::kDefaultClearanceM;  // d_c
  int points_per_circle = 16;                         // round joins of the growth
  double known_area_simplify_m = 1.0;
  double known_area_min_move_m = 1.0;    // add a footprint after this much motion...
  double known_area_min_turn_deg = 3.0;  // ...or this much turn
  // The tracker (tracker.hpp) on. Off by default: on 24 random fields of standing obstacles
  // it called 3 of them moving (0.3-0.6 m/s along the vehicle's way), and one mission came
  // within 7.1 m with 9 m required (docs/moving-obstacles.md, "Tracks").
  bool track_moving = false;
  TrackerParams tracking;

  template <class V>
  void describe(V& v) {
    v.choice("detector", detector, {{"threshold", Detector::kThreshold}, {"cfar", Detector::kCfar}},
             "threshold: amplitude above `threshold`; cfar: cell-averaging CFAR along each beam");
    v.number("threshold", threshold, 1.0, 255.0, "detection amplitude [0..255]");
    v.number("cfar_scale", cfar_scale, 1.0, 100.0, "CFAR: amplitude over training mean");
    v.integer("cfar_training_bins", cfar_training_bins, 1, 64, "CFAR training bins each side");
    v.integer("cfar_guard_bins", cfar_guard_bins, 0, 16, "CFAR guard bins each side");
    v.number("cell_m", cell_m, 0.1, 5.0, "evidence grid cell size [m]");
    v.number("detection_probability", detection_probability, 0.01, 0.99,
             "P_d: probability that an obstacle in a cell is detected in a frame");
    v.number("false_alarm_floor", false_alarm_floor, 1e-9, 0.5,
             "least false-alarm probability per range bin the sensor model assumes (false "
             "returns, clutter)");
    v.number("confirm_log_odds", confirm_log_odds, 0.1, 50.0,
             "a cell is an obstacle from this log-odds up (a clean hit adds at most 1)");
    v.number("release_log_odds", release_log_odds, 0.0, 50.0,
             "an obstacle cell is cleared when its log-odds falls below this");
    v.number("evidence_half_life_s", evidence_half_life_s, 1.0, 1e6,
             "half-life of a cell's evidence: cells not seen again fade [s]");
    v.number("age_out_s", age_out_s, 0.1, 600.0, "unconfirmed cells not hit for this long go [s]");
    v.number("position_sigma_m", position_sigma_m, 0.0, 10.0,
             "the navigation's stated 1-sigma position error per axis: a hit is spread over "
             "the cells it could be in, and a cell is seen through only clear of it [m]");
    v.number("bridge_m", bridge_m, 0.0, 20.0,
             "the nearest echoes of neighbouring beams this close are one surface: the cells "
             "between them are hit too (0: off) [m]");
    v.integer("link_cells", link_cells, 1, 10, "cells this close belong to one obstacle");
    v.number("simplify_m", simplify_m, 0.0, 5.0, "outline simplification tolerance [m]");
    v.integer("max_vertices", max_vertices, 4, 1000, "vertex bound per obstacle outline");
    v.number("clearance_m", clearance_m, 0.0, 500.0,
             "d_c, growth into C-obstacles, until a MissionGoal brings the mission's [m]");
    v.integer("points_per_circle", points_per_circle, 8, 128, "vertices per circle of the growth");
    v.number("known_area_simplify_m", known_area_simplify_m, 0.0, 20.0,
             "known-area simplification tolerance [m]");
    v.number("known_area_min_move_m", known_area_min_move_m, 0.0, 50.0,
             "add a footprint to the known area after this much motion [m]");
    v.number("known_area_min_turn_deg", known_area_min_turn_deg, 0.0, 90.0,
             "... or this much turn [deg]");
    v.flag("track_moving", track_moving,
           "track what the sonar sees move: its echoes leave the evidence, and it goes to the "
           "planner with its velocity (tracking; off: it can take a standing obstacle for a "
           "moving one, docs/moving-obstacles.md)");
    v.section("tracking", tracking, "tracks of moving obstacles (docs/moving-obstacles.md)");
  }
};

}  // namespace taut::mapping

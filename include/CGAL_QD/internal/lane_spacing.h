// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_LANE_SPACING_H
#define CGAL_QD_INTERNAL_LANE_SPACING_H

// Where the lanes of a cell go along one guide (a transversal, or a leaf for vertical
// lanes): every `step` of guide length (the paper's epsilon mode), or, in guaranteed
// mode, each next lane as far along the guide as its gap to the previous one allows.

#include <CGAL_QD/internal/lanes.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace CGAL_QD {
namespace internal {

struct Lane_spacing_rule {
  double delta = 0;       ///< tool radius
  double clearance = 0;   ///< distance kept from the boundary
  double target = 0;      ///< largest gap between neighbouring lanes: 2 delta (1 - margin)
  double side_target = 0; ///< largest gap to a critical side of the cell: delta (1 - margin)
  double step = 0;        ///< > 0: lanes every `step` of guide length instead
  /// The path sweeps every clearance curve once (perimeter pass), so the first and last
  /// lanes may keep farther from the boundary; false: they run along the clearance.
  bool perimeter_pass = true;
  /// Find each next lane by regula falsi (planar domains; about three traced leaves per
  /// lane) or by galloping and bisection to 0.02 delta (curved surfaces: the lanes
  /// regula falsi chose on the shark left one point 1.01 delta from the path).
  bool regula_falsi = true;
  std::size_t max_lanes = 200000;
};

/// An interval of Re xi (relative to the guide): spacing within one sub-strip.
struct Lane_window {
  double lo = -1e300, hi = 1e300;
  bool contains(double r) const { return r >= lo && r <= hi; }
};

class Lane_spacer {
public:
  /// `dist` and `free_face` (per face of the decomposed mesh, -1 inside an island) tell
  /// which points of a lane keep the clearance: only those need the neighbouring lanes.
  Lane_spacer(const Lane_builder& builder, const Lane_spacing_rule& rule, const Boundary_distance& dist,
              const std::vector<int>& free_face, std::vector<std::string>& warnings)
      : builder_(builder), rule_(rule), dist_(dist), free_face_(free_face), warnings_(warnings) {}

  /// The same spacer with its warnings sent to `sink` (the safety net's guides: the
  /// net keeps only the lanes that reach a missed point, and checks again after them).
  Lane_spacer reporting_to(std::vector<std::string>& sink) const {
    return Lane_spacer(builder_, rule_, dist_, free_face_, sink);
  }

  /// Lanes of `cell` across the guide T, in order along it, appended to `raw`.
  /// `vertical`: the lanes are gradient lines of h through the guide (T is then a
  /// leaf) instead of leaves through it (T a transversal). With a `window` only the
  /// lanes' points whose Re xi lies in it count for the gaps (each lane then carries
  /// its `abscissa`).
  void space(int cell, const Transversal& T, std::vector<Lane>& raw, bool vertical = false,
             const Lane_window* window = nullptr) const {
    if (T.points.size() < 2) return; // (a guide that could not be traced: no lanes across it)
    const Guide g{cell, T, vertical, window};
    if (rule_.step > 0) {
      for (double s = 0.5 * rule_.step; s < T.length() && raw.size() < rule_.max_lanes; s += rule_.step)
        raw.push_back(lane_at(g, s));
      return;
    }
    space_guaranteed(g, raw);
  }

private:
  static bool keeps_clearance(const Lane& lane) {
    return lane.clear.empty() ? !lane.points.empty() : std::find(lane.clear.begin(), lane.clear.end(), 1) != lane.clear.end();
  }

  struct Guide {
    int cell;
    const Transversal& T;
    bool vertical;
    const Lane_window* window;
  };

  // The lane through the guide at arc length s, with the points that keep the
  // clearance marked. Leaves near a boundary side run inside the clearance for long
  // stretches, where they may follow the boundary round a corner or not: compared
  // whole, two neighbouring leaves there were farther apart than any spacing allows.
  Lane lane_at(const Guide& g, double s) const {
    const double Lt = g.T.length();
    const Surface_point sp = g.T.at(std::clamp(s, 1e-9 * Lt, Lt * (1 - 1e-9)));
    Lane lane = g.vertical ? as_lane(builder_.transversal_through(g.cell, sp.face, sp.p)) : builder_.leaf_through(sp);
    // Planar domains only, like the perimeter band of the safety net: on curved surfaces
    // the distance is chordal (on blade.off, a coarse annulus, the lanes so spaced led
    // to a turn that cut inside the clearance).
    if (rule_.perimeter_pass && !dist_.empty() && rule_.clearance > 0) {
      lane.clear.resize(lane.points.size());
      for (std::size_t i = 0; i < lane.points.size(); ++i)
        lane.clear[i] = lane.faces[i] >= 0 && free_face_[lane.faces[i]] >= 0 &&
                        dist_.at_least(lane.points[i], free_face_[lane.faces[i]], rule_.clearance);
      if (!g.vertical) mark_boundary_sides(lane, sp);
    }
    if (g.window && !g.vertical) {
      lane.abscissa = builder_.abscissa(lane, sp.p);
      if (!lane.abscissa.empty()) { // (otherwise every point counts: safe, if dense)
        lane.clear.resize(lane.points.size(), 1);
        for (std::size_t i = 0; i < lane.points.size(); ++i)
          lane.clear[i] = lane.clear[i] && g.window->contains(lane.abscissa[i]);
      }
    }
    return lane;
  }

  // Where the perimeter pass is a lane point's neighbour across the lanes, the point
  // needs no lane on that side: the point at delta (1 - m) from it along the normal
  // (grad Im xi) lies in the band that the perimeter pass sweeps (within
  // c + 0.9 delta (1 - m) of the boundary, the safety net's band), so the disks of the
  // lane and of the pass overlap there. Without this, a field whose sides cross the
  // leaves at a slant got a last lane all along the side, inside that band (the far
  // side's leaf is a stub where the guide ends, which no lane comes near).
  void mark_boundary_sides(Lane& lane, const Surface_point& sp) const {
    const double reach = 0.5 * rule_.target, band = rule_.clearance + 0.9 * reach;
    if (!(band + reach < dist_.reach())) return;
    lane.level = builder_.level_at(sp.face, sp.p);
    lane.boundary_side.assign(lane.points.size(), 0);
    bool any = false;
    for (std::size_t i = 0; i < lane.points.size(); ++i) {
      if (!lane.clear[i] || dist_.above(lane.points[i], free_face_[lane.faces[i]], band + reach)) continue;
      const Vec3 g = builder_.level_gradient(lane.faces[i]);
      if (!(g.norm() > 0)) continue;
      const Vec3 n = reach * g / g.norm();
      signed char side = 0;
      if (dist_(lane.points[i] + n) <= band) side |= 1;
      if (dist_(lane.points[i] - n) <= band) side |= 2;
      lane.boundary_side[i] = side;
      any = any || side != 0;
    }
    if (!any) lane.boundary_side.clear();
  }

  // A side that is a critical leaf is covered from the neighbouring cell too: the first
  // lane comes within delta (1 - m) of it. A side on the boundary is swept by the
  // perimeter pass, whose disk reaches c + delta from it: the first lane need only come
  // within c + 2 delta (1 - m) of it for the band between them to be covered.
  void space_guaranteed(const Guide& g, std::vector<Lane>& raw) const {
    const Transversal& T = g.T;
    const double Lt = T.length(), cap = 2 * rule_.target;
    const double boundary_target = rule_.perimeter_pass ? rule_.clearance + rule_.target : rule_.clearance * 1.01;
    const double start_target = T.zero_at_start < 0 ? boundary_target : rule_.side_target;
    const double end_target = T.zero_at_end < 0 ? boundary_target : rule_.side_target;
    // Without a perimeter pass a boundary side's leaf is traced a little inside: the
    // leaf through the boundary itself runs along it, may leave the mesh early, and
    // then every lane is too far from it (the terrain with its lakes filled, a disk;
    // three_peaks.off: "lane spacing could not be kept" at both ends).
    const double inset = rule_.perimeter_pass ? 0.0 : std::min(0.02 * rule_.delta, 0.01 * Lt);
    const Lane side = lane_at(g, T.zero_at_start < 0 ? inset : 0.0);
    const Lane far_side = T.closed ? Lane{} : lane_at(g, T.zero_at_end < 0 ? Lt - inset : Lt);
    const Lane_distance far_distance(far_side, cap);
    Lane prev = side;
    Lane_distance prev_distance(prev, cap);
    double s = 0, ds = rule_.delta, prev_target = T.closed ? rule_.target : start_target;
    bool left_first = false;
    std::optional<Lane_distance> first_distance; // closed guides: the first lane's, to tell when we are round
    for (std::size_t guard = 0; guard < rule_.max_lanes; ++guard) {
      Lane lane;
      Lane_distance lane_distance;
      const double next = next_lane(g, s, ds, prev, prev_distance, prev_target, lane, lane_distance);
      ds = std::max(next - s, 0.05 * rule_.delta);
      s = next;
      raw.push_back(std::move(lane));
      prev = raw.back();
      prev_distance = std::move(lane_distance);
      prev_target = rule_.target;
      if (s >= Lt) break;
      if (T.closed) {
        // once round: the lanes have moved away from the first one and come back to it
        if (!first_distance) first_distance.emplace(raw.front(), 4 * rule_.target);
        const double gap = std::max(first_distance->farthest(prev), Lane_distance(prev, 4 * rule_.target).farthest(raw.front()));
        if (gap > 2 * rule_.target) left_first = true;
        if (left_first && gap <= rule_.target) break;
      } else if (keeps_clearance(prev) && lane_gap(prev, prev_distance, far_side, far_distance) <= end_target) {
        break; // (a lane all inside the clearance says nothing of the band beyond it)
      }
    }
  }

  // The farthest s' > s whose lane is within `target` of the previous lane, found by
  // regula falsi on the gap (nearly linear in s' - s): about three traced leaves per
  // lane where bisection to 0.02 delta took eight to ten. A lane whose gap is within
  // 1.5 % of the target is taken at once.
  double next_lane(const Guide& g, double s, double ds, const Lane& prev, const Lane_distance& prev_distance,
                   double target, Lane& out, Lane_distance& out_distance) const {
    const double Lt = g.T.length(), cap = 2 * rule_.target;
    double ok = s, ok_gap = 0, bad = -1, bad_gap = 0, trial = s + ds;
    bool found = false;
    for (int it = 0; it < 40; ++it) {
      trial = std::min(trial, Lt);
      Lane cand = lane_at(g, trial);
      Lane_distance cand_distance(cand, cap);
      const double gap = cand.points.empty() ? 1e300 : lane_gap(cand, cand_distance, prev, prev_distance);
      if (gap <= target) {
        ok = trial;
        ok_gap = gap;
        out = std::move(cand);
        out_distance = std::move(cand_distance);
        found = true;
        if (trial >= Lt || (rule_.regula_falsi && gap >= 0.985 * target)) break;
      } else {
        bad = trial;
        bad_gap = std::min(gap, cap);
      }
      if (bad >= 0 && bad - ok < 0.02 * rule_.delta) break;
      const double aim = 0.995 * target;
      if (!rule_.regula_falsi) {
        trial = bad < 0 ? ok + 1.6 * (ok - s + 1e-12) : 0.5 * (ok + bad);
      } else if (bad < 0) {
        // extrapolate from (s, 0) and the last good lane, at most tripling the step
        const double slope = ok > s && ok_gap > 0 ? ok_gap / (ok - s) : 0;
        trial = slope > 0 ? s + aim / slope : ok + 1.6 * (ok - s + 1e-12);
        trial = std::clamp(trial, ok + 0.02 * rule_.delta, ok + 3 * (ok - s) + rule_.delta);
      } else {
        // interpolate between the good and the bad lane, keeping away from both ends
        const double w = bad_gap > ok_gap ? (aim - ok_gap) / (bad_gap - ok_gap) : 0.5;
        trial = ok + std::clamp(w, 0.1, 0.9) * (bad - ok);
      }
    }
    if (!found) { // even a tiny step fails: take a small one and move on
      ok = std::min(Lt, s + 0.25 * rule_.delta);
      out = lane_at(g, ok);
      out_distance = Lane_distance(out, cap);
      warnings_.push_back("cell " + std::to_string(g.cell) + ": lane spacing could not be kept at s = " +
                          std::to_string(s) + " along the transversal (the leaves change abruptly there, as "
                          "where one touches the boundary); the next lane is a quarter radius on, and the "
                          "safety net adds lanes where the jump leaves points uncovered");
    }
    return ok;
  }

  const Lane_builder& builder_;
  Lane_spacing_rule rule_;
  const Boundary_distance& dist_;
  const std::vector<int>& free_face_;
  std::vector<std::string>& warnings_;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_LANE_SPACING_H

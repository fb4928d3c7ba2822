// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_COVERAGE_SAFETY_NET_H
#define CGAL_QD_INTERNAL_COVERAGE_SAFETY_NET_H

// The coverage safety net of a cell: one gradient line may not cross the whole cell
// (it can run into the boundary before reaching the far side), so the parts of the
// cell that its lanes miss get lanes of their own, from a guide through their
// farthest point.

#include <CGAL_QD/internal/lane_spacing.h>
#include <CGAL_QD/point_coverage.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// What counts as missed by a cell's lanes.
struct Miss_rule {
  double miss_distance = 0;  ///< a piece centroid farther than this from every lane is missed
  double reach_distance = 0; ///< an extra lane is kept if it comes this near a missed point
  double perimeter_band = 0; ///< points this near the boundary are the perimeter pass's
  double grid_cell = 0;      ///< cell size of the distance grid (about the lane gap)
};

/// The points of `cell` its lanes must cover: the centroids and the corners of its
/// pieces outside the islands and beyond the band left to the perimeter pass, each
/// with its face. The corners matter: the point check of the output takes the mesh
/// vertices as well as the centroids, and a lane thinned against the centroids alone
/// left slivers between them (robustness seeds 0 and 176: a vertex 1.013 and 1.018
/// delta from the path). Each corner is taken a thousandth of the way to the
/// centroid: inside the piece, so that the leaf through it starts inside a face.
inline std::vector<std::pair<int, Vec3>> points_lanes_must_cover(const Cell_decomposition& D, int cell,
                                                                 const Boundary_distance& dist,
                                                                 const std::vector<int>& free_face,
                                                                 const Miss_rule& rule) {
  std::vector<std::pair<int, Vec3>> out;
  auto consider = [&](int face, const Vec3& p) {
    if (free_face[face] >= 0 && dist(p) > rule.perimeter_band) out.push_back({face, p});
  };
  for (int pi : D.cells[cell].pieces) {
    const Face_piece& piece = D.pieces[pi];
    const Vec3 c = piece.centroid();
    consider(piece.face, c);
    for (const Vec3& q : piece.polygon) consider(piece.face, q + 1e-3 * (c - q));
  }
  return out;
}

/// The points of `must_cover` that a cell's lanes miss, farthest first, with their
/// distance to the lanes (capped at the rule's grid cell, about a lane gap), kept up
/// to date as lanes are added: the missed points only shrink, so each round of the
/// safety net measures them against its new lanes alone (rebuilding the grid of every
/// lane and rescanning every point each round made the net most of the plan on a
/// square-kilometre field).
class Missed_points {
public:
  Missed_points(const std::vector<std::pair<int, Vec3>>& must_cover, const Miss_rule& rule,
                const std::array<double, 6>& box)
      : must_cover_(must_cover), rule_(rule), box_(box) {
    all_.resize(must_cover.size());
    for (std::size_t i = 0; i < all_.size(); ++i) all_[i] = {rule.grid_cell, i};
    std::sort(all_.rbegin(), all_.rend());
  }

  /// Takes the lanes `lanes[from ...]` into account.
  void add_lanes(const std::vector<Lane>& lanes, std::size_t from = 0) {
    std::vector<Seg3d> segs;
    for (std::size_t k = from; k < lanes.size(); ++k) append_polyline_segments(segs, lanes[k].points);
    if (segs.empty()) return;
    // Most points are covered: a grid as fine as the miss distance answers "is a lane
    // that near" from a few candidates, and stops at the first; the distances of the
    // missed points come from a coarser grid that reaches farther.
    const Segment_grid near(segs, rule_.miss_distance, rule_.miss_distance, box_);
    const double miss2 = rule_.miss_distance * rule_.miss_distance;
    std::vector<std::pair<double, std::size_t>> missed;
    for (const auto& [d, i] : all_) {
      const Vec3& p = must_cover_[i].second;
      const Vec3d q = {p.x(), p.y(), p.z()};
      bool covered = false;
      near.for_each_candidate(q, [&](std::uint32_t id) { covered = covered || sq_dist_point_segment(q, segs[id]) <= miss2; });
      if (!covered) missed.push_back({d, i});
    }
    if (!missed.empty()) {
      const Segment_distance to_lanes(std::move(segs), rule_.grid_cell, box_);
      for (auto& [d, i] : missed) d = std::min(d, to_lanes(must_cover_[i].second));
    }
    std::sort(missed.rbegin(), missed.rend());
    all_ = std::move(missed);
  }

  /// (distance to the lanes, index into `must_cover`), farthest first
  const std::vector<std::pair<double, std::size_t>>& farthest_first() const { return all_; }
  bool empty() const { return all_.empty(); }

private:
  const std::vector<std::pair<int, Vec3>>& must_cover_;
  Miss_rule rule_;
  std::array<double, 6> box_;
  std::vector<std::pair<double, std::size_t>> all_;
};

/// The part of the guide `T` from arc length s0 to s1, as a guide of its own; its ends
/// are the guide's where they are the guide's, else critical sides (lanes start and
/// end within a side target of them: the window's ends are inside the cell).
inline Transversal sub_transversal(const Transversal& T, double s0, double s1) {
  Transversal out;
  const std::size_t n = T.points.size();
  if (n < 2 || T.faces.size() + 1 != n || !(s1 > s0)) return out;
  auto segment_of = [&](double t) {
    const std::size_t i = std::size_t(std::upper_bound(T.s.begin(), T.s.end(), t) - T.s.begin());
    return std::min(std::max<std::size_t>(i, 1), n - 1) - 1;
  };
  auto point_at = [&](std::size_t i, double t) {
    const double w = T.s[i + 1] > T.s[i] ? std::clamp((t - T.s[i]) / (T.s[i + 1] - T.s[i]), 0.0, 1.0) : 0.0;
    return Vec3((1 - w) * T.points[i] + w * T.points[i + 1]);
  };
  const std::size_t i0 = segment_of(s0), i1 = segment_of(s1);
  out.points.push_back(point_at(i0, s0));
  out.s.push_back(0);
  for (std::size_t k = i0 + 1; k <= i1; ++k) {
    out.faces.push_back(T.faces[k - 1]);
    out.points.push_back(T.points[k]);
    out.s.push_back(std::max(out.s.back(), T.s[k] - s0));
  }
  out.faces.push_back(T.faces[i1]);
  out.points.push_back(point_at(i1, s1));
  out.s.push_back(std::max(out.s.back(), s1 - s0));
  out.zero_at_start = s0 <= 0 ? T.zero_at_start : 0;
  out.zero_at_end = s1 >= T.length() ? T.zero_at_end : 0;
  return out;
}

/// Where along the guide `T` (a transversal) the lanes can reach the missed points:
/// the runs of its segments whose levels (Im xi, in the segment's face) come within
/// `pad` x `gradient_bound` of a missed point's level, as arc-length intervals (a
/// leaf that differs from a point in level by more is farther than `pad` from it).
/// Across a cut of the coordinates the levels of the two sheets differ, so a point
/// may be reached from a part of the guide the windows leave out; it is then the
/// farthest missed point of a later round, whose guide passes through it. Empty when
/// the windows would not spare much of the guide: then it is spaced whole.
inline std::vector<std::pair<double, double>> guide_windows(const Lane_builder& builder, const Transversal& T,
                                                            const std::vector<std::pair<int, Vec3>>& must_cover,
                                                            const std::vector<std::pair<double, std::size_t>>& missed,
                                                            double pad, double gradient_bound) {
  const std::size_t n = T.points.size();
  if (T.closed || n < 2 || T.faces.size() + 1 != n || T.s.size() != n || !(gradient_bound > 0)) return {};
  std::vector<double> levels;
  for (const auto& [d, i] : missed) levels.push_back(builder.level_at(must_cover[i].first, must_cover[i].second));
  std::sort(levels.begin(), levels.end());
  const double w = pad * gradient_bound;
  std::vector<std::pair<double, double>> windows;
  double covered = 0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const int f = T.faces[k];
    const double a = builder.level_at(f, T.points[k]), b = builder.level_at(f, T.points[k + 1]);
    const auto it = std::lower_bound(levels.begin(), levels.end(), std::min(a, b) - w);
    if (it == levels.end() || *it > std::max(a, b) + w) continue;
    if (!windows.empty() && windows.back().second >= T.s[k]) windows.back().second = T.s[k + 1];
    else windows.push_back({T.s[k], T.s[k + 1]});
    covered += T.s[k + 1] - T.s[k];
  }
  if (covered > 0.5 * T.length()) return {};
  return windows;
}

/// Adds to `raw` lanes for the points of `must_cover` that its lanes miss, a guide at a
/// time through the farthest missed point (a transversal, or a leaf for vertical
/// lanes), keeping the lanes that reach a missed point; at most `max_rounds` guides.
/// Returns the number of guides used; warns when a missed part gets no lane.
inline int add_lanes_for_missed_parts(int cell, const std::vector<std::pair<int, Vec3>>& must_cover,
                                      const Lane_builder& builder, const Lane_spacer& spacer, bool vertical,
                                      const Miss_rule& rule, const std::array<double, 6>& box, std::vector<Lane>& raw,
                                      std::vector<std::string>& warnings, int max_rounds = 64) {
  // (64: sample_2.dat, one disk cell among eleven islands, needed 22 guides)
  std::vector<std::string> guide_warnings; // (spacing jumps along a guide: the net checks its lanes itself)
  const Lane_spacer guide_spacer = spacer.reporting_to(guide_warnings);
  // (the guide windows: a lane within the reach of a missed point, and two lane gaps
  // more, differs from it in level by at most this distance times the steepest level
  // gradient among the cell's points)
  const double window_pad = rule.reach_distance + rule.grid_cell; // (grid_cell: two lane gaps)
  double gradient_bound = 0;
  for (const auto& [face, q] : must_cover) gradient_bound = std::max(gradient_bound, builder.level_gradient(face).norm());
  Missed_points missed_points(must_cover, rule, box);
  missed_points.add_lanes(raw);
  int rounds = 0;
  std::size_t counted = raw.size(); // the lanes the missed points know of
  for (; rounds < max_rounds; ++rounds) {
    missed_points.add_lanes(raw, counted);
    counted = raw.size();
    const auto& far = missed_points.farthest_first();
    if (far.empty()) break;
    const auto& [face, p] = must_cover[far.front().second];
    const Transversal T2 = vertical ? as_guide(builder.arrays(), builder.leaf_through({face, p}))
                                    : builder.transversal_through(cell, face, p);
    std::vector<Lane> extra;
    // Across the whole cell the guide needs as many lanes as the cell; only those near
    // the missed points' levels are kept, so only those parts of it are spaced.
    const auto windows = vertical ? std::vector<std::pair<double, double>>()
                                  : guide_windows(builder, T2, must_cover, far, window_pad, gradient_bound);
    if (windows.empty()) guide_spacer.space(cell, T2, extra, vertical);
    for (const auto& [s0, s1] : windows) guide_spacer.space(cell, sub_transversal(T2, s0, s1), extra, vertical);
    // (the missed points as zero-length segments: which of them a lane point reaches)
    std::vector<Seg3d> missed;
    for (const auto& [d, i] : far) {
      const Vec3& q = must_cover[i].second;
      missed.push_back({{q.x(), q.y(), q.z()}, {q.x(), q.y(), q.z()}});
    }
    const Segment_grid near_missed(missed, rule.reach_distance, rule.reach_distance, box);
    std::size_t kept = 0;
    for (Lane& l : extra) {
      bool reaches = false;
      for (std::size_t k = 0; k < l.points.size() && !reaches; ++k) {
        const Vec3d q = {l.points[k].x(), l.points[k].y(), l.points[k].z()};
        near_missed.for_each_candidate(q, [&](std::uint32_t id) {
          reaches = reaches || sq_dist_point_segment(q, missed[id]) <= rule.reach_distance * rule.reach_distance;
        });
      }
      if (reaches) { raw.push_back(std::move(l)); ++kept; }
    }
    if (kept == 0) {
      // No lane spaced along the transversal reaches the point (a pocket between the
      // critical leaves at a zero, where the transversal is a stub: robustness seed 0
      // missed a point 1.013 delta from the path there). The lane through the point
      // itself does, unless its leaf cannot be traced.
      Lane through = vertical ? as_lane(builder.transversal_through(cell, face, p)) : builder.leaf_through({face, p});
      if (through.points.size() >= 2) {
        raw.push_back(std::move(through));
        continue;
      }
      warnings.push_back("cell " + std::to_string(cell) + ": part of the cell is farther than delta from its lanes");
      return rounds + 1;
    }
  }
  missed_points.add_lanes(raw, counted);
  if (rounds == max_rounds && !missed_points.empty())
    warnings.push_back("cell " + std::to_string(cell) + ": part of the cell is farther than delta from its lanes (" +
                       std::to_string(max_rounds) + " rounds of extra lanes did not reach it)");
  return rounds;
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_COVERAGE_SAFETY_NET_H

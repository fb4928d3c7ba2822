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

/// The points of `must_cover` that `lanes` miss, farthest first, with their distance to
/// the lanes (capped at the rule's grid cell, about a lane gap).
inline std::vector<std::pair<double, std::size_t>> uncovered_points(const std::vector<std::pair<int, Vec3>>& must_cover,
                                                                    const std::vector<Lane>& lanes, const Miss_rule& rule,
                                                                    const std::array<double, 6>& box) {
  std::vector<Seg3d> segs;
  for (const Lane& l : lanes) append_polyline_segments(segs, l.points);
  // Most points are covered: a grid as fine as the miss distance answers "is a lane
  // that near" from a few candidates, and stops at the first; the distances of the
  // missed points come from a coarser grid that reaches farther.
  const Segment_grid near(segs, rule.miss_distance, rule.miss_distance, box);
  const double miss2 = rule.miss_distance * rule.miss_distance;
  std::vector<std::size_t> missed;
  for (std::size_t i = 0; i < must_cover.size(); ++i) {
    const Vec3& p = must_cover[i].second;
    const Vec3d q = {p.x(), p.y(), p.z()};
    bool covered = false;
    near.for_each_candidate(q, [&](std::uint32_t id) { covered = covered || sq_dist_point_segment(q, segs[id]) <= miss2; });
    if (!covered) missed.push_back(i);
  }
  std::vector<std::pair<double, std::size_t>> far;
  if (missed.empty()) return far;
  const Segment_distance to_lanes(std::move(segs), rule.grid_cell, box);
  for (std::size_t i : missed) far.push_back({to_lanes(must_cover[i].second), i});
  std::sort(far.rbegin(), far.rend());
  return far;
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
  int rounds = 0;
  for (; rounds < max_rounds; ++rounds) {
    const auto far = uncovered_points(must_cover, raw, rule, box);
    if (far.empty()) break;
    const auto& [face, p] = must_cover[far.front().second];
    const Transversal T2 = vertical ? as_guide(builder.arrays(), builder.leaf_through({face, p}))
                                    : builder.transversal_through(cell, face, p);
    std::vector<Lane> extra;
    guide_spacer.space(cell, T2, extra, vertical);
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
  if (rounds == max_rounds && !uncovered_points(must_cover, raw, rule, box).empty())
    warnings.push_back("cell " + std::to_string(cell) + ": part of the cell is farther than delta from its lanes (" +
                       std::to_string(max_rounds) + " rounds of extra lanes did not reach it)");
  return rounds;
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_COVERAGE_SAFETY_NET_H

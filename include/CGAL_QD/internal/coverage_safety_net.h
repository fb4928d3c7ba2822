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

/// Whether the lanes must cover piece `pi`'s centroid: it is outside the islands and
/// beyond the band left to the perimeter pass.
inline bool lanes_must_cover(const Cell_decomposition& D, int pi, const Boundary_distance& dist,
                             const std::vector<int>& free_face, const Miss_rule& rule) {
  return free_face[D.pieces[pi].face] >= 0 && dist(D.pieces[pi].centroid()) > rule.perimeter_band;
}

/// The piece centroids of `cell` that `lanes` miss (outside the islands and the
/// perimeter band), farthest first, with their distance to the lanes.
inline std::vector<std::pair<double, int>> uncovered_points(const Cell_decomposition& D, int cell,
                                                            const std::vector<Lane>& lanes, const Boundary_distance& dist,
                                                            const std::vector<int>& free_face, const Miss_rule& rule,
                                                            const std::array<double, 6>& box) {
  std::vector<Seg3d> segs;
  for (const Lane& l : lanes) append_polyline_segments(segs, l.points);
  const Segment_distance to_lanes(std::move(segs), rule.grid_cell, box);
  std::vector<std::pair<double, int>> far;
  for (int pi : D.cells[cell].pieces) {
    const double d = to_lanes(D.pieces[pi].centroid());
    if (d > rule.miss_distance && lanes_must_cover(D, pi, dist, free_face, rule)) far.push_back({d, pi});
  }
  std::sort(far.rbegin(), far.rend());
  return far;
}

/// Adds to `raw` lanes for the parts of `cell` that its lanes miss, a guide at a time
/// through the farthest missed point (a transversal, or a leaf for vertical lanes),
/// keeping the lanes that reach a missed point; at most `max_rounds` guides. Returns
/// the number of guides used; warns when a missed part gets no lane.
inline int add_lanes_for_missed_parts(const Cell_decomposition& D, int cell, const Lane_builder& builder,
                                      const Lane_spacer& spacer, bool vertical, const Boundary_distance& dist,
                                      const std::vector<int>& free_face, const Miss_rule& rule,
                                      const std::array<double, 6>& box, std::vector<Lane>& raw,
                                      std::vector<std::string>& warnings, int max_rounds = 8) {
  int rounds = 0;
  for (; rounds < max_rounds; ++rounds) {
    const auto far = uncovered_points(D, cell, raw, dist, free_face, rule, box);
    if (far.empty()) break;
    const Face_piece& piece = D.pieces[far.front().second];
    const Transversal T2 = vertical ? as_guide(builder.arrays(), builder.leaf_through({piece.face, piece.centroid()}))
                                    : builder.transversal_through(cell, piece.face, piece.centroid());
    std::vector<Lane> extra;
    spacer.space(cell, T2, extra, vertical);
    std::size_t kept = 0;
    for (Lane& l : extra) {
      bool reaches = false;
      for (std::size_t k = 0; k < far.size() && !reaches; ++k)
        for (const Vec3& q : l.points)
          if ((q - D.pieces[far[k].second].centroid()).norm() <= rule.reach_distance) { reaches = true; break; }
      if (reaches) { raw.push_back(std::move(l)); ++kept; }
    }
    if (kept == 0) {
      warnings.push_back("cell " + std::to_string(cell) + ": part of the cell is farther than delta from its lanes");
      return rounds + 1;
    }
  }
  return rounds;
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_COVERAGE_SAFETY_NET_H

// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_LANE_DENSITY_H
#define CGAL_QD_INTERNAL_LANE_DENSITY_H

// Lane density that follows need (DESIGN.md §3b, remedy 1): partial lanes.
//
// The guaranteed spacing places whole leaves so that the *largest* gap between
// neighbours is 2 delta (1 - m). Where the leaves of a strip converge (at small holes,
// along critical leaves, in the notch of a field) the lanes then pile into bundles, and
// the overlap is set by the convergence ratio of the strip, not by the tool. Here each
// lane keeps only the parts where the lanes beside it leave a gap above the target.
//
// The lanes of a cell are numbered across it, 0 .. n-1; the two outermost are kept
// whole. Lane i has level ctz(i) (trailing zero bits), and levels are thinned from the
// highest down: a lane of level l sits half way between two lanes of higher level, and
// a point p of it is needed where the nearest kept lane below p and the nearest kept
// lane above p are farther apart than the target, d_below(p) + d_above(p) > target.
// At a convergence ratio r, lanes of level l vanish where 2^(l+1) < r, so the density
// follows the local width within a factor 2. Needed parts are grown along the lane by
// `extension` (so partial lanes overlap where the need starts) and gaps shorter than
// `bridge` are closed (a short interruption costs two turns and saves little). A final
// check restores lane parts near any check point left farther than `miss_distance`
// from every kept part (the coverage guarantee, measured, not assumed).

#include <CGAL_QD/internal/mesh_arrays.h>
#include <CGAL_QD/internal/segment_proximity.h>

#include <algorithm>
#include <functional>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL_QD {
namespace internal {

struct Lane_thinning_options {
  double target = 0;        ///< largest allowed gap between kept lanes (2 delta (1 - m))
  double extension = 0;     ///< needed parts grow by this arc length at both ends
  double bridge = 0;        ///< gaps in a lane shorter than this are kept
  double miss_distance = 0; ///< a check point farther than this from every kept part is missed
  int max_repair_rounds = 8;
  /// Where the first (last) lane runs along the boundary: the distance from a point to
  /// the perimeter pass, its neighbour below (above) (empty: the lane is kept whole).
  std::function<double(const Vec3&)> pass_below, pass_above;
  /// Work bound: segment tests allowed per lane segment (the gap queries and the
  /// coverage check together). Lanes that wind in a few faces (a leaf traced to its
  /// step bound near a zero on a coarse mesh) put thousands of segments in one grid
  /// cell, and every query there tests them all (seed 77 of the robustness suite ran
  /// past 200 s here). Past the bound, the lanes not yet thinned are kept whole.
  double work_per_segment = 2000;
};

/// Index intervals [first, last] of points of one lane that are kept.
using Kept_spans = std::vector<std::pair<std::size_t, std::size_t>>;

namespace lane_density_detail {

inline int level_of(std::size_t i) {
  int l = 0;
  while (i > 0 && (i & 1u) == 0) { i >>= 1; ++l; }
  return l;
}

inline Vec3d to3(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

/// Marks needed points as runs of arc length, grown by `extension`, with gaps below
/// `bridge` closed, as point-index spans.
inline Kept_spans spans_from_needed(const std::vector<Vec3>& pts, const std::vector<char>& needed, double extension,
                                    double bridge) {
  const std::size_t n = pts.size();
  std::vector<double> s(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) s[i] = s[i - 1] + (pts[i] - pts[i - 1]).norm();
  std::vector<std::pair<double, double>> runs; // arc-length intervals
  for (std::size_t i = 0; i < n;) {
    if (!needed[i]) { ++i; continue; }
    std::size_t j = i;
    while (j + 1 < n && needed[j + 1]) ++j;
    runs.push_back({s[i] - extension, s[j] + extension});
    i = j + 1;
  }
  std::vector<std::pair<double, double>> merged;
  for (const auto& r : runs) {
    if (!merged.empty() && r.first - merged.back().second < bridge) merged.back().second = std::max(merged.back().second, r.second);
    else merged.push_back(r);
  }
  Kept_spans spans;
  for (const auto& [a, b] : merged) {
    // the points inside [a, b], plus the ones just outside so the span covers [a, b]
    std::size_t i = std::lower_bound(s.begin(), s.end(), a) - s.begin();
    std::size_t j = std::upper_bound(s.begin(), s.end(), b) - s.begin();
    i = i > 0 ? i - 1 : 0;
    j = std::min(j, n - 1);
    if (j <= i) j = std::min(i + 1, n - 1);
    if (!spans.empty() && i <= spans.back().second) spans.back().second = std::max(spans.back().second, j);
    else if (j > i) spans.push_back({i, j});
  }
  return spans;
}

} // namespace lane_density_detail

/// \brief Thins the lanes of one cell (ordered across it) to the parts that are
/// needed; returns the kept spans of each lane (empty: the lane is dropped).
/// `check_points`: points of the cell that must end within `miss_distance` of a kept
/// part when some lane passes that near them.
inline std::vector<Kept_spans> thin_lanes(const std::vector<std::vector<Vec3>>& lanes,
                                          const std::vector<Vec3>& check_points, const Lane_thinning_options& opt,
                                          bool* out_of_work = nullptr) {
  using namespace lane_density_detail;
  const std::size_t n = lanes.size();
  std::vector<Kept_spans> kept(n);
  for (std::size_t i = 0; i < n; ++i)
    if (lanes[i].size() >= 2) kept[i] = {{0, lanes[i].size() - 1}};
  if (n < 3 || !(opt.target > 0)) return kept;

  // one grid over every segment of every lane; a segment counts once it is kept
  std::vector<Seg3d> segs;
  std::vector<std::uint32_t> seg_lane, seg_index;
  std::array<double, 6> box = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k + 1 < lanes[i].size(); ++k) {
      segs.push_back({to3(lanes[i][k]), to3(lanes[i][k + 1])});
      seg_lane.push_back(std::uint32_t(i));
      seg_index.push_back(std::uint32_t(k));
      for (int c = 0; c < 3; ++c) {
        box[c] = std::min({box[c], segs.back().a[c], segs.back().b[c]});
        box[c + 3] = std::max({box[c + 3], segs.back().a[c], segs.back().b[c]});
      }
    }
  if (segs.empty()) return kept;
  const double cap = opt.target;
  const Segment_grid grid(segs, cap, cap, box);
  // (the coverage check asks about as much per check point as the gaps per segment)
  const double budget = opt.work_per_segment * double(segs.size() + check_points.size()) + 1e6;
  double work = 0;
  auto spent = [&]() {
    if (work <= budget) return false;
    if (out_of_work) *out_of_work = true;
    return true;
  };
  std::vector<char> seg_kept(segs.size(), 0);
  std::vector<std::size_t> first_seg(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) first_seg[i + 1] = first_seg[i] + (lanes[i].size() >= 2 ? lanes[i].size() - 1 : 0);
  auto mark = [&](std::size_t i) {
    for (const auto& [a, b] : kept[i])
      for (std::size_t k = a; k < b; ++k) seg_kept[first_seg[i] + k] = 1;
  };
  // distances from p to the nearest kept segment of a lane below i and above i, capped
  auto side_distances = [&](const Vec3& p, std::size_t i, double& below, double& above) {
    below = above = cap;
    const Vec3d q = to3(p);
    double b2 = cap * cap, a2 = cap * cap;
    grid.for_each_candidate(q, [&](std::uint32_t id) {
      ++work;
      if (!seg_kept[id] || seg_lane[id] == i) return;
      const double d2 = sq_dist_point_segment(q, segs[id]);
      if (seg_lane[id] < i) b2 = std::min(b2, d2);
      else a2 = std::min(a2, d2);
    });
    below = std::sqrt(b2);
    above = std::sqrt(a2);
  };

  int top = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) top = std::max(top, level_of(i));
  mark(0);
  mark(n - 1);
  // lane i keeps the points where its neighbours (the perimeter pass standing in for a
  // missing one) leave a gap above the target
  auto thin = [&](std::size_t i, const std::function<double(const Vec3&)>& pass_below,
                  const std::function<double(const Vec3&)>& pass_above) {
    const std::vector<Vec3>& L = lanes[i];
    auto gap = [&](const Vec3& p) {
      double below, above;
      side_distances(p, i, below, above);
      if (pass_below) below = std::min(below, pass_below(p));
      if (pass_above) above = std::min(above, pass_above(p));
      return below + above;
    };
    std::vector<char> needed(L.size(), 0);
    for (std::size_t k = 0; k < L.size(); ++k) {
      if (!(gap(L[k]) <= opt.target)) needed[k] = 1;
      if (k + 1 < L.size() && !needed[k] && !(gap(0.5 * (L[k] + L[k + 1])) <= opt.target)) needed[k] = 1;
    }
    kept[i] = spans_from_needed(L, needed, opt.extension, opt.bridge);
    std::fill(seg_kept.begin() + first_seg[i], seg_kept.begin() + first_seg[i + 1], 0); // (the outermost were kept whole)
    mark(i);
  };
  for (int level = top; level >= 0; --level)
    for (std::size_t i = 1; i + 1 < n; ++i)
      if (level_of(i) == level && lanes[i].size() >= 2 && !spent()) thin(i, nullptr, nullptr);
  // the outermost lanes last, against the pass on their outer side: a lane that runs
  // along the boundary inside the band the pass sweeps is dropped where the next lane
  // is near enough
  if (opt.pass_below && lanes[0].size() >= 2 && !spent()) thin(0, opt.pass_below, nullptr);
  if (opt.pass_above && lanes[n - 1].size() >= 2 && !spent()) thin(n - 1, nullptr, opt.pass_above);

  // Coverage check: a check point far from every kept part, but near a dropped part of
  // some lane, gets that lane's part around the nearest point back.
  // The grid of the thinning serves here too: a second one, with twice the margin in
  // cells half the size, registered each lane piece in about 25 cells and took most
  // of the memory of a square-kilometre field's plan. The dropped part restored is the
  // nearest within the grid's margin (the target, about twice the miss distance).
  if (check_points.empty() || !(opt.miss_distance > 0)) return kept;
  const Segment_grid& any = grid;
  const double restore_reach = std::min(2 * opt.miss_distance, cap);
  // Restoring only adds kept parts, so a point once covered stays covered and one with
  // no dropped part in reach keeps none: each round asks only the points the last one
  // restored a part for.
  std::vector<Vec3> open_points = check_points, restored_for;
  for (int round = 0; round < opt.max_repair_rounds && !open_points.empty(); ++round) {
    std::vector<std::vector<char>> restore(n);
    bool changed = false;
    restored_for.clear();
    for (const Vec3& p : open_points) {
      if (spent()) break;
      const Vec3d q = to3(p);
      double best_kept = opt.miss_distance * opt.miss_distance, best_any = restore_reach * restore_reach;
      std::uint32_t nearest = std::uint32_t(-1);
      any.for_each_candidate(q, [&](std::uint32_t id) {
        ++work;
        const double d2 = sq_dist_point_segment(q, segs[id]);
        if (seg_kept[id]) best_kept = std::min(best_kept, d2);
        else if (d2 < best_any) { best_any = d2; nearest = id; }
      });
      if (best_kept < opt.miss_distance * opt.miss_distance || nearest == std::uint32_t(-1)) continue;
      const std::size_t i = seg_lane[nearest];
      if (restore[i].empty()) restore[i].assign(lanes[i].size(), 0);
      restore[i][seg_index[nearest]] = restore[i][seg_index[nearest] + 1] = 1;
      restored_for.push_back(p);
      changed = true;
    }
    if (!changed) break;
    open_points.swap(restored_for);
    for (std::size_t i = 0; i < n; ++i) {
      if (restore[i].empty()) continue;
      Kept_spans both = kept[i];
      for (const auto& span : spans_from_needed(lanes[i], restore[i], opt.extension, opt.bridge)) both.push_back(span);
      std::sort(both.begin(), both.end());
      kept[i].clear();
      for (const auto& span : both) {
        if (!kept[i].empty() && span.first <= kept[i].back().second) kept[i].back().second = std::max(kept[i].back().second, span.second);
        else kept[i].push_back(span);
      }
      mark(i);
    }
  }
  return kept;
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_LANE_DENSITY_H

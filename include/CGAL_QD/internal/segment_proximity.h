// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_SEGMENT_PROXIMITY_H
#define CGAL_QD_INTERNAL_SEGMENT_PROXIMITY_H

/// \file segment_proximity.h
/// Plain-double segment geometry and a uniform grid over segments, used by the
/// coverage measures to find the path segments within δ of a sample point and the
/// boundary edges within δ of a path segment. Doubles (not kernel objects) because
/// these are millions of inexact distance evaluations whose results are compared
/// with a tolerance anyway.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL_QD {
namespace internal {

using Vec3d = std::array<double, 3>;

struct Seg3d {
  Vec3d a, b;
};

inline Vec3d sub3(const Vec3d& p, const Vec3d& q) { return {p[0] - q[0], p[1] - q[1], p[2] - q[2]}; }
inline double dot3(const Vec3d& p, const Vec3d& q) { return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]; }
inline double norm3(const Vec3d& p) { return std::sqrt(dot3(p, p)); }
inline Vec3d lerp3(const Vec3d& p, const Vec3d& q, double t) {
  return {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])};
}

/// Squared distance from `p` to segment `s`.
inline double sq_dist_point_segment(const Vec3d& p, const Seg3d& s) {
  const Vec3d d = sub3(s.b, s.a);
  const Vec3d w = sub3(p, s.a);
  const double dd = dot3(d, d);
  double t = dd > 0 ? dot3(w, d) / dd : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const Vec3d c = lerp3(s.a, s.b, t);
  const Vec3d e = sub3(p, c);
  return dot3(e, e);
}

/// The parameter interval `[t0, t1]` ⊂ [0, 1] of the points `s(t)` of segment `s`
/// strictly closer than `r` to segment `e`; false if there is none. The distance
/// from a point moving linearly to a convex set is a convex function of t, so the
/// set is an interval: find the minimizer by golden-section search, then each end
/// by bisection. 100 + 2×60 evaluations give the ends to machine precision, which
/// the exact tests of `length_tool_outside` rely on.
inline bool near_interval(const Seg3d& s, const Seg3d& e, double r, double& t0, double& t1) {
  auto f = [&](double t) { return std::sqrt(sq_dist_point_segment(lerp3(s.a, s.b, t), e)); };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 0, hi = 1;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 100 && hi - lo > 1e-15; ++it) {
    if (f1 <= f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = f(x1); }
    else { lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = f(x2); }
  }
  double tm = 0.5 * (lo + hi);
  double fm = f(tm);
  // the minimum may sit at an end of [0,1]
  if (f(0.0) < fm) { tm = 0; fm = f(0.0); }
  if (f(1.0) < fm) { tm = 1; fm = f(1.0); }
  if (!(fm < r)) return false;
  auto root = [&](double inside, double outside) {
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (inside + outside);
      if (f(m) < r) inside = m; else outside = m;
    }
    return 0.5 * (inside + outside);
  };
  t0 = f(0.0) < r ? 0.0 : root(tm, 0.0);
  t1 = f(1.0) < r ? 1.0 : root(tm, 1.0);
  return t1 > t0;
}

/// Total length of the union of intervals (sorted in place).
inline double union_length(std::vector<std::pair<double, double>>& iv) {
  std::sort(iv.begin(), iv.end());
  double total = 0, cur0 = 0, cur1 = -1;
  bool open = false;
  for (const auto& [a, b] : iv) {
    if (!open || a > cur1) {
      if (open) total += cur1 - cur0;
      cur0 = a; cur1 = b; open = true;
    } else {
      cur1 = std::max(cur1, b);
    }
  }
  if (open) total += cur1 - cur0;
  return total;
}

/// \brief A uniform grid over segments, for "which segments can be within `margin`
/// of this point / this segment". Each segment is cut into chunks no longer than a
/// cell and every chunk's bounding box, grown by `margin`, is registered in the
/// cells it overlaps; so a point's own cell lists every segment within `margin` of
/// it. Stored as compressed rows: one per cell when the cells are few against the
/// entries, else one per non-empty cell with the sorted cell keys beside them. Only the parts of segments near
/// `box` are registered, which bounds the grid even when a path wanders far away.
class Segment_grid {
public:
  Segment_grid() = default;

  /// `box` = {xmin, ymin, zmin, xmax, ymax, zmax}: the region where queries happen.
  Segment_grid(const std::vector<Seg3d>& segs, double cell, double margin, const std::array<double, 6>& box)
    : margin_(margin) {
    for (int k = 0; k < 3; ++k) {
      lo_[k] = box[k] - margin - 1e-9 * (1 + std::abs(box[k]));
      hi_[k] = box[k + 3] + margin + 1e-9 * (1 + std::abs(box[k + 3]));
    }
    // keep the cell count representable: at most 2^20 cells per axis
    double ext = 0;
    for (int k = 0; k < 3; ++k) ext = std::max(ext, hi_[k] - lo_[k]);
    cell_ = std::max(cell, ext / double(1 << 20));
    if (!(cell_ > 0)) cell_ = 1;
    for (int k = 0; k < 3; ++k) n_[k] = std::max<std::int64_t>(1, std::int64_t(std::ceil((hi_[k] - lo_[k]) / cell_)));

    // Every chunk's cells are visited once to count them all (which decides the
    // layout), then, dense, once more per cell and once to fill; sparse, once to
    // collect the (cell, segment) pairs. A segment's chunks may share a cell; such
    // repeats are dropped.
    auto for_each_entry = [&](auto&& f) {
      for (std::size_t id = 0; id < segs.size(); ++id) {
        double t0, t1;
        if (!clip_to_box(segs[id], t0, t1)) continue;
        const Vec3d a = lerp3(segs[id].a, segs[id].b, t0), b = lerp3(segs[id].a, segs[id].b, t1);
        const double len = norm3(sub3(b, a));
        const std::size_t m = std::max<std::size_t>(1, std::size_t(std::ceil(len / cell_)));
        for (std::size_t c = 0; c < m; ++c) {
          const Vec3d p = lerp3(a, b, double(c) / m), q = lerp3(a, b, double(c + 1) / m);
          for_cells(p, q, margin, [&](std::uint64_t key) { f(key, std::uint32_t(id)); });
        }
      }
    };
    std::size_t entries = 0;
    for_each_entry([&](std::uint64_t, std::uint32_t) { ++entries; });
    const std::uint64_t cells = std::uint64_t(n_[0]) * std::uint64_t(n_[1]) * std::uint64_t(n_[2]);
    dense_ = cells <= std::max<std::uint64_t>(4096, 4 * std::uint64_t(entries));
    if (dense_) {
      // Few cells (a lane, a cell's boundary, a field at the lane gap): rows indexed
      // by cell, filled by a counting sort; no (cell, segment) pairs are stored.
      offsets_.assign(cells + 1, 0);
      for_each_entry([&](std::uint64_t key, std::uint32_t) { ++offsets_[key + 1]; });
      for (std::uint64_t c = 0; c < cells; ++c) offsets_[c + 1] += offsets_[c];
      ids_.resize(entries);
      std::vector<std::size_t> fill(offsets_.begin(), offsets_.end() - 1);
      for_each_entry([&](std::uint64_t key, std::uint32_t id) {
        if (fill[key] == offsets_[key] || ids_[fill[key] - 1] != id) ids_[fill[key]++] = id;
      });
      // close the gaps the dropped repeats left
      std::size_t out = 0;
      for (std::uint64_t c = 0; c < cells; ++c) {
        const std::size_t begin = offsets_[c], end = fill[c];
        offsets_[c] = out;
        for (std::size_t j = begin; j < end; ++j) ids_[out++] = ids_[j];
      }
      offsets_[cells] = out;
      ids_.resize(out);
      ids_.shrink_to_fit();
    } else {
      std::vector<std::pair<std::uint64_t, std::uint32_t>> pairs;
      pairs.reserve(entries);
      for_each_entry([&](std::uint64_t key, std::uint32_t id) { pairs.emplace_back(key, id); });
      std::sort(pairs.begin(), pairs.end());
      pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
      for (const auto& [k, id] : pairs) {
        if (keys_.empty() || keys_.back() != k) { keys_.push_back(k); offsets_.push_back(ids_.size()); }
        ids_.push_back(id);
      }
      offsets_.push_back(ids_.size());
    }
  }

  /// Calls `f(id)` once for every segment registered in the cell of `p` (a superset
  /// of the segments within `margin` of `p`).
  template <class F>
  void for_each_candidate(const Vec3d& p, F&& f) const {
    std::int64_t i[3];
    for (int k = 0; k < 3; ++k) {
      const double u = (p[k] - lo_[k]) / cell_;
      if (!(u >= 0) || u >= double(n_[k])) return;
      i[k] = std::int64_t(u);
    }
    const std::size_t c = row(pack(i[0], i[1], i[2]));
    if (c == no_row) return;
    for (std::size_t j = offsets_[c]; j < offsets_[c + 1]; ++j) f(ids_[j]);
  }

  /// Whether no segment is registered in the cell of `p` (then none is within `margin`).
  bool empty_at(const Vec3d& p) const {
    bool empty = true;
    for_each_candidate(p, [&](std::uint32_t) { empty = false; });
    return empty;
  }

  /// Appends to `out` (sorted, unique) every segment that can be within
  /// `margin_ + extra` of segment `s`.
  void candidates(const Seg3d& s, double extra, std::vector<std::uint32_t>& out) const {
    out.clear();
    const double len = norm3(sub3(s.b, s.a));
    const std::size_t m = std::min<std::size_t>(1u << 22, std::max<std::size_t>(1, std::size_t(std::ceil(len / cell_))));
    for (std::size_t c = 0; c < m; ++c) {
      const Vec3d p = lerp3(s.a, s.b, double(c) / m), q = lerp3(s.a, s.b, double(c + 1) / m);
      for_cells(p, q, extra, [&](std::uint64_t key) {
        const std::size_t ci = row(key);
        if (ci != no_row) out.insert(out.end(), ids_.begin() + offsets_[ci], ids_.begin() + offsets_[ci + 1]);
      });
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  std::size_t entry_count() const { return ids_.size(); }

private:
  static constexpr std::size_t no_row = std::size_t(-1);
  // The row of `offsets_` of a cell: the cell itself (dense), or its rank among the
  // non-empty cells (sparse); `no_row` if it is empty.
  std::size_t row(std::uint64_t key) const {
    if (dense_) return offsets_[key] == offsets_[key + 1] ? no_row : std::size_t(key);
    const auto it = std::lower_bound(keys_.begin(), keys_.end(), key);
    return it == keys_.end() || *it != key ? no_row : std::size_t(it - keys_.begin());
  }

  std::uint64_t pack(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return std::uint64_t((i * n_[1] + j) * n_[2] + k);
  }

  /// Liang–Barsky clip of `s` to the (margin-grown) query box.
  bool clip_to_box(const Seg3d& s, double& t0, double& t1) const {
    t0 = 0; t1 = 1;
    for (int k = 0; k < 3; ++k) {
      const double d = s.b[k] - s.a[k];
      if (d == 0) {
        if (s.a[k] < lo_[k] - margin_ || s.a[k] > hi_[k] + margin_) return false;
        continue;
      }
      double ta = (lo_[k] - margin_ - s.a[k]) / d, tb = (hi_[k] + margin_ - s.a[k]) / d;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1) return false;
    }
    return true;
  }

  template <class F>
  void for_cells(const Vec3d& p, const Vec3d& q, double grow, F&& f) const {
    std::int64_t a[3], b[3];
    for (int k = 0; k < 3; ++k) {
      const double mn = std::min(p[k], q[k]) - grow, mx = std::max(p[k], q[k]) + grow;
      a[k] = std::max<std::int64_t>(0, std::int64_t(std::floor((mn - lo_[k]) / cell_)));
      b[k] = std::min<std::int64_t>(n_[k] - 1, std::int64_t(std::floor((mx - lo_[k]) / cell_)));
      if (a[k] > b[k]) return;
    }
    for (std::int64_t i = a[0]; i <= b[0]; ++i)
      for (std::int64_t j = a[1]; j <= b[1]; ++j)
        for (std::int64_t k = a[2]; k <= b[2]; ++k) f(pack(i, j, k));
  }

  double margin_ = 0, cell_ = 1;
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};
  std::int64_t n_[3] = {1, 1, 1};
  bool dense_ = false;
  std::vector<std::uint64_t> keys_;  // sparse: the non-empty cells, ascending
  std::vector<std::size_t> offsets_; // per cell (dense) or non-empty cell (sparse): where its ids start
  std::vector<std::uint32_t> ids_;
};

/// Appends the segments of the polyline `pts` (points with x(), y(), z()) to `segs`.
template <class Points>
void append_polyline_segments(std::vector<Seg3d>& segs, const Points& pts) {
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    segs.push_back({{pts[i].x(), pts[i].y(), pts[i].z()}, {pts[i + 1].x(), pts[i + 1].y(), pts[i + 1].z()}});
}

/// Distance (capped at `cap`) from points to a set of segments, through a grid.
/// `P` is any point type with x(), y(), z().
class Segment_distance {
public:
  /// `near` > 0 (below `cap`) adds a finer grid for the queries whose answer is at
  /// most `near`: a grid cell lists every segment within its margin, so a query
  /// scans about (3 margin)^2 worth of segments, and most queries (is this point
  /// covered?) have their answer far below the cap.
  Segment_distance(std::vector<Seg3d> segs, double cap, const std::array<double, 6>& box, double near = 0)
      : segs_(std::move(segs)), cap_(cap), near_(near > 0 && near < cap ? near : 0), grid_(segs_, cap, cap, box) {
    if (near_ > 0) near_grid_ = Segment_grid(segs_, near_, near_, box);
  }
  template <class P>
  double operator()(const P& p) const {
    return std::sqrt(squared_distance_and_nearest(p).first);
  }
  /// The squared distance (capped at cap^2) and the nearest segment (-1 if none is
  /// nearer than the cap).
  template <class P>
  std::pair<double, std::int64_t> squared_distance_and_nearest(const P& p) const {
    const Vec3d q = {p.x(), p.y(), p.z()};
    if (near_ > 0) {
      // (exact when it is within near: every segment that near lies in q's cell)
      const auto best = nearest_in(near_grid_, q, near_ * near_);
      if (best.second >= 0) return best;
    }
    return nearest_in(grid_, q, cap_ * cap_);
  }

private:
  std::pair<double, std::int64_t> nearest_in(const Segment_grid& grid, const Vec3d& q, double bound) const {
    std::pair<double, std::int64_t> best{bound, -1};
    grid.for_each_candidate(q, [&](std::uint32_t id) {
      const double d2 = sq_dist_point_segment(q, segs_[id]);
      if (d2 < best.first) best = {d2, std::int64_t(id)};
    });
    return best;
  }

  std::vector<Seg3d> segs_;
  double cap_, near_;
  Segment_grid grid_, near_grid_;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_SEGMENT_PROXIMITY_H

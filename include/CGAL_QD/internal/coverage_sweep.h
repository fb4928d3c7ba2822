// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_COVERAGE_SWEEP_H
#define CGAL_QD_INTERNAL_COVERAGE_SWEEP_H

/// \file coverage_sweep.h
/// The area samples of the coverage measures evaluated segment by segment: the
/// samples are bucketed in a uniform grid once, and every path segment, in path
/// order, visits the samples within δ + ρ of it. The work is the number of
/// (segment, sample) pairs that are close, ∝ path length × δ / spacing², without a
/// candidate list per sample drawn from grid cells several δ wide. Every refinement
/// level is swept again, which on refined samples costs more than filtering the
/// parent's list as the per-sample evaluation does (see `Measure_algorithm`).
/// Visiting the segments in path order is what makes pass counting local: a sample
/// only remembers the last segment within δ (see pass_counting.h). The samples and
/// the refinement are those of the per-sample evaluation, so the two give the same
/// counts at every sample; only the order of the area sums differs.

#include <CGAL_QD/internal/parallel_for.h>
#include <CGAL_QD/internal/pass_counting.h>
#include <CGAL_QD/internal/segment_proximity.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL_QD {
namespace internal {

using Triangle3d = std::array<Vec3d, 3>;

inline double triangle_area(const Triangle3d& t) {
  const Vec3d u = sub3(t[1], t[0]), w = sub3(t[2], t[0]);
  const Vec3d c = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  return 0.5 * norm3(c);
}

inline Vec3d triangle_centroid(const Triangle3d& t) {
  return {(t[0][0] + t[1][0] + t[2][0]) / 3, (t[0][1] + t[1][1] + t[2][1]) / 3, (t[0][2] + t[1][2] + t[2][2]) / 3};
}

/// Radius of the smallest ball about `c` holding `t`: every point of the triangle is
/// within it of the centroid, which is what the Lipschitz arguments need.
inline double radius_about(const Triangle3d& t, const Vec3d& c) {
  return std::max({norm3(sub3(t[0], c)), norm3(sub3(t[1], c)), norm3(sub3(t[2], c))});
}

/// Midpoint subdivision into four congruent triangles (children of a refined sample).
inline std::array<Triangle3d, 4> split4(const Triangle3d& t) {
  const Vec3d m01 = lerp3(t[0], t[1], 0.5), m12 = lerp3(t[1], t[2], 0.5), m20 = lerp3(t[2], t[0], 0.5);
  return {{{t[0], m01, m20}, {m01, t[1], m12}, {m20, m12, t[2]}, {m12, m20, m01}}};
}

/// One area sample: a (sub-)triangle of face `face`, evaluated at its centroid.
struct Sweep_sample {
  Triangle3d t;
  Vec3d c;
  double rho = 0;  ///< radius of `t` about `c`
  std::uint32_t face = 0;

  Sweep_sample() = default;
  Sweep_sample(std::size_t f, const Triangle3d& tri)
    : t(tri), c(triangle_centroid(tri)), rho(radius_about(tri, c)), face(std::uint32_t(f)) {}
};

/// What the sweep learns about one sample.
struct Sweep_state {
  double d2 = std::numeric_limits<double>::infinity();  ///< squared distance to the path (if within δ + ρ)
  std::uint32_t last = Path_segments::none;               ///< last segment within δ
  unsigned passes = 0;
  unsigned extrema = 0;  ///< extrema of the distance near δ within the sample (`extrema_near()`)
};

/// What the sweep reads of a sample, kept apart from the triangles (which only the
/// splitting needs) so that the bucketed copy is small: moving big structs around
/// cost more than the sweep itself.
struct Sweep_point {
  Vec3d c;
  double rho;
  std::uint32_t sample;  ///< index in the level's samples
};

/// Samples bucketed by centroid in a uniform grid (x fastest), so that the samples
/// near a segment are a few contiguous index ranges, one per grid row. Rebuilt for
/// every level into the same buffers.
class Sample_buckets {
public:
  /// Buckets `samples` in cells of side `cell`, enlarged if the grid would exceed
  /// 2^24 cells (a large surface with a small tool).
  void rebuild(const std::vector<Sweep_sample>& samples, double cell) {
    points_.clear();
    start_.clear();
    if (samples.empty()) return;
    double hi[3];
    for (int k = 0; k < 3; ++k) { lo_[k] = std::numeric_limits<double>::infinity(); hi[k] = -lo_[k]; }
    for (const Sweep_sample& s : samples)
      for (int k = 0; k < 3; ++k) { lo_[k] = std::min(lo_[k], s.c[k]); hi[k] = std::max(hi[k], s.c[k]); }
    cell_ = cell > 0 ? cell : 1;
    auto count = [&] {
      double n = 1;
      for (int k = 0; k < 3; ++k) n *= std::floor((hi[k] - lo_[k]) / cell_) + 1;
      return n;
    };
    while (count() > double(1 << 24)) cell_ *= 1.25;
    for (int k = 0; k < 3; ++k) n_[k] = std::int64_t(std::floor((hi[k] - lo_[k]) / cell_)) + 1;
    sort_samples(samples);
  }

  /// The samples in bucket order.
  const std::vector<Sweep_point>& points() const { return points_; }

  /// Rows of cells (one per (y, z)); the points of a row are contiguous, in row order.
  std::size_t rows() const { return start_.empty() ? 0 : std::size_t(n_[1] * n_[2]); }
  /// The first point of `row` (`rows()`: the number of points).
  std::uint32_t row_start(std::size_t row) const { return start_[row * std::size_t(n_[0])]; }

  /// Calls `f(begin, end)` with ranges of `points()` whose centroid can be within
  /// `reach` of `s`. Per row (y, z) of cells the segment is clipped to the row's
  /// slab grown by `reach`; the x extent of that piece, grown by `reach`, bounds the
  /// centroids within `reach`, so every sample is offered at most once. Only rows in
  /// [`row_lo`, `row_hi`) are visited.
  template <class F>
  void for_each_near(const Seg3d& s, double reach, F&& f, std::size_t row_lo = 0,
                     std::size_t row_hi = std::size_t(-1)) const {
    if (start_.empty()) return;
    std::int64_t a[3], b[3];
    for (int k = 1; k < 3; ++k)
      if (!index_range(std::min(s.a[k], s.b[k]) - reach, std::max(s.a[k], s.b[k]) + reach, k, a[k], b[k])) return;
    for (std::int64_t iz = a[2]; iz <= b[2]; ++iz)
      for (std::int64_t iy = a[1]; iy <= b[1]; ++iy) {
        double t0 = 0, t1 = 1;
        if (!clip_to_slab(s, 1, iy, reach, t0, t1) || !clip_to_slab(s, 2, iz, reach, t0, t1)) continue;
        const double x0 = s.a[0] + t0 * (s.b[0] - s.a[0]), x1 = s.a[0] + t1 * (s.b[0] - s.a[0]);
        std::int64_t i0, i1;
        if (!index_range(std::min(x0, x1) - reach, std::max(x0, x1) + reach, 0, i0, i1)) continue;
        const std::size_t row_index = std::size_t(iz * n_[1] + iy);
        if (row_index < row_lo || row_index >= row_hi) continue;
        const std::size_t row = row_index * std::size_t(n_[0]);
        const std::uint32_t begin = start_[row + std::size_t(i0)], end = start_[row + std::size_t(i1) + 1];
        if (begin < end) f(begin, end);
      }
  }

private:
  std::int64_t cell_of(double x, int k) const {
    return std::clamp<std::int64_t>(std::int64_t(std::floor((x - lo_[k]) / cell_)), 0, n_[k] - 1);
  }

  /// The cells along axis k overlapping [mn, mx]; false if none.
  bool index_range(double mn, double mx, int k, std::int64_t& i0, std::int64_t& i1) const {
    const double u0 = std::floor((mn - lo_[k]) / cell_), u1 = std::floor((mx - lo_[k]) / cell_);
    if (!(u1 >= 0) || !(u0 < double(n_[k]))) return false;
    i0 = std::max<std::int64_t>(0, std::int64_t(u0));
    i1 = std::min<std::int64_t>(n_[k] - 1, std::int64_t(u1));
    return true;
  }

  /// Narrows [t0, t1] to the parameters where s(t)[k] is within `reach` of cell i's slab.
  bool clip_to_slab(const Seg3d& s, int k, std::int64_t i, double reach, double& t0, double& t1) const {
    const double lo = lo_[k] + double(i) * cell_ - reach, hi = lo_[k] + double(i + 1) * cell_ + reach;
    const double d = s.b[k] - s.a[k];
    if (d == 0) return s.a[k] >= lo && s.a[k] <= hi;
    double ta = (lo - s.a[k]) / d, tb = (hi - s.a[k]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    return t0 <= t1;
  }

  /// Counting sort by cell; `start_[c]` is the first point of cell c.
  void sort_samples(const std::vector<Sweep_sample>& samples) {
    const std::size_t cells = std::size_t(n_[0] * n_[1] * n_[2]);
    key_.resize(samples.size());
    start_.assign(cells + 1, 0);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Vec3d& c = samples[i].c;
      key_[i] = std::uint32_t((cell_of(c[2], 2) * n_[1] + cell_of(c[1], 1)) * n_[0] + cell_of(c[0], 0));
      ++start_[key_[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    fill_.assign(start_.begin(), start_.end() - 1);
    points_.resize(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i)
      points_[fill_[key_[i]]++] = {samples[i].c, samples[i].rho, std::uint32_t(i)};
  }

  double lo_[3] = {0, 0, 0};
  double cell_ = 1;
  std::int64_t n_[3] = {1, 1, 1};
  std::vector<std::uint32_t> start_, key_, fill_;
  std::vector<Sweep_point> points_;
};

/// One pass of every segment, in path order, over the samples within δ + ρ of it:
/// distance, pass count and (if `count_extrema`) the extrema that may change it.
/// `st` is indexed like `B.points()`. With several threads each takes a band of rows
/// (balanced by points) and runs the whole path over it: a sample still sees the
/// segments in path order, so the states do not depend on the number of threads.
inline void sweep_segments(const Path_segments& P, double r, const Sample_buckets& B, double reach,
                           bool count_extrema, std::vector<Sweep_state>& st, unsigned threads = 1) {
  const std::vector<Sweep_point>& S = B.points();
  st.assign(S.size(), Sweep_state{});
  const double r2 = r * r;
  // a band per thread, and one thread for fewer than 20 000 samples: the path is run
  // once per band, which only pays where the samples are many
  const std::size_t rows = B.rows();
  const std::size_t bands = std::min<std::size_t>({thread_count(threads), rows, 1 + S.size() / 20000});
  std::vector<std::size_t> first_row(bands + 1, rows);
  first_row[0] = 0;
  for (std::size_t b = 1, row = 0; b < bands; ++b) {
    while (row < rows && B.row_start(row) < S.size() * b / bands) ++row;
    first_row[b] = row;
  }
  parallel_for(bands, threads, [&](std::size_t band) {
    for (std::uint32_t id = 0; id < P.size(); ++id) {
      const Seg3d& s = P.segs[id];
      B.for_each_near(
          s, reach,
          [&](std::uint32_t begin, std::uint32_t end) {
            for (std::uint32_t k = begin; k < end; ++k) {
              const Sweep_point& q = S[k];
              const double d2 = sq_dist_point_segment(q.c, s);
              const double lim = r + q.rho;
              if (d2 > lim * lim) continue;
              Sweep_state& x = st[k];
              x.d2 = std::min(x.d2, d2);
              if (count_extrema) x.extrema += extrema_near(P, id, q.c, r, q.rho);
              if (d2 <= r2) {
                if (!same_pass(P, x.last, id, q.c, r2)) ++x.passes;
                x.last = id;
              }
            }
          },
          first_row[band], first_row[band + 1]);
    }
  });
}

/// Evaluates the samples `S` level by level: a sample where the count may cross 1 or
/// 2 is split in four (as deep as `R` says), the others are leaves, passed to
/// `leaf(sample, state, uncertain)` (`uncertain`: its coverage may differ from its
/// centroid's). Every level is one sweep of the path over that level's
/// samples, so the cost is (levels) × (path length × δ / spacing²) at worst, and in
/// practice dominated by level 0: refined samples are only those near the edges of
/// the swept bands.
template <class Leaf>
void sweep_samples(const Path_segments& P, double r, std::vector<Sweep_sample> S, const Refinement& R, std::size_t& leaves,
                   Leaf&& leaf, unsigned threads = 1) {
  std::vector<Sweep_state> st;
  std::vector<Sweep_sample> next;
  std::vector<char> uncertain;
  Sample_buckets B;
  // The segments near a sample whose coverage the Lipschitz test leaves open, for the
  // exact test (`triangle_covered()`): a grid built for the first level's reach,
  // the largest.
  Segment_grid near_segments;
  for (int level = 0; !S.empty(); ++level) {
    const bool can_split = level < R.max_depth();
    double rho_max = 0;
    for (const Sweep_sample& q : S) rho_max = std::max(rho_max, q.rho);
    const double reach = r + rho_max;
    if (level == 0) {
      std::array<double, 6> box = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
      for (const Sweep_sample& q : S)
        for (int k = 0; k < 3; ++k) { box[k] = std::min(box[k], q.c[k]); box[k + 3] = std::max(box[k + 3], q.c[k]); }
      near_segments = Segment_grid(P.segs, reach, reach, box);
    }
    // cells of reach/4: the rows of a segment then offer about twice the samples
    // within reach, and the grid stays small
    B.rebuild(S, 0.25 * reach);
    sweep_segments(P, r, B, reach, can_split, st, threads);
    uncertain.assign(st.size(), 0);
    const std::size_t chunk = 4096, chunks = (st.size() + chunk - 1) / chunk;
    parallel_for(chunks, threads, [&](std::size_t c) {
      std::vector<std::uint32_t> ids;
      for (std::size_t k = c * chunk; k < std::min(st.size(), (c + 1) * chunk); ++k) {
        const Sweep_sample& q = S[B.points()[k].sample];
        bool unsure = coverage_uncertain(std::sqrt(st[k].d2), r, q.rho);
        if (unsure && st[k].d2 <= r * r) {
          ids.clear();
          const double lim = (r + q.rho) * (r + q.rho);
          near_segments.for_each_candidate(q.c, [&](std::uint32_t id) {
            if (sq_dist_point_segment(q.c, P.segs[id]) <= lim) ids.push_back(id);
          });
          unsure = !triangle_covered(P, q.t, r, ids);
        }
        uncertain[k] = unsure;
      }
    });
    next.clear();
    for (std::size_t k = 0; k < st.size(); ++k) {
      const Sweep_sample& q = S[B.points()[k].sample];
      if (can_split && R.split(level, uncertain[k] != 0, st[k].passes, st[k].extrema)) {
        for (const Triangle3d& kid : split4(q.t)) next.emplace_back(q.face, kid);
      } else {
        ++leaves;
        leaf(q, st[k], uncertain[k] != 0);
      }
    }
    S.swap(next);
  }
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_COVERAGE_SWEEP_H

// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_SUB_STRIPS_H
#define CGAL_QD_INTERNAL_SUB_STRIPS_H

// Sub-strips (DESIGN.md §3b, remedy 1): a strip split along vertical leaves
// (Re xi = const) where the number of lanes it needs changes, each part spaced on
// its own.
//
// Whole leaves spaced so that their largest gap is the target leave, wherever the
// leaves converge by a ratio rho, gaps of target / rho: the lanes are rho times longer
// than the area needs. The partial lanes of lane_density.h only drop a lane where its
// two neighbours are within the target of each other, so they help only where rho > 2;
// below that (a field that narrows from 45 m to 28 m) every leaf stays whole. A
// sub-strip, spaced on its own, has as many lanes as its widest part needs; the price
// is a seam, where the lanes of both sides end and turn.
//
// The split is chosen from the whole lanes, before any new one is traced: Re xi is cut
// into bins, and per bin the lanes present, their length in it and the width they
// span (the sum of the gaps between neighbours). A sub-strip spaced on its own has
// lanes in each bin in the ratio of the densest need in it, so its lane length is
// that ratio times the whole lanes' length there; each seam costs about its width in
// turns. A dynamic programme over the bins gives the cheapest split.

#include <CGAL_QD/internal/lanes.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace CGAL_QD {
namespace internal {

struct Sub_strip_options {
  double target = 0;          ///< largest gap between lanes (2 delta (1 - m))
  int bins = 48;
  int max_parts = 7;
  double min_gain = 0.04;     ///< relative estimated saving below which the strip stays whole
  double seam_turn_factor = 1.0; ///< a seam costs this times its width (the turns of both sides)
};

/// Windows of Re xi, in order, one per sub-strip; empty: keep the strip whole.
/// `lanes`: the whole lanes of the strip in order along the guide, each with its
/// abscissa (lanes without are ignored).
inline std::vector<Lane_window> choose_sub_strips(const std::vector<Lane>& lanes, const Sub_strip_options& opt) {
  double lo = 1e300, hi = -1e300;
  std::vector<const Lane*> L;
  for (const Lane& l : lanes)
    if (!l.abscissa.empty() && l.points.size() >= 2) L.push_back(&l);
  if (L.size() < 4 || !(opt.target > 0)) return {};
  for (const Lane* l : L)
    for (double r : l->abscissa) { lo = std::min(lo, r); hi = std::max(hi, r); }
  if (!(hi > lo)) return {};
  const int B = opt.bins;
  const double width = (hi - lo) / B;
  auto bin_of = [&](double r) { return std::clamp(int((r - lo) / width), 0, B - 1); };
  auto counts = [](const Lane& l, std::size_t i) { return l.clear.empty() || l.clear[i]; };

  // per bin: lane length, lanes present, and the width spanned (sum of the gaps of
  // neighbours present in it, each gap the larger of the two one-sided distances)
  const std::size_t n = L.size();
  std::vector<double> length(B, 0.0), span(B, 0.0);
  std::vector<int> present(B, 0);
  std::vector<std::vector<char>> in_bin(n, std::vector<char>(B, 0));
  for (std::size_t k = 0; k < n; ++k) {
    const Lane& l = *L[k];
    for (std::size_t i = 0; i + 1 < l.points.size(); ++i) {
      if (!counts(l, i) || !counts(l, i + 1)) continue;
      const int b = bin_of(0.5 * (l.abscissa[i] + l.abscissa[i + 1]));
      length[b] += (l.points[i + 1] - l.points[i]).norm();
      in_bin[k][b] = 1;
    }
    for (int b = 0; b < B; ++b) present[b] += in_bin[k][b];
  }
  const double cap = 4 * opt.target;
  std::vector<double> gap_one(B), gap_other(B);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const Lane& a = *L[k];
    const Lane& b = *L[k + 1];
    const Lane_distance da(a, cap), db(b, cap);
    std::fill(gap_one.begin(), gap_one.end(), -1.0);
    std::fill(gap_other.begin(), gap_other.end(), -1.0);
    auto one_side = [&](const Lane& x, const Lane_distance& to, std::vector<double>& gap) {
      for (std::size_t i = 0; i < x.points.size(); ++i)
        if (counts(x, i)) {
          const int bi = bin_of(x.abscissa[i]);
          gap[bi] = std::max(gap[bi], to(x.points[i]));
        }
    };
    one_side(a, db, gap_one);
    one_side(b, da, gap_other);
    for (int bi = 0; bi < B; ++bi)
      if (in_bin[k][bi] && in_bin[k + 1][bi]) span[bi] += std::max(gap_one[bi], gap_other[bi]);
  }
  // need per bin: the share of the present lanes that a spacing of its own keeps
  std::vector<double> share(B, 0.0);
  double whole = 0;
  for (int b = 0; b < B; ++b) {
    whole += length[b];
    if (present[b] > 0) share[b] = std::min(1.0, (std::ceil(span[b] / opt.target) + 1) / present[b]);
  }
  if (!(whole > 0)) return {};

  // cheapest split: cost[j][p] over bins [0, j) in p parts
  const int P = opt.max_parts;
  std::vector<std::vector<double>> cost(B + 1, std::vector<double>(P + 1, 1e300));
  std::vector<std::vector<int>> from(B + 1, std::vector<int>(P + 1, -1));
  cost[0][0] = 0;
  for (int j = 1; j <= B; ++j)
    for (int i = 0; i < j; ++i) {
      double densest = 0, len = 0;
      for (int b = i; b < j; ++b) { densest = std::max(densest, share[b]); len += length[b]; }
      const double part = densest * len + (i > 0 ? opt.seam_turn_factor * span[i] + 2 * opt.target : 0.0);
      for (int p = 0; p < P; ++p)
        if (cost[i][p] < 1e300 && cost[i][p] + part < cost[j][p + 1]) { cost[j][p + 1] = cost[i][p] + part; from[j][p + 1] = i; }
    }
  int best_p = 1;
  for (int p = 2; p <= P; ++p)
    if (cost[B][p] < cost[B][best_p]) best_p = p;
  if (best_p == 1 || cost[B][best_p] > (1 - opt.min_gain) * cost[B][1]) return {};
  std::vector<int> cuts;
  for (int j = B, p = best_p; j > 0; j = from[j][p], --p) cuts.push_back(j);
  cuts.push_back(0);
  std::reverse(cuts.begin(), cuts.end());
  std::vector<Lane_window> windows;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    Lane_window w;
    w.lo = k == 0 ? -1e300 : lo + cuts[k] * width;
    w.hi = k + 2 == cuts.size() ? 1e300 : lo + cuts[k + 1] * width;
    windows.push_back(w);
  }
  return windows;
}

/// The part of a lane (with its abscissa, monotone) inside a window, the cut points
/// interpolated on their segments; empty when the lane misses the window.
inline Lane cut_to_window(const Mesh_arrays& A, const Lane& l, const Lane_window& w) {
  Lane out;
  const std::size_t n = l.points.size();
  if (l.abscissa.size() != n || n < 2) return out;
  auto at = [&](std::size_t i, double r) { // point of segment i -> i+1 at abscissa r, with the segment's face
    const double a = l.abscissa[i], b = l.abscissa[i + 1];
    const double t = b != a ? std::clamp((r - a) / (b - a), 0.0, 1.0) : 0.0;
    const Vec3 p = l.points[i] + t * (l.points[i + 1] - l.points[i]);
    const int f = point_in_face(A, l.faces[i], l.points[i + 1]) ? l.faces[i] : l.faces[i + 1];
    return std::make_pair(p, f);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const bool inside = w.contains(l.abscissa[i]);
    if (i > 0) {
      const double a = l.abscissa[i - 1], b = l.abscissa[i];
      // the window's ends crossed by segment i-1 -> i, in the segment's direction
      std::vector<double> ends;
      for (double e : {w.lo, w.hi})
        if ((a < e) != (b < e) && std::abs(e) < 1e299) ends.push_back(e);
      if (ends.size() == 2 && (ends[0] - a) * (ends[1] - ends[0]) < 0) std::swap(ends[0], ends[1]);
      for (double e : ends) {
        const auto [p, f] = at(i - 1, e);
        out.points.push_back(p);
        out.faces.push_back(f);
      }
    }
    if (inside) {
      out.points.push_back(l.points[i]);
      out.faces.push_back(l.faces[i]);
    }
  }
  // a monotone lane meets the window once; keep the points from the first entry to the
  // first exit (a point at an end of the window may repeat)
  if (out.points.size() < 2) return Lane{};
  Lane dedup;
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    if (!dedup.points.empty() && (out.points[i] - dedup.points.back()).squaredNorm() == 0) continue;
    dedup.points.push_back(out.points[i]);
    dedup.faces.push_back(out.faces[i]);
  }
  if (dedup.points.size() < 2) return Lane{};
  return dedup;
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_SUB_STRIPS_H

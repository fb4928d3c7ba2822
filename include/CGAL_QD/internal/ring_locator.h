// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_RING_LOCATOR_H
#define CGAL_QD_INTERNAL_RING_LOCATOR_H

// Which points lie inside a simple ring, for many points: the faces of a mesh that lie
// outside a field's outline or inside its islands. CGAL::bounded_side_2 visits every
// edge of the ring per point, and a field's outline has about a thousand: on the flat
// foliation's rectangle mesh that was 3 % of a plan. Here the edges are bucketed by
// horizontal strips, and a point visits only the edges of its strip: the winding
// number from the edges that cross its horizontal line, each decided by the exact
// orientation predicate, so a point off the ring gets the answer bounded_side_2 gives.

#include <CGAL_QD/default_types.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Kernel/global_functions.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL_QD {
namespace internal {

class Ring_locator {
public:
  explicit Ring_locator(const std::vector<Point_2>& ring) : ring_(ring) {
    if (ring_.empty()) return;
    box_ = CGAL::bbox_2(ring_.begin(), ring_.end());
    const std::size_t n = ring_.size();
    strips_ = std::clamp<std::size_t>(n / 2, 1, 4096);
    height_ = (box_.ymax() - box_.ymin()) / double(strips_);
    if (!(height_ > 0)) { strips_ = 1; height_ = 1; }
    start_.assign(strips_ + 1, 0);
    auto for_each_strip = [&](std::size_t e, auto&& f) {
      const Point_2 &a = ring_[e], &b = ring_[(e + 1) % n];
      const std::size_t s0 = strip(std::min(a.y(), b.y())), s1 = strip(std::max(a.y(), b.y()));
      for (std::size_t s = s0; s <= s1; ++s) f(s);
    };
    for (std::size_t e = 0; e < n; ++e) for_each_strip(e, [&](std::size_t s) { ++start_[s + 1]; });
    for (std::size_t s = 0; s < strips_; ++s) start_[s + 1] += start_[s];
    edges_.resize(start_.back());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t e = 0; e < n; ++e)
      for_each_strip(e, [&](std::size_t s) { edges_[fill[s]++] = std::uint32_t(e); });
  }

  /// Whether q lies strictly inside the ring (a point on it: either answer).
  bool inside(const Point_2& q) const {
    if (ring_.size() < 3 || q.x() < box_.xmin() || q.x() > box_.xmax() || q.y() < box_.ymin() || q.y() > box_.ymax())
      return false;
    const std::size_t s = strip(q.y()), n = ring_.size();
    int winding = 0;
    for (std::size_t k = start_[s]; k < start_[s + 1]; ++k) {
      const std::size_t e = edges_[k];
      const Point_2 &a = ring_[e], &b = ring_[(e + 1) % n];
      if (a.y() <= q.y() && b.y() > q.y()) { // upward across q's line, q on its left
        if (CGAL::orientation(a, b, q) == CGAL::LEFT_TURN) ++winding;
      } else if (a.y() > q.y() && b.y() <= q.y()) { // downward, q on its right
        if (CGAL::orientation(a, b, q) == CGAL::RIGHT_TURN) --winding;
      }
    }
    return winding != 0;
  }

private:
  std::size_t strip(double y) const {
    const double u = std::floor((y - box_.ymin()) / height_);
    return std::size_t(std::clamp(u, 0.0, double(strips_ - 1)));
  }

  std::vector<Point_2> ring_;
  CGAL::Bbox_2 box_;
  std::size_t strips_ = 1;
  double height_ = 1;
  std::vector<std::size_t> start_;
  std::vector<std::uint32_t> edges_;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_RING_LOCATOR_H

// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_POLYGON_VALIDATION_H
#define CGAL_QD_INTERNAL_POLYGON_VALIDATION_H

/// \file internal/polygon_validation.h
/// Checks behind `validate_and_orient()`: ring clean-up, simplicity, and the
/// relative position of the outer ring and the holes. All decisions use the exact
/// predicates of the Epick kernel, so a hole that touches the outer ring in one
/// point is caught however close to degenerate it is.

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <cmath>
#include <cstddef>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// "outer ring" for ring 0, "hole k" (1-based) for the others: the names used in
/// every message, so that a person can find the ring in the file.
inline std::string ring_name(std::size_t ring)
{
  return ring == 0 ? std::string("outer ring") : "hole " + std::to_string(ring);
}

inline std::string format_point(const Point_2& p)
{
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::setprecision(12) << '(' << p.x() << ", " << p.y() << ')';
  return s.str();
}

/// Signed area (shoelace); positive for a counterclockwise ring.
inline double signed_ring_area(const std::vector<Point_2>& ring)
{
  double a = 0;
  const std::size_t n = ring.size();
  if (n < 3) return 0;
  // Relative to the first vertex, which keeps the products small for rings far
  // from the origin (projected fields, UTM-like coordinates).
  const double x0 = ring[0].x(), y0 = ring[0].y();
  for (std::size_t i = 1; i + 1 < n; ++i)
    a += (ring[i].x() - x0) * (ring[i + 1].y() - y0) - (ring[i + 1].x() - x0) * (ring[i].y() - y0);
  return 0.5 * a;
}

/// Drops consecutive duplicate vertices (which includes the repeated closing
/// vertex of WKT/GeoJSON rings), then checks that the ring has finite
/// coordinates, at least three distinct vertices and non-zero area.
inline void clean_ring(std::vector<Point_2>& ring, std::size_t index)
{
  const std::string name = ring_name(index);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (!std::isfinite(ring[i].x()) || !std::isfinite(ring[i].y()))
      throw invalid_input(name + ", vertex " + std::to_string(i + 1) + ": coordinate " +
                          format_point(ring[i]) + " is not a finite number (NaN or infinity)");
  }
  std::vector<Point_2> cleaned;
  cleaned.reserve(ring.size());
  for (const Point_2& p : ring)
    if (cleaned.empty() || cleaned.back() != p) cleaned.push_back(p);
  while (cleaned.size() > 1 && cleaned.front() == cleaned.back()) cleaned.pop_back();
  if (cleaned.size() < 3)
    throw invalid_input(name + " has " + std::to_string(cleaned.size()) +
                        " distinct vertices; a ring needs at least 3");
  bool all_collinear = true;
  for (std::size_t i = 2; i < cleaned.size() && all_collinear; ++i)
    all_collinear = CGAL::collinear(cleaned[0], cleaned[1], cleaned[i]);
  if (all_collinear)
    throw invalid_input(name + " has zero area: all its vertices lie on one line through " +
                        format_point(cleaned[0]) + " and " + format_point(cleaned[1]));
  ring.swap(cleaned);
}

/// The first defect found among the ring boundaries, ordered by (ring, ring,
/// segment, segment) so that the message does not depend on the sweep order.
struct Boundary_defect {
  bool found = false;
  std::size_t ring_a = 0, ring_b = 0, seg_a = 0, seg_b = 0;
  bool crossing = false; // proper crossing (as opposed to touching/overlapping)
  bool backtrack = false; // adjacent edges of one ring folding onto each other
  Point_2 where;

  bool less_than(std::size_t ra, std::size_t rb, std::size_t sa, std::size_t sb) const
  {
    return !found || std::tie(ra, rb, sa, sb) < std::tie(ring_a, ring_b, seg_a, seg_b);
  }
};

/// Finds intersections between ring edges that a valid domain does not have:
/// non-adjacent edges of one ring meeting anywhere, adjacent edges folding back
/// (a spike), and edges of different rings meeting at all (touching counts).
/// Candidate pairs come from `CGAL::box_self_intersection_d`, so this is
/// O(n log n + k) rather than quadratic.
inline Boundary_defect find_boundary_defect(const std::vector<std::vector<Point_2>>& rings)
{
  using Segment_2 = Kernel::Segment_2;
  struct Edge { std::size_t ring, index; };
  std::vector<Edge> edges;
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  std::vector<Box> boxes;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const std::size_t n = rings[r].size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point_2& a = rings[r][i];
      const Point_2& b = rings[r][(i + 1) % n];
      boxes.emplace_back(a.bbox() + b.bbox(), edges.size());
      edges.push_back({r, i});
    }
  }

  Boundary_defect defect;
  auto callback = [&](const Box& ba, const Box& bb) {
    Edge ea = edges[ba.info()], eb = edges[bb.info()];
    if (std::tie(ea.ring, ea.index) > std::tie(eb.ring, eb.index)) std::swap(ea, eb);
    if (!defect.less_than(ea.ring, eb.ring, ea.index, eb.index)) return;
    const std::vector<Point_2>& ra = rings[ea.ring];
    const std::vector<Point_2>& rb = rings[eb.ring];
    const std::size_t na = ra.size(), nb = rb.size();
    const Segment_2 sa(ra[ea.index], ra[(ea.index + 1) % na]);
    const Segment_2 sb(rb[eb.index], rb[(eb.index + 1) % nb]);

    if (ea.ring == eb.ring) {
      const std::size_t i = ea.index, j = eb.index;
      const bool j_follows_i = (i + 1) % na == j;
      const bool i_follows_j = (j + 1) % na == i;
      if (j_follows_i || i_follows_j) {
        // Adjacent edges share one vertex; they may only meet there. They meet
        // elsewhere exactly when they are collinear and fold back.
        const Point_2& shared = j_follows_i ? sa.target() : sb.target();
        const Point_2& p = j_follows_i ? sa.source() : sb.source();
        const Point_2& q = j_follows_i ? sb.target() : sa.target();
        const bool folds = CGAL::collinear(p, shared, q) &&
                           !CGAL::collinear_are_ordered_along_line(p, shared, q);
        // In a triangle every pair of edges is adjacent both ways; the collinear
        // case was rejected as zero area already.
        if (folds) {
          defect = Boundary_defect{true, ea.ring, eb.ring, i, j, false, true, shared};
        }
        return;
      }
    }
    if (!CGAL::do_intersect(sa, sb)) return;
    Point_2 where = sa.source();
    const auto inter = CGAL::intersection(sa, sb);
    if (inter) {
      if (const Point_2* p = boost::get<Point_2>(&*inter)) where = *p;
      else if (const Segment_2* s = boost::get<Segment_2>(&*inter)) where = s->source();
    }
    const auto o1 = CGAL::orientation(sa.source(), sa.target(), sb.source());
    const auto o2 = CGAL::orientation(sa.source(), sa.target(), sb.target());
    const auto o3 = CGAL::orientation(sb.source(), sb.target(), sa.source());
    const auto o4 = CGAL::orientation(sb.source(), sb.target(), sa.target());
    const bool proper = o1 != CGAL::COLLINEAR && o2 != CGAL::COLLINEAR && o1 != o2 &&
                        o3 != CGAL::COLLINEAR && o4 != CGAL::COLLINEAR && o3 != o4;
    defect = Boundary_defect{true, ea.ring, eb.ring, ea.index, eb.index, proper, false, where};
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), callback);
  return defect;
}

/// Throws the message for a defect found by `find_boundary_defect()`.
inline void throw_boundary_defect(const Boundary_defect& d)
{
  const std::string at = format_point(d.where);
  if (d.ring_a == d.ring_b) {
    const std::string name = ring_name(d.ring_a);
    if (d.backtrack)
      throw invalid_input(name + " self-intersects: its boundary folds back on itself at " + at +
                          " (edges " + std::to_string(d.seg_a + 1) + " and " + std::to_string(d.seg_b + 1) +
                          " overlap)");
    throw invalid_input(name + " self-intersects: edges " + std::to_string(d.seg_a + 1) + " and " +
                        std::to_string(d.seg_b + 1) + " meet at " + at +
                        "; a ring must be a simple polygon");
  }
  const std::string verb = d.crossing ? "crosses" : "touches";
  if (d.ring_a == 0)
    throw invalid_input(ring_name(d.ring_b) + " " + verb + " the outer ring at " + at +
                        "; every hole must lie strictly inside the outer ring");
  throw invalid_input(ring_name(d.ring_a) + " " + verb + " " + ring_name(d.ring_b) + " at " + at +
                      "; holes must be disjoint (merge touching holes into one)");
}

/// With no boundary intersections left, a hole is either wholly inside or wholly
/// outside another ring, so one vertex decides. Bounding boxes filter the pairs.
inline void check_nesting(const std::vector<std::vector<Point_2>>& rings)
{
  auto inside = [](const std::vector<Point_2>& ring, const Point_2& p) {
    return CGAL::bounded_side_2(ring.begin(), ring.end(), p, Kernel()) == CGAL::ON_BOUNDED_SIDE;
  };
  std::vector<CGAL::Bbox_2> boxes;
  for (const auto& r : rings) {
    CGAL::Bbox_2 b = r[0].bbox();
    for (const Point_2& p : r) b += p.bbox();
    boxes.push_back(b);
  }
  for (std::size_t k = 1; k < rings.size(); ++k) {
    if (!inside(rings[0], rings[k][0]))
      throw invalid_input(ring_name(k) + " lies outside the outer ring (its vertex " +
                          format_point(rings[k][0]) + " is not inside); every hole must lie inside the outer ring");
  }
  auto box_inside = [](const CGAL::Bbox_2& a, const CGAL::Bbox_2& b) {
    return a.xmin() >= b.xmin() && a.xmax() <= b.xmax() && a.ymin() >= b.ymin() && a.ymax() <= b.ymax();
  };
  for (std::size_t j = 1; j < rings.size(); ++j) {
    for (std::size_t k = 1; k < rings.size(); ++k) {
      if (k == j || !box_inside(boxes[k], boxes[j])) continue;
      if (inside(rings[j], rings[k][0]))
        throw invalid_input(ring_name(k) + " lies inside " + ring_name(j) +
                            "; nested holes (an island in a lake) are not supported: "
                            "remove the inner ring or mesh the island as its own domain");
    }
  }
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_POLYGON_VALIDATION_H

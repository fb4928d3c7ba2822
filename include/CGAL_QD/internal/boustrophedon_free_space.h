// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_BOUSTROPHEDON_FREE_SPACE_H
#define CGAL_QD_INTERNAL_BOUSTROPHEDON_FREE_SPACE_H

// Where the boustrophedon path can run: the free space at the clearance, which a
// neck narrower than twice the clearance splits into parts. Each part is planned on
// its own (boustrophedon.h joins them by narrow passages) and its rings, pulled out
// onto the true erosion, are its headland loops.

#include <CGAL_QD/internal/boustrophedon_routing.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/create_offset_polygons_from_polygon_with_holes_2.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// A part of the free space: its rings (the offset polygon with holes), its
/// headland loops and its area.
struct Bcd_free_part {
  std::vector<std::vector<Kernel::Point_2>> rings;
  std::vector<std::vector<Vec3d>> loops;
  double area = 0;
};

class Bcd_free_space {
public:
  using P2 = Kernel::Point_2;
  Bcd_free_space(const Bcd_geometry& g, double clearance) : g_(g), clearance_(clearance) { build(); }

  const std::vector<Bcd_free_part>& parts() const { return parts_; }

  /// The part holding p; a point in none of them (the true erosion is rounder than
  /// the mitred offset at reflex corners) goes to the part with the nearest ring.
  std::size_t part_of(const Vec3d& p) const {
    const P2 q(p[0], p[1]);
    auto in_ring = [&](const std::vector<P2>& r) {
      return CGAL::bounded_side_2(r.begin(), r.end(), q, Kernel()) != CGAL::ON_UNBOUNDED_SIDE;
    };
    for (std::size_t k = 0; k < parts_.size(); ++k) {
      const auto& rs = parts_[k].rings;
      if (rs.empty() || !in_ring(rs[0])) continue;
      if (std::none_of(rs.begin() + 1, rs.end(), [&](const std::vector<P2>& h) {
            return CGAL::bounded_side_2(h.begin(), h.end(), q, Kernel()) == CGAL::ON_BOUNDED_SIDE;
          }))
        return k;
    }
    std::size_t best = 0;
    double bd = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < parts_.size(); ++k)
      for (const auto& r : parts_[k].rings)
        for (std::size_t i = 0; i < r.size(); ++i) {
          const Seg3d s{Vec3d{r[i].x(), r[i].y(), 0}, Vec3d{r[(i + 1) % r.size()].x(), r[(i + 1) % r.size()].y(), 0}};
          const double d = sq_dist_point_segment(p, s);
          if (d < bd) { bd = d; best = k; }
        }
    return best;
  }

private:
  /// The parts of the free space at the clearance: CGAL's mitred inward offset of
  /// the domain at c, one polygon with holes a part (mitred, so inside the eroded
  /// domain). Their rings, pulled out onto the true erosion where the mitre cuts
  /// corners, are the headland loops.
  void build() {
    using Polygon = CGAL::Polygon_2<Kernel>;
    // a hair more than c, so that rounding cannot put the loop inside the clearance
    const double c = clearance_ + Bcd_geometry::tol(clearance_);
    auto to_loop = [&](auto begin, auto end) {
      std::vector<Vec3d> l;
      for (auto it = begin; it != end; ++it) {
        const Vec3d v{CGAL::to_double(it->x()), CGAL::to_double(it->y()), 0};
        if (!(c > 0) || g_.point_clear(v, clearance_)) l.push_back(v);
      }
      return c > 0 ? g_.headland_loop(l, c) : l;
    };
    if (!(c > 0)) {  // no clearance: the domain itself, one part
      Bcd_free_part k;
      for (const auto& r : g_.rings()) {
        k.rings.push_back(r);
        k.loops.push_back(to_loop(r.begin(), r.end()));
      }
      parts_.push_back(std::move(k));
      return;
    }
    CGAL::Polygon_with_holes_2<Kernel> pwh(Polygon(g_.rings()[0].begin(), g_.rings()[0].end()));
    for (std::size_t r = 1; r < g_.rings().size(); ++r) pwh.add_hole(Polygon(g_.rings()[r].begin(), g_.rings()[r].end()));
    for (const auto& o : CGAL::create_interior_skeleton_and_offset_polygons_with_holes_2(c, pwh)) {
      Bcd_free_part k;
      k.area = CGAL::to_double(o->outer_boundary().area());
      auto add = [&](const Polygon& poly) {
        k.rings.emplace_back();
        for (auto it = poly.vertices_begin(); it != poly.vertices_end(); ++it)
          k.rings.back().emplace_back(CGAL::to_double(it->x()), CGAL::to_double(it->y()));
        std::vector<Vec3d> l = to_loop(poly.vertices_begin(), poly.vertices_end());
        if (l.size() >= 2) k.loops.push_back(std::move(l));
      };
      add(o->outer_boundary());
      for (auto h = o->holes_begin(); h != o->holes_end(); ++h) {
        add(*h);
        k.area += CGAL::to_double(h->area());  // holes are clockwise: negative area
      }
      parts_.push_back(std::move(k));
    }
  }

  const Bcd_geometry& g_;
  double clearance_;
  std::vector<Bcd_free_part> parts_;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_BOUSTROPHEDON_FREE_SPACE_H

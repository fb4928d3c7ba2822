// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_ISLANDS_H
#define CGAL_QD_ISLANDS_H

/// \file islands.h
/// Small obstacles as islands (DESIGN.md §3b, remedy 3).
///
/// With an SPD C every boundary loop of a planar domain is vertical, so the leaves
/// end perpendicular on every hole: a 2 m pole draws a fan of leaves from the whole
/// field, and the lanes pile into bundles where the leaves converge. An obstacle
/// that is small against the field need not shape the foliation. `split_islands()`
/// keeps the large holes as holes and returns the small ones as *islands*; the
/// domain is then meshed with the islands meshed through (their outlines as
/// constraint edges, `Polygon_meshing_options::constraint_rings`), decomposed as if
/// they were not there, and planned with `Coverage_options::islands`: lanes are cut
/// at the islands' clearance curves and the path goes round them, as field planners
/// do with poles and trees.
///
/// \code
/// Island_split split = split_islands(domain, 0.1 * outer_diameter(domain));
/// Polygon_meshing_options mo;
/// mo.constraint_rings = split.islands;
/// Surface_mesh mesh = mesh_polygon_domain(split.domain, mo);
/// auto S = decompose_surface(mesh);
/// Coverage_options opt;
/// opt.radius = 1.5;
/// opt.islands = split.islands;
/// Coverage_plan plan = plan_coverage_path(S, opt);
/// \endcode

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/polygon_domain.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL_QD {

/// \brief A planar domain split into the holes that shape the foliation and the
/// islands that the path goes round.
struct Island_split {
  Polygon_domain domain;                          ///< the outer ring and the holes kept as holes
  std::vector<std::vector<Point_2>> islands;      ///< the small holes, as given
  std::vector<std::size_t> island_hole;           ///< per island: its index among the input's holes
  std::vector<double> island_diameter;            ///< per island: the largest distance between two of its vertices
};

/// The largest distance between two vertices of a ring.
inline double ring_diameter(const std::vector<Point_2>& ring) {
  double d2 = 0;
  for (std::size_t i = 0; i < ring.size(); ++i)
    for (std::size_t j = i + 1; j < ring.size(); ++j) d2 = std::max(d2, CGAL::to_double(CGAL::squared_distance(ring[i], ring[j])));
  return std::sqrt(d2);
}

/// The diameter of the outer ring of `domain`.
inline double outer_diameter(const Polygon_domain& domain) { return ring_diameter(domain.outer); }

/// \brief Splits the holes of `domain` by size: holes whose diameter is at most
/// `max_island_diameter` become islands, the others stay holes. 0 keeps every hole.
inline Island_split split_islands(const Polygon_domain& domain, double max_island_diameter) {
  if (!(max_island_diameter >= 0) || !std::isfinite(max_island_diameter))
    throw invalid_argument("the island size must be a finite number >= 0 (got " + std::to_string(max_island_diameter) +
                           ")");
  Island_split s;
  s.domain.outer = domain.outer;
  s.domain.projection = domain.projection;
  for (std::size_t k = 0; k < domain.holes.size(); ++k) {
    const double d = ring_diameter(domain.holes[k]);
    if (max_island_diameter > 0 && d <= max_island_diameter) {
      s.islands.push_back(domain.holes[k]);
      s.island_hole.push_back(k);
      s.island_diameter.push_back(d);
    } else {
      s.domain.holes.push_back(domain.holes[k]);
    }
  }
  return s;
}

/// The diameters of the holes of `domain`, in order.
inline std::vector<double> hole_diameters(const Polygon_domain& domain) {
  std::vector<double> d;
  for (const auto& hole : domain.holes) d.push_back(ring_diameter(hole));
  return d;
}

/// The smallest island size that makes every hole an island: the largest hole
/// diameter (0 when there is no hole).
inline double every_hole_island_size(const std::vector<double>& hole_diameters) {
  double d = 0;
  for (double x : hole_diameters) d = std::max(d, x);
  return d;
}
inline double every_hole_island_size(const Polygon_domain& domain) { return every_hole_island_size(hole_diameters(domain)); }

/// \brief The island sizes worth planning with when the user gives none, each
/// giving a different split, smallest first; for a domain whose outer boundary is
/// `outer_diameter` across, with holes `hole_diameters` across.
///
/// - A tenth of the outer diameter: the small obstacles are islands, the big holes
///   shape the foliation. On an annulus this keeps the rings that wrap round the
///   hole, with no turn.
/// - Every hole an island: the foliation is the outer boundary's alone and the holes
///   only cut the lanes. This wins wherever big holes would draw fans of converging
///   leaves (a square with three round holes: 1.59 -> 1.23 x the lower bound).
///
/// Neither wins everywhere, so the caller plans with each and keeps the better path
/// (the `cgal_qd plan` default, polygons and meshes: `mesh_islands.h`).
///
/// Holes more than `largest_fraction` of the outer diameter across stay holes in the
/// second split: on a mesh, a hole as wide as the outer loop is the other end of a
/// tube (a blade, a hull), and filling it makes a cap unlike the surface.
inline std::vector<double> automatic_island_sizes(double outer_diameter, const std::vector<double>& hole_diameters,
                                                  double largest_fraction = 1) {
  std::vector<double> sizes{0.1 * outer_diameter};
  double all = 0;
  for (double d : hole_diameters)
    if (d <= largest_fraction * outer_diameter) all = std::max(all, d);
  const auto islands_at = [&](double size) {
    return std::count_if(hole_diameters.begin(), hole_diameters.end(), [size](double d) { return d <= size; });
  };
  // the splits are nested (a threshold on the diameter): the same count, the same split
  if (all > sizes[0] && islands_at(all) != islands_at(sizes[0])) sizes.push_back(all);
  return sizes;
}
inline std::vector<double> automatic_island_sizes(const Polygon_domain& domain) {
  return automatic_island_sizes(outer_diameter(domain), hole_diameters(domain));
}

} // namespace CGAL_QD

#endif // CGAL_QD_ISLANDS_H

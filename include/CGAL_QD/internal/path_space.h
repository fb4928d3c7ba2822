// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_PATH_SPACE_H
#define CGAL_QD_INTERNAL_PATH_SPACE_H

// The space a plan's path runs in: the free space (the decomposed mesh without its
// islands), the distance to its boundary, its clearance curves and the routers on it.
// Built once per plan and shared by every lane direction and layout the plan tries
// (up to eight assemblies in the automatic mode): building them is linear in the mesh,
// but it was a third of the path stage on the fields when each assembly built its own.

#include <CGAL_QD/internal/clearance_curves.h>
#include <CGAL_QD/internal/free_space.h>
#include <CGAL_QD/internal/path_routing.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

namespace CGAL_QD {
namespace internal {

class Path_space {
public:
  /// `decomposed`: the mesh the lanes are traced on; `c`: the clearance; `delta`: the
  /// tool radius (the distance is exact up to where the lane spacing looks, c + 2 delta).
  Path_space(const std::shared_ptr<const Mesh_arrays>& decomposed, const std::vector<std::vector<Point_2>>& islands,
             const std::vector<std::size_t>& island_faces, double c, double delta)
      : free_space_(make_free_space(decomposed, islands, island_faces)),
        dist_(*free_space_.arrays,
              std::max(2 * std::max(c, delta), c + 2 * delta) + free_space_.arrays->mean_edge_length),
        curves_(*free_space_.arrays, dist_, c), router_(*free_space_.arrays, dist_, c * (1 - 1e-9)), c_(c) {}

  Path_space(const Path_space&) = delete;
  Path_space& operator=(const Path_space&) = delete;

  const Free_space& free_space() const { return free_space_; }
  const Mesh_arrays& mesh() const { return *free_space_.arrays; }
  const Boundary_distance& distance() const { return dist_; }
  const Clearance_curves& clearance_curves() const { return curves_; }
  double clearance() const { return c_; }

  /// Routes through the vertices that keep the clearance. A router keeps its search
  /// state between queries, so a plan's assemblies use it one after the other.
  Mesh_router& router() { return router_; }
  /// Routes through necks narrower than twice the clearance, built the first time a
  /// move finds no route keeping it.
  Mesh_router& narrow_router() {
    if (!narrow_router_) narrow_router_.emplace(mesh(), dist_, c_, true);
    return *narrow_router_;
  }

private:
  Free_space free_space_;
  Boundary_distance dist_;
  Clearance_curves curves_;
  Mesh_router router_;
  std::optional<Mesh_router> narrow_router_;
  double c_;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_PATH_SPACE_H

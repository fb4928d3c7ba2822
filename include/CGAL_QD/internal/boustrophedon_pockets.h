// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_BOUSTROPHEDON_POCKETS_H
#define CGAL_QD_INTERNAL_BOUSTROPHEDON_POCKETS_H

// The boustrophedon planner's safety net. The headland sweeps up to c + δ from the
// boundary and the lattice lanes the rest, but where a bump of the boundary clips a
// lattice lane while the lane beside it runs on farther than c + 2δ from the
// boundary, a sliver between the two sweeps is left. Points of the band c … c + 3δ
// from the boundary (where lanes end) that keep the clearance and lie farther than δ
// from the path are gathered into pockets (within 0.75 δ of each other); the planner
// drives each pocket as a chain through its points along its main axis.

#include <CGAL_QD/internal/boustrophedon_routing.h>
#include <CGAL_QD/internal/segment_proximity.h>
#include <CGAL_QD/internal/union_find.h>
#include <CGAL_QD/path.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// The pockets of the band along the boundary of `g` that `path` (planar, z = 0)
/// leaves farther than δ from it, each as a chain of points δ/2 or more apart along
/// its main axis.
inline std::vector<std::vector<Vec3d>> bcd_missed_pockets(const Bcd_geometry& g, const Coverage_path& path,
                                                          double delta, double clearance) {
  if (path.points.size() < 2) return {};
  std::vector<Seg3d> segs;
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    const Point_3& a = path.points[i];
    const Point_3& b = path.points[i + 1];
    segs.push_back({Vec3d{a.x(), a.y(), 0}, Vec3d{b.x(), b.y(), 0}});
  }
  const double reach = delta * (1 + 5e-3);
  const Segment_grid near_path(segs, std::max(2 * reach, g.extent() / 4096), reach, g.box());
  auto covered = [&](const Vec3d& q) {
    bool hit = false;
    near_path.for_each_candidate(q, [&](std::uint32_t id) {
      if (!hit && sq_dist_point_segment(q, segs[id]) <= reach * reach) hit = true;
    });
    return hit;
  };
  // the band, sampled every δ/3 along each edge and δ/4 across it
  std::vector<Vec3d> missed;
  const double step = delta / 3;
  for (const Seg3d& e : g.edges()) {
    const Vec3d d = sub3(e.b, e.a);
    const double len = norm3(d);
    if (!(len > 0)) continue;
    const Vec3d n{-d[1] / len, d[0] / len, 0};
    const std::size_t m = std::min<std::size_t>(1u << 16, std::size_t(std::ceil(len / step)));
    for (std::size_t i = 0; i <= m; ++i)
      for (int j = 0; j <= 8; ++j)
        for (const double side : {-1.0, 1.0}) {
          const double o = side * (clearance + delta * (1 + 0.25 * j));
          const Vec3d q = lerp3(e.a, e.b, double(i) / double(m));
          const Vec3d p{q[0] + o * n[0], q[1] + o * n[1], 0};
          if (!covered(p) && g.point_clear(p, clearance)) missed.push_back(p);
        }
  }
  if (missed.empty()) return {};
  // pockets: points within 0.75 δ of each other (union-find over a hash grid)
  const double link = 0.75 * delta;
  Union_find pockets(missed.size());
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::size_t>> cells;
  auto key = [&](const Vec3d& p) {
    return std::make_pair(std::int64_t(std::floor(p[0] / link)), std::int64_t(std::floor(p[1] / link)));
  };
  for (std::size_t i = 0; i < missed.size(); ++i) cells[key(missed[i])].push_back(i);
  for (std::size_t i = 0; i < missed.size(); ++i) {
    const auto [kx, ky] = key(missed[i]);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find({kx + dx, ky + dy});
        if (it == cells.end()) continue;
        for (std::size_t j : it->second)
          if (norm3(sub3(missed[i], missed[j])) <= link) pockets.unite(i, j);
      }
  }
  std::map<std::size_t, std::vector<Vec3d>> by_root;
  for (std::size_t i = 0; i < missed.size(); ++i) by_root[pockets.find(i)].push_back(missed[i]);
  // each pocket a chain along its main axis, a point kept where the chain so far
  // is farther than δ/2 from it
  std::vector<std::vector<Vec3d>> chains;
  for (auto& [root, pts] : by_root) {
    double mx = 0, my = 0;
    for (const Vec3d& p : pts) { mx += p[0]; my += p[1]; }
    mx /= double(pts.size());
    my /= double(pts.size());
    double sxx = 0, sxy = 0, syy = 0;
    for (const Vec3d& p : pts) {
      sxx += (p[0] - mx) * (p[0] - mx);
      sxy += (p[0] - mx) * (p[1] - my);
      syy += (p[1] - my) * (p[1] - my);
    }
    const double th = 0.5 * std::atan2(2 * sxy, sxx - syy);
    const double ux = std::cos(th), uy = std::sin(th);
    std::sort(pts.begin(), pts.end(), [&](const Vec3d& a, const Vec3d& b) {
      return a[0] * ux + a[1] * uy < b[0] * ux + b[1] * uy;
    });
    std::vector<Vec3d> chain;
    for (const Vec3d& p : pts)
      if (chain.empty() || norm3(sub3(p, chain.back())) > 0.5 * delta) chain.push_back(p);
    chains.push_back(std::move(chain));
  }
  return chains;
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_BOUSTROPHEDON_POCKETS_H

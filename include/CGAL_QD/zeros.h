// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_ZEROS_H
#define CGAL_QD_ZEROS_H

/// \file zeros.h
/// Fifth stage: the zeros of a per-face field (a quadratic differential Phi, or a
/// one-form), with their order.
///
/// Two independent tests, which must agree on parity:
/// * sign monodromy: sqrt(Phi) is compared across each interior edge through the
///   value dxi = sqrt(Phi)(e) of the shared edge in both faces (frame independent);
///   an odd number of sign flips around a vertex makes it a branch point.
/// * winding (the paper's angle-sum test, Algorithm 4, made frame independent): the
///   argument of Phi(e, e) is followed around the fan; within a face it turns by
///   twice the corner angle, across an edge by the jump between the two faces. The
///   total is 2 pi (k + 2) for a zero of order k (the loop of values closes, so the
///   total is an exact multiple of 2 pi on curved vertices too).
///
/// Corner artefacts (DESIGN.md §3): at a polygon corner of angle alpha, Phi behaves
/// like z^(2 pi / alpha - 2) and the discrete field shows spurious zeros in the first
/// rings next to the corner. A corner is not a zero in the conformal sense. The
/// artefacts are told from real zeros that happen to lie near a corner by the index of
/// the boundary vertices: the winding of Phi(e, e) over the half fan of a boundary
/// vertex is pi (k_b + p), and summed over the whole mesh the indices obey exactly
///   sum_interior k + 1/2 sum_boundary k_b = -p chi   (2h - 2 for Phi on a planar
///   domain with h holes),
/// because every face contributes p pi and the jumps across interior edges cancel. A
/// corner whose spurious zeros are an artefact carries the opposite boundary index
/// (k_b = -2 at a convex corner with one spurious simple zero next to it), so each
/// boundary vertex of index k_b cancels |k_b| / 2 of order of the nearest interior
/// candidates of the other sign within `corner_rings` rings; a candidate near a
/// corner whose boundary index is 0 is a real zero and is kept.

#include <CGAL_QD/internal/mesh_arrays.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <deque>
#include <vector>

namespace CGAL_QD {

struct Zero {
  int vertex = -1; ///< index in the mesh arrays
  int order = 0;   ///< k: Phi ~ z^k dz^2 (a simple zero has order 1 and k+2 = 3 prongs)
  bool monodromy_odd = false;
};

struct Zero_options {
  /// power of the field: 2 for a quadratic differential, 1 for a one-form
  int power = 2;
  /// how far (in rings of edges) a boundary vertex of nonzero index cancels interior candidates
  int corner_rings = 2;
  int dipole_rings = 3;
};

struct Zeros {
  std::vector<Zero> zeros;
  std::vector<Zero> corner_artefacts; ///< discarded: cancelled by the index of a nearby boundary vertex
  /// Discarded: vertices of negative index (a holomorphic field has no poles) together
  /// with the nearby zeros whose orders they cancel, a discretization dipole of total
  /// index 0 seen on poor meshes (many obtuse triangles).
  std::vector<Zero> dipole_artefacts;
  /// Discarded: vertices of odd monodromy but winding 0 (seen next to corners where the
  /// field is poorly resolved). Order 0 is no zero; they stay branch points of the
  /// discrete square root, so the cut of the natural coordinates still passes them.
  std::vector<Zero> parity_artefacts;
  std::size_t parity_mismatches = 0;  ///< vertices where monodromy and winding disagree
  int total_order() const {
    int s = 0;
    for (const Zero& z : zeros) s += z.order;
    return s;
  }
};

namespace internal {

/// Value of the field (power p) on the oriented edge vector e of face f.
inline Complex edge_value(const Mesh_arrays& A, const std::vector<Complex>& field, int f, const Vec3& e, int p) {
  Complex c = A.in_frame(f, e);
  return p == 2 ? field[f] * c * c : field[f] * c;
}

/// Index k_b of a boundary vertex: the winding of field(e, e) over its half fan is
/// pi (k_b + p); 0 on a regular point of a vertical or horizontal boundary. Returns 0
/// where the field vanishes on the fan (no direction to follow).
inline int boundary_index(const Mesh_arrays& A, const std::vector<Complex>& field, int v, int p) {
  const Vertex_fan fan = vertex_fan(A, v);
  const int n = int(fan.faces.size());
  if (n == 0 || fan.closed) return 0;
  double winding = 0;
  for (int i = 0; i < n; ++i) {
    const int f = fan.faces[i], k = corner_of(A, f, v);
    winding += p * corner_angle(A, f, k);
    if (i + 1 == n) break;
    const Vec3 e = A.position[A.corner[f][(k + 2) % 3]] - A.position[v]; // shared with the next face
    const Complex qf = edge_value(A, field, f, e, p), qg = edge_value(A, field, fan.faces[i + 1], e, p);
    if (std::abs(qf) == 0 || std::abs(qg) == 0) return 0;
    winding += std::arg(qg / qf);
  }
  return int(std::lround(winding / M_PI)) - p;
}

/// Breadth-first ring distance from `source`, up to `rings`; -1 beyond.
inline std::vector<std::pair<int, int>> vertices_within_rings(const Mesh_arrays& A, int source, int rings) {
  std::vector<std::pair<int, int>> found{{source, 0}};
  std::vector<int> frontier{source}, next;
  std::vector<int> seen{source};
  for (int r = 1; r <= rings; ++r) {
    next.clear();
    for (int v : frontier)
      for (int f : A.vertex_faces[v])
        for (int j = 0; j < 3; ++j) {
          const int w = A.corner[f][j];
          if (std::find(seen.begin(), seen.end(), w) != seen.end()) continue;
          seen.push_back(w);
          next.push_back(w);
          found.push_back({w, r});
        }
    frontier.swap(next);
  }
  return found;
}

/// Moves to `corner_artefacts` the candidates whose index is cancelled by the index of
/// a nearby boundary vertex (nearest first), so that what remains near a corner is
/// what the corner does not account for.
inline void cancel_corner_indices(const Mesh_arrays& A, const std::vector<Complex>& field, int p, int rings,
                                  Zeros& Z) {
  if (rings < 0 || Z.zeros.empty()) return;
  std::vector<int> candidate_at(A.num_vertices(), -1);
  for (std::size_t i = 0; i < Z.zeros.size(); ++i) candidate_at[Z.zeros[i].vertex] = int(i);
  std::vector<char> gone(Z.zeros.size(), 0);
  for (int v = 0; v < A.num_vertices(); ++v) {
    if (!A.on_border[v]) continue;
    const int kb = boundary_index(A, field, v, p);
    // the corner's share of the total index is kb / 2; it cancels candidates of the other sign
    int remaining = std::abs(kb) / 2;
    if (remaining == 0) continue;
    const int sign = kb < 0 ? +1 : -1;
    for (const auto& [w, r] : vertices_within_rings(A, v, rings)) {
      const int i = candidate_at[w];
      if (i < 0 || gone[i] || Z.zeros[i].order * sign <= 0 || std::abs(Z.zeros[i].order) > remaining) continue;
      remaining -= std::abs(Z.zeros[i].order);
      gone[i] = 1;
      if (remaining == 0) break;
    }
  }
  std::vector<Zero> kept;
  for (std::size_t i = 0; i < Z.zeros.size(); ++i) (gone[i] ? Z.corner_artefacts : kept).push_back(Z.zeros[i]);
  Z.zeros.swap(kept);
}

/// Vertices within `rings` edges of a marked vertex.
inline std::vector<char> ring_neighbourhood(const Mesh_arrays& A, const std::vector<char>& seed, int rings) {
  std::vector<int> depth(A.num_vertices(), -1);
  std::deque<int> q;
  for (int v = 0; v < A.num_vertices(); ++v)
    if (seed[v]) { depth[v] = 0; q.push_back(v); }
  std::vector<std::vector<int>> adj(A.num_vertices());
  for (const auto& e : A.edge_vertices) { adj[e[0]].push_back(e[1]); adj[e[1]].push_back(e[0]); }
  while (!q.empty()) {
    int v = q.front(); q.pop_front();
    if (depth[v] >= rings) continue;
    for (int w : adj[v])
      if (depth[w] < 0) { depth[w] = depth[v] + 1; q.push_back(w); }
  }
  std::vector<char> in(A.num_vertices(), 0);
  for (int v = 0; v < A.num_vertices(); ++v) in[v] = depth[v] >= 0;
  return in;
}

/// Removes each negative-index vertex with the nearest positive zeros (within
/// `rings` edges) that cancel its index. When they overshoot (a vertex of index -1
/// next to one of index +2: a simple zero split over two vertices), the net order
/// stays a zero, at the vertex of the cluster whose monodromy has the net order's
/// parity, so that the kept zero is where the discrete square root branches.
inline void cancel_dipoles(const Mesh_arrays& A, Zeros& Z, int rings) {
  for (;;) {
    auto neg = std::find_if(Z.zeros.begin(), Z.zeros.end(), [](const Zero& z) { return z.order < 0; });
    if (neg == Z.zeros.end()) return;
    std::vector<Zero> cluster{*neg};
    Z.zeros.erase(neg);
    std::vector<char> seed(A.num_vertices(), 0);
    seed[cluster[0].vertex] = 1;
    std::vector<char> near = ring_neighbourhood(A, seed, rings);
    int net = cluster[0].order;
    for (auto it = Z.zeros.begin(); it != Z.zeros.end() && net < 0;) {
      if (near[it->vertex] && it->order > 0) {
        net += it->order;
        cluster.push_back(*it);
        it = Z.zeros.erase(it);
      } else {
        ++it;
      }
    }
    if (net > 0) {
      const bool odd = net % 2 != 0;
      auto keep = std::find_if(cluster.begin(), cluster.end(), [&](const Zero& z) { return z.monodromy_odd == odd; });
      if (keep == cluster.end()) keep = cluster.end() - 1;
      Zero z = *keep;
      z.order = net;
      z.monodromy_odd = odd;
      cluster.erase(keep);
      Z.zeros.push_back(z);
    }
    Z.dipole_artefacts.insert(Z.dipole_artefacts.end(), cluster.begin(), cluster.end());
  }
}

} // namespace internal

/// Principal square root of Phi per face (the sign is chosen later, on a cut mesh).
inline std::vector<std::complex<double>> principal_sqrt(const std::vector<std::complex<double>>& phi) {
  std::vector<std::complex<double>> s(phi.size());
  for (std::size_t f = 0; f < phi.size(); ++f) s[f] = std::sqrt(phi[f]);
  return s;
}

/// \brief Finds the zeros of a per-face field (DESIGN.md §3). Interior vertices only:
/// with vertical or horizontal boundaries the zeros are interior.
inline Zeros find_zeros(const internal::Mesh_arrays& A, const std::vector<std::complex<double>>& field,
                        const Zero_options& opt = {}) {
  using namespace internal;
  Zeros Z;
  const int p = opt.power;
  std::vector<Complex> root = p == 2 ? principal_sqrt(field) : field;
  for (int v = 0; v < A.num_vertices(); ++v) {
    if (A.on_border[v]) continue;
    Vertex_fan fan = vertex_fan(A, v);
    const int n = int(fan.faces.size());
    if (n < 3 || !fan.closed) continue;
    double jumps = 0, angle_sum = 0;
    int flips = 0;
    bool zero_field = false;
    for (int i = 0; i < n; ++i) {
      int f = fan.faces[i], g = fan.faces[(i + 1) % n];
      int k = corner_of(A, f, v);
      angle_sum += corner_angle(A, f, k);
      Vec3 e = A.position[A.corner[f][(k + 2) % 3]] - A.position[v]; // edge shared with g
      Complex qf = edge_value(A, field, f, e, p), qg = edge_value(A, field, g, e, p);
      if (std::abs(qf) == 0 || std::abs(qg) == 0) { zero_field = true; break; }
      jumps += std::arg(qg / qf);
      if (p == 2) {
        Complex rf = edge_value(A, root, f, e, 1), rg = edge_value(A, root, g, e, 1);
        if ((rf * std::conj(rg)).real() < 0) ++flips;
      }
    }
    if (zero_field) continue;
    // arg field(e, e) turns by p * (corner angle) inside each face and by the jump
    // across each edge; around the closed fan the total is exactly 2 pi N, and N = k + p.
    double w = (jumps + p * angle_sum) / (2 * M_PI) - p;
    int order = int(std::lround(w));
    bool odd = p == 2 ? (flips % 2 == 1) : false;
    if (p == 2 && (order % 2 != 0) != odd) ++Z.parity_mismatches;
    if (order == 0 && !odd) continue;
    Zero z;
    z.vertex = v;
    z.order = order;
    z.monodromy_odd = odd;
    (order == 0 ? Z.parity_artefacts : Z.zeros).push_back(z);
  }
  cancel_corner_indices(A, field, p, opt.corner_rings, Z);
  cancel_dipoles(A, Z, opt.dipole_rings);
  return Z;
}

} // namespace CGAL_QD

#endif // CGAL_QD_ZEROS_H

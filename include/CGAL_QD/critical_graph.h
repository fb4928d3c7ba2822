// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_CRITICAL_GRAPH_H
#define CGAL_QD_CRITICAL_GRAPH_H

/// \file critical_graph.h
/// Seventh stage: the critical trajectories (paper Algorithm 5). From each zero of
/// order k, the k + 2 prongs are the faces of its fan whose opposite edge straddles
/// the zero's level of h = Im xi; each is traced as an exact level set until it
/// reaches the boundary, a zero, or closes. Every trace is bounded.

#include <CGAL_QD/internal/level_set_tracer.h>
#include <CGAL_QD/natural_coordinates.h>
#include <CGAL_QD/zeros.h>

#include <vector>

namespace CGAL_QD {

struct Critical_trajectory {
  int zero = -1;     ///< index into Critical_graph::zeros
  Leaf leaf;         ///< starts at the zero's vertex
};

struct Critical_graph {
  std::vector<Zero> zeros;
  std::vector<Critical_trajectory> trajectories;
  std::vector<int> prongs_per_zero;
  std::size_t unfinished = 0; ///< traces that hit the step bound or got stuck
};

struct Critical_graph_options {
  double max_length = 0; ///< 0: unbounded (the step bound 4 F + 100 still applies)
  /// A critical leaf ends at a zero it passes within this distance of (negative: a
  /// quarter of the mean edge length). Connections between distinct zeros are generic
  /// for Strebel differentials (every leaf closes) and exceptional otherwise, where a
  /// prong passing near another zero must go on; a prong coming back to its own zero
  /// (a loop around a horizontal boundary) ends there in both cases.
  double snap_distance = -1;
  bool closed_leaves_expected = false;
  /// Whether a prong can come back to its own zero: only round a horizontal boundary
  /// loop, which a positive-definite C never makes (every loop is vertical). Then a
  /// prong passing near its own zero goes on (measured: on random domains with many
  /// holes, one prong in a few hundred passed within the snap distance of its zero
  /// and two cells merged).
  bool prongs_may_return = true;
};

inline Critical_graph trace_critical_graph(const internal::Mesh_arrays& A, const Natural_coordinates& N,
                                           const Zeros& Z, const Critical_graph_options& opt = {}) {
  using namespace internal;
  Critical_graph G;
  G.zeros = Z.zeros;
  std::vector<char> is_zero(A.num_vertices(), 0);
  for (const Zero& z : Z.zeros) is_zero[z.vertex] = 1;
  Level_set_tracer tracer(A, N, is_zero);
  tracer.max_length = opt.max_length;
  tracer.snap_distance = opt.snap_distance >= 0 ? opt.snap_distance : 0.25 * A.mean_edge_length;
  for (std::size_t zi = 0; zi < G.zeros.size(); ++zi) {
    const int v = G.zeros[zi].vertex;
    if (!opt.closed_leaves_expected) tracer.only_zero = v;
    tracer.snap_to_zeros = opt.closed_leaves_expected || opt.prongs_may_return;
    int prongs = 0;
    for (int f : A.vertex_faces[v]) {
      int k = corner_of(A, f, v);
      double L = N.h_at(f, k);
      int j = (k + 1) % 3; // the edge opposite the zero
      bool a = Level_set_tracer::above(N.h_at(f, j), L), b = Level_set_tracer::above(N.h_at(f, (j + 1) % 3), L);
      if (a == b) continue;
      ++prongs;
      Critical_trajectory T;
      T.zero = int(zi);
      double t = tracer.crossing(f, j, L);
      Vec3 q = tracer.point_on_edge(f, j, t);
      T.leaf.points = {A.position[v], q};
      T.leaf.segments.push_back({f, L, -1, j, 0, t, k, -1});
      T.leaf.length = (q - A.position[v]).norm();
      tracer.continue_leaf(T.leaf, f, j, t, L);
      if (T.leaf.end == Leaf_end::closed) { // one turn round a horizontal loop, back to its zero
        T.leaf.end = Leaf_end::zero;
        T.leaf.end_zero = v;
        T.leaf.points.push_back(A.position[v]);
      }
      if (T.leaf.end == Leaf_end::bound_reached || T.leaf.end == Leaf_end::stuck) ++G.unfinished;
      G.trajectories.push_back(std::move(T));
    }
    G.prongs_per_zero.push_back(prongs);
  }
  return G;
}

} // namespace CGAL_QD

#endif // CGAL_QD_CRITICAL_GRAPH_H

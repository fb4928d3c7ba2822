// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_NATURAL_COORDINATES_H
#define CGAL_QD_NATURAL_COORDINATES_H

/// \file natural_coordinates.h
/// Sixth stage: the natural coordinate xi = int sqrt(Phi) as a piecewise-linear map
/// on a cut mesh (DESIGN.md §3, "Natural coordinates and trajectories").
///
/// The mesh is cut so that sqrt(Phi) has one sign and xi one value per corner: each
/// odd zero and each non-outer boundary loop is joined to the outer loop by a
/// shortest path (closed surfaces: the 2g tree-cotree generator loops, plus paths from
/// odd zeros). On the cut mesh a face's sign is aligned with its neighbours by BFS,
/// and h = Im xi, r = Re xi are the least-squares piecewise-linear fits of the target
/// gradients (one factorization, two right-hand sides; the normal matrix is the
/// cotangent Laplacian of the cut mesh).
///
/// Across the cut the two sheets are related by xi' = +-xi + c. We do not impose it:
/// a leaf that crosses the cut continues from the exact crossing point on the other
/// sheet, so leaves stay continuous and, being level sets of one linear function in
/// every face, never cross. The report gives the mismatch along the cut.

#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/harmonic_one_forms.h>
#include <CGAL_QD/internal/boundary_loops.h>
#include <CGAL_QD/internal/mesh_arrays.h>
#include <CGAL_QD/internal/union_find.h>
#include <CGAL_QD/zeros.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <deque>
#include <limits>
#include <numeric>
#include <queue>
#include <vector>

namespace CGAL_QD {

struct Natural_coordinates {
  std::vector<char> cut_edge;                 ///< per edge
  std::vector<std::complex<double>> root;      ///< sqrt(Phi) per face, sign aligned on the cut mesh
  std::vector<std::array<int, 3>> wedge;       ///< per face corner: wedge (vertex copy of the cut mesh)
  int num_wedges = 0;
  std::vector<double> h, r;                    ///< per wedge: Im xi and Re xi
  double relative_residual = 0;                ///< relative L2 misfit of grad h
  double cut_mismatch = 0;                     ///< max over cut edges of |jump variation| / range of h
  std::size_t sign_violations = 0;             ///< non-cut edges where the aligned signs still disagree

  double h_at(int f, int k) const { return h[wedge[f][k]]; }
  double r_at(int f, int k) const { return r[wedge[f][k]]; }
  std::array<double, 3> h_face(int f) const { return {h_at(f, 0), h_at(f, 1), h_at(f, 2)}; }
  /// Gradient of Im xi in face f implied by the aligned root: Im(s) e1 + Re(s) e2.
};

namespace internal {

inline Vec3 target_gradient_im(const Mesh_arrays& A, int f, std::complex<double> s) {
  return s.imag() * A.e1[f] + s.real() * A.e2[f];
}
inline Vec3 target_gradient_re(const Mesh_arrays& A, int f, std::complex<double> s) {
  return s.real() * A.e1[f] - s.imag() * A.e2[f];
}

/// The wedge values whose gradient is `gradient(f)` on every face f, when the field is
/// the gradient of one (the flat differential's is constant): integrated along the
/// faces of each component of the cut mesh from its `pinned` wedge (set to 0), each
/// face's corners checked against its gradient to within 1e-9 of the field's largest
/// change across the mesh. Such values make the
/// least-squares misfit 0: they are the system's solution, found without a
/// factorization. False (and `x` unspecified) when the field is not a gradient.
template <class Gradient>
bool integrate_exact_gradient(const Mesh_arrays& A, const Natural_coordinates& N, const std::vector<char>& pinned,
                              Gradient&& gradient, std::vector<double>& x) {
  const int nf = A.num_faces();
  std::vector<Vec3> g(nf);
  double steepest = 0;
  for (int f = 0; f < nf; ++f) {
    g[f] = gradient(f);
    steepest = std::max(steepest, g[f].norm());
  }
  const std::array<double, 6> box = bounding_box(A);
  const double diameter = std::hypot(box[3] - box[0], box[4] - box[1], box[5] - box[2]);
  const double tol = 1e-9 * steepest * diameter;
  if (!(tol > 0) || !std::isfinite(tol)) return false;
  x.assign(std::size_t(N.num_wedges), 0.0);
  std::vector<char> known(std::size_t(N.num_wedges), 0), done(std::size_t(nf), 0);
  std::vector<int> queue;
  for (int f0 = 0; f0 < nf; ++f0) {
    if (done[f0]) continue;
    // (a component's values are fixed up to a constant: its pinned wedge's is 0 below)
    known[N.wedge[f0][0]] = 1;
    queue.assign(1, f0);
    done[f0] = 1;
    std::vector<int> component;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int f = queue[head];
      component.push_back(f);
      int ref = -1;
      for (int k = 0; k < 3 && ref < 0; ++k)
        if (known[N.wedge[f][k]]) ref = k;
      if (ref < 0) return false; // (reached across an edge: cannot happen)
      const Vec3& p = A.position[A.corner[f][ref]];
      const double value = x[N.wedge[f][ref]];
      for (int k = 0; k < 3; ++k) {
        const int w = N.wedge[f][k];
        const double v = value + g[f].dot(A.position[A.corner[f][k]] - p);
        if (!known[w]) { x[w] = v; known[w] = 1; }
        else if (!(std::abs(x[w] - v) <= tol)) return false;
      }
      for (int j = 0; j < 3; ++j) {
        const int h = A.neighbor[f][j];
        if (h < 0 || done[h] || N.cut_edge[A.edge_id[f][j]]) continue;
        done[h] = 1;
        queue.push_back(h);
      }
    }
    double shift = 0;
    for (int f : component)
      for (int k = 0; k < 3; ++k)
        if (pinned[N.wedge[f][k]]) shift = x[N.wedge[f][k]];
    for (int f : component)
      for (int k = 0; k < 3; ++k) {
        const int w = N.wedge[f][k];
        if (known[w] == 1) { x[w] -= shift; known[w] = 2; } // (once: wedges are shared)
      }
  }
  return true;
}

/// Marks the edges of shortest paths (Dijkstra, multi-source) from `starts` to `targets`.
inline void cut_paths(const Mesh_arrays& A, const std::vector<double>& edge_cost, const std::vector<int>& targets,
                      const std::vector<int>& starts, std::vector<char>& cut) {
  const int n = A.num_vertices();
  std::vector<std::vector<std::pair<int, int>>> adj(n);
  for (int e = 0; e < A.num_edges(); ++e) {
    adj[A.edge_vertices[e][0]].push_back({A.edge_vertices[e][1], e});
    adj[A.edge_vertices[e][1]].push_back({A.edge_vertices[e][0], e});
  }
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> pred_edge(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  for (int t : targets) { dist[t] = 0; pq.push({0, t}); }
  while (!pq.empty()) {
    auto [d, v] = pq.top(); pq.pop();
    if (d > dist[v]) continue;
    for (auto [w, e] : adj[v]) {
      bool border = A.edge_faces[e][0] < 0 || A.edge_faces[e][1] < 0;
      // travelling along a boundary costs (almost) nothing: it is already a cut
      double len = border ? 1e-9 * A.mean_edge_length : edge_cost[e];
      if (d + len < dist[w]) { dist[w] = d + len; pred_edge[w] = e; pq.push({dist[w], w}); }
    }
  }
  for (int s : starts) {
    int v = s;
    for (int guard = 0; guard < n && pred_edge[v] >= 0 && dist[v] > 0; ++guard) {
      int e = pred_edge[v];
      if (A.edge_faces[e][0] >= 0 && A.edge_faces[e][1] >= 0) cut[e] = 1;
      v = A.edge_vertices[e][0] == v ? A.edge_vertices[e][1] : A.edge_vertices[e][0];
    }
  }
}

} // namespace internal

namespace internal {

/// The level of h through each zero, made to show the zero's k + 2 prongs.
///
/// The least-squares h does not impose the transition h' = +-h + c of the cut, so the
/// value at a branch point is a compromise between the sheets, off by up to the cut
/// mismatch; measured on domains with many holes, a third of the zeros then had one
/// prong instead of three (their fan looked like a regular vertex) and cells merged.
/// A zero's k + 2 prongs are the faces of its fan whose opposite edge straddles the
/// zero's level, so the level is moved (one common offset for all wedges of the zero)
/// to the value nearest the fitted one at which exactly k + 2 faces straddle it. This
/// changes h only inside the fan; every leaf stays a level set of one PL function.
inline void settle_zero_levels(const Mesh_arrays& A, const Zeros& zeros, Natural_coordinates& N) {
  for (const Zero& z : zeros.zeros) {
    const std::vector<int>& fan = A.vertex_faces[z.vertex];
    std::vector<double> offsets; // opposite-edge values relative to the zero's own value in each face
    for (int f : fan) {
      const int k = corner_of(A, f, z.vertex);
      for (int j : {(k + 1) % 3, (k + 2) % 3}) offsets.push_back(N.h_at(f, j) - N.h_at(f, k));
    }
    // "above" as the level-set tracer decides it (a value equal to the level is above)
    auto above = [](double v, double L) { return v >= L; };
    auto straddles = [&](double delta) {
      int n = 0;
      for (int f : fan) {
        const int k = corner_of(A, f, z.vertex);
        const double L = N.h_at(f, k) + delta;
        n += above(N.h_at(f, (k + 1) % 3), L) != above(N.h_at(f, (k + 2) % 3), L);
      }
      return n;
    };
    const int wanted = z.order + 2;
    if (straddles(0) == wanted) continue;
    std::sort(offsets.begin(), offsets.end());
    double best = 0;
    bool found = false;
    for (std::size_t i = 0; i + 1 < offsets.size(); ++i) {
      if (!(offsets[i + 1] > offsets[i])) continue;
      const double delta = 0.5 * (offsets[i] + offsets[i + 1]);
      if (straddles(delta) == wanted && (!found || std::abs(delta) < std::abs(best))) { best = delta; found = true; }
    }
    if (!found) continue;
    std::vector<int> moved;
    for (int f : fan) {
      const int w = N.wedge[f][corner_of(A, f, z.vertex)];
      if (std::find(moved.begin(), moved.end(), w) != moved.end()) continue;
      moved.push_back(w);
      N.h[w] += best;
    }
  }
}
} // namespace internal

namespace internal {

/// Makes the cut leave each zero in a vertical direction of Phi, between its prongs.
///
/// A prong is a direction e with Phi(e, e) > 0. A cut edge that leaves the zero close
/// to one puts that prong on the seam between the two sheets, where the straddle test
/// of the critical graph cannot see it (measured: a zero with one prong instead of
/// three on random domains, and two cells merged). The cost of the edges at a zero is
/// raised by up to 11 times towards the prong directions (1 + 5 (1 + cos arg
/// Phi(e, e)), 1 in the vertical directions), so the shortest cut path takes a
/// vertical edge when one is nearly as short.
inline void steer_cuts_away_from_prongs(const Mesh_arrays& A, const std::vector<std::complex<double>>& phi,
                                        const Zeros& zeros, std::vector<double>& edge_cost) {
  for (const Zero& z : zeros.zeros)
    for (int f : A.vertex_faces[z.vertex])
      for (int j = 0; j < 3; ++j) {
        const int a = A.corner[f][j], b = A.corner[f][(j + 1) % 3];
        if (a != z.vertex && b != z.vertex) continue;
        const Complex e = A.in_frame(f, A.position[b == z.vertex ? a : b] - A.position[z.vertex]);
        const Complex q = phi[f] * e * e;
        if (!(std::abs(q) > 0)) continue;
        const double c = q.real() / std::abs(q);
        // each edge is seen from its two faces; keep the larger penalty
        const int id = A.edge_id[f][j];
        const double length = (A.position[b] - A.position[a]).norm();
        edge_cost[id] = std::max(edge_cost[id], length * (1 + 5 * (1 + c)));
      }
}
} // namespace internal

/// \brief Computes the cut, the aligned square root and the natural coordinates.
///
/// \tparam SparseSolver a model of CGAL's `SparseLinearAlgebraWithFactorTraits_d`
/// for the symmetric positive definite least-squares system on the wedges of the
/// cut mesh (`Default_sparse_solver`, or e.g. CHOLMOD through `Cholmod_sparse_solver`).
template <class SparseSolver = Default_sparse_solver>
Natural_coordinates compute_natural_coordinates(const internal::Mesh_arrays& A, const Harmonic_one_forms& H,
                                                const std::vector<std::complex<double>>& phi, const Zeros& zeros,
                                                const std::vector<double>* leaf_potential = nullptr,
                                                SparseSolver solver = SparseSolver()) {
  using namespace internal;
  Natural_coordinates N;
  const int nf = A.num_faces(), ne = A.num_edges();
  N.cut_edge.assign(ne, 0);

  std::vector<double> edge_cost(ne, 0.0);
  for (int e = 0; e < ne; ++e)
    edge_cost[e] = (A.position[A.edge_vertices[e][1]] - A.position[A.edge_vertices[e][0]]).norm();

  std::vector<int> odd;
  for (const Zero& z : zeros.zeros)
    if (z.order % 2 != 0) odd.push_back(z.vertex);
  // discarded artefacts are still branch points of the discrete field
  for (const auto* artefacts : {&zeros.corner_artefacts, &zeros.dipole_artefacts, &zeros.parity_artefacts})
    for (const Zero& z : *artefacts)
      if (z.monodromy_odd || z.order % 2 != 0) odd.push_back(z.vertex);
  steer_cuts_away_from_prongs(A, phi, zeros, edge_cost);
  if (H.loops.empty()) {
    std::vector<int> loop_vertices;
    for (const auto& L : H.generator_loops) {
      for (std::size_t i = 0; i < L.size(); ++i) {
        int a = L[i], b = L[(i + 1) % L.size()];
        loop_vertices.push_back(a);
        for (int f : A.vertex_faces[a])
          for (int j = 0; j < 3; ++j)
            if ((A.corner[f][j] == a && A.corner[f][(j + 1) % 3] == b) ||
                (A.corner[f][j] == b && A.corner[f][(j + 1) % 3] == a))
              N.cut_edge[A.edge_id[f][j]] = 1;
      }
    }
    if (!odd.empty()) cut_paths(A, edge_cost, loop_vertices, odd, N.cut_edge);
  } else {
    std::vector<int> outer, starts = odd;
    for (const auto& L : H.loops) {
      if (L.is_outer) outer = L.vertices;
      else starts.push_back(L.vertices[0]);
    }
    cut_paths(A, edge_cost, outer, starts, N.cut_edge);
  }

  // Wedges: corners glued across non-cut interior edges.
  Union_find<int> uf(3 * nf);
  for (int f = 0; f < nf; ++f)
    for (int j = 0; j < 3; ++j) {
      int g = A.neighbor[f][j];
      if (g < 0 || g < f || N.cut_edge[A.edge_id[f][j]]) continue;
      int jj = A.neighbor_edge[f][j];
      uf.unite(3 * f + j, 3 * g + (jj + 1) % 3);
      uf.unite(3 * f + (j + 1) % 3, 3 * g + jj);
    }
  std::vector<int> label(3 * nf, -1);
  N.wedge.resize(nf);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      int r = uf.find(3 * f + k);
      if (label[r] < 0) label[r] = N.num_wedges++;
      N.wedge[f][k] = label[r];
    }

  // Sign of sqrt(Phi): BFS across non-cut edges.
  N.root = principal_sqrt(phi);
  std::vector<char> seen(nf, 0);
  auto agree = [&](int f, int j) {
    int g = A.neighbor[f][j];
    Vec3 e = A.edge_vector(f, j);
    return (N.root[f] * A.in_frame(f, e) * std::conj(N.root[g] * A.in_frame(g, e))).real() >= 0;
  };
  int components = 0;
  for (int f0 = 0; f0 < nf; ++f0) {
    if (seen[f0]) continue;
    ++components;
    std::deque<int> q{f0};
    seen[f0] = 1;
    while (!q.empty()) {
      int f = q.front(); q.pop_front();
      for (int j = 0; j < 3; ++j) {
        int g = A.neighbor[f][j];
        if (g < 0 || seen[g] || N.cut_edge[A.edge_id[f][j]]) continue;
        if (!agree(f, j)) N.root[g] = -N.root[g];
        seen[g] = 1;
        q.push_back(g);
      }
    }
  }
  for (int f = 0; f < nf; ++f)
    for (int j = 0; j < 3; ++j) {
      int g = A.neighbor[f][j];
      if (g > f && !N.cut_edge[A.edge_id[f][j]] && !agree(f, j)) ++N.sign_violations;
    }

  // Least squares: min sum_f area |grad h - G_f|^2 over wedge values; one wedge per
  // component of the cut mesh pinned to 0 (its row and column reduced to the identity).
  const int W = N.num_wedges;
  std::vector<char> pinned(W, 0);
  {
    Union_find<int> comp(W);
    for (int f = 0; f < nf; ++f) { comp.unite(N.wedge[f][0], N.wedge[f][1]); comp.unite(N.wedge[f][0], N.wedge[f][2]); }
    std::vector<char> done(W, 0);
    for (int w = 0; w < W; ++w)
      if (!done[comp.find(w)]) { done[comp.find(w)] = 1; pinned[w] = 1; }
  }
  // A field that is a gradient on the cut mesh (the flat differential's) is
  // integrated; any other is fitted by least squares.
  std::vector<double> exact_h, exact_r;
  if (integrate_exact_gradient(A, N, pinned, [&](int f) { return target_gradient_im(A, f, N.root[f]); }, exact_h) &&
      integrate_exact_gradient(A, N, pinned, [&](int f) { return target_gradient_re(A, f, N.root[f]); }, exact_r)) {
    N.h = std::move(exact_h);
    N.r = std::move(exact_r);
  } else {
    using Matrix = typename SparseSolver::Matrix;
    using Vector = typename SparseSolver::Vector;
    Matrix M(W, W);
    Vector rhs_im(W), rhs_re(W), x_im(W), x_re(W);
    for (int w = 0; w < W; ++w) {
      rhs_im[w] = rhs_re[w] = 0;
      if (pinned[w]) M.add_coef(w, w, 1.0);
    }
    for (int f = 0; f < nf; ++f) {
      Vec3 gi = target_gradient_im(A, f, N.root[f]), gr = target_gradient_re(A, f, N.root[f]);
      for (int a = 0; a < 3; ++a) {
        const int wa = N.wedge[f][a];
        if (pinned[wa]) continue;
        rhs_im[wa] += A.area[f] * A.hat_gradient[f][a].dot(gi);
        rhs_re[wa] += A.area[f] * A.hat_gradient[f][a].dot(gr);
        for (int b = 0; b < 3; ++b)
          if (!pinned[N.wedge[f][b]])
            M.add_coef(wa, N.wedge[f][b], A.area[f] * A.hat_gradient[f][a].dot(A.hat_gradient[f][b]));
      }
    }
    M.assemble_matrix();
    double D;
    if (!solver.factor(M, D)) throw numerical_failure("the natural-coordinate system could not be factored");
    if (!solver.linear_solver(rhs_im, x_im) || !solver.linear_solver(rhs_re, x_re))
      throw numerical_failure("the natural-coordinate solve failed");
    N.h.resize(W);
    N.r.resize(W);
    for (int w = 0; w < W; ++w) {
      N.h[w] = x_im[w];
      N.r[w] = x_re[w];
      if (!std::isfinite(N.h[w]) || !std::isfinite(N.r[w])) throw numerical_failure("the natural-coordinate solve failed");
    }
  }
  if (leaf_potential) {
    // Phi = -zeta^2 with Re zeta = omega: Im xi is the integral of the closed form
    // omega, exact on the cut mesh (path independent since omega sums to 0 on faces).
    std::vector<char> known(W, 0), done(nf, 0);
    for (int f0 = 0; f0 < nf; ++f0) {
      if (done[f0]) continue;
      if (!known[N.wedge[f0][0]]) { N.h[N.wedge[f0][0]] = 0; known[N.wedge[f0][0]] = 1; }
      std::deque<int> q{f0};
      done[f0] = 1;
      while (!q.empty()) {
        int f = q.front(); q.pop_front();
        for (int pass = 0; pass < 2; ++pass)
          for (int j = 0; j < 3; ++j) {
            int a = N.wedge[f][j], b = N.wedge[f][(j + 1) % 3];
            double w = oriented_edge_value(A, *leaf_potential, f, j);
            if (known[a] && !known[b]) { N.h[b] = N.h[a] + w; known[b] = 1; }
            else if (known[b] && !known[a]) { N.h[a] = N.h[b] - w; known[a] = 1; }
          }
        for (int j = 0; j < 3; ++j) {
          int g = A.neighbor[f][j];
          if (g < 0 || done[g] || N.cut_edge[A.edge_id[f][j]]) continue;
          done[g] = 1;
          q.push_back(g);
        }
      }
    }
  }

  // A branch point is a fixed point of the transition h' = -h + c of the cut that
  // ends there, so its value is c / 2. Imposing it makes the level through the zero
  // symmetric across the cut; otherwise a prong leaving along the cut is lost.
  for (int z : leaf_potential ? std::vector<int>{} : odd) {
    const auto& inc = A.vertex_faces[z];
    int wz = -1;
    bool single = true;
    for (int f : inc) {
      int w = N.wedge[f][corner_of(A, f, z)];
      if (wz >= 0 && w != wz) single = false;
      wz = w;
    }
    if (!single || wz < 0) continue;
    double csum = 0;
    int count = 0;
    for (int f : inc) {
      int k = corner_of(A, f, z);
      for (int j : {k, (k + 2) % 3}) { // the two edges of f at z
        int g = A.neighbor[f][j];
        if (g < 0 || g < f || !N.cut_edge[A.edge_id[f][j]] || agree(f, j)) continue;
        int far_f = j == k ? (k + 1) % 3 : (k + 2) % 3;
        int far_v = A.corner[f][far_f];
        int kg = corner_of(A, g, far_v);
        csum += N.h[N.wedge[f][far_f]] + N.h[N.wedge[g][kg]];
        ++count;
      }
    }
    if (count > 0) {
      N.h[wz] = 0.5 * csum / count;
    }
  }

  settle_zero_levels(A, zeros, N);

  if (leaf_potential) {
    // the integral of omega is Im xi up to the sign and scale of the normalised root
    double num = 0, den = 0;
    for (int f = 0; f < nf; ++f) {
      Vec3 g = A.gradient(f, N.h_face(f));
      num += A.area[f] * g.dot(target_gradient_im(A, f, N.root[f]));
      den += A.area[f] * g.squaredNorm();
    }
    if (den > 0 && num != 0)
      for (double& v : N.h) v *= num / den;
  }
  double res = 0, nrm = 0, hmin = 1e300, hmax = -1e300;
  for (int f = 0; f < nf; ++f) {
    Vec3 g = A.gradient(f, N.h_face(f));
    Vec3 t = target_gradient_im(A, f, N.root[f]);
    res += A.area[f] * (g - t).squaredNorm();
    nrm += A.area[f] * t.squaredNorm();
  }
  for (double v : N.h) { hmin = std::min(hmin, v); hmax = std::max(hmax, v); }
  N.relative_residual = nrm > 0 ? std::sqrt(res / nrm) : 0;
  // mismatch along the cut: the transition xi' = +-xi + c should have the same c at
  // both ends of a cut edge
  double mis = 0;
  for (int f = 0; f < nf; ++f)
    for (int j = 0; j < 3; ++j) {
      int g = A.neighbor[f][j];
      if (g < 0 || g < f || !N.cut_edge[A.edge_id[f][j]]) continue;
      int jj = A.neighbor_edge[f][j];
      double a0 = N.h_at(f, j), a1 = N.h_at(f, (j + 1) % 3);
      double b0 = N.h_at(g, (jj + 1) % 3), b1 = N.h_at(g, jj); // same vertices as a0, a1
      double sig = agree(f, j) ? 1.0 : -1.0;
      mis = std::max(mis, std::abs((b0 - sig * a0) - (b1 - sig * a1)));
    }
  N.cut_mismatch = hmax > hmin ? mis / (hmax - hmin) : 0;
  return N;
}

} // namespace CGAL_QD

#endif // CGAL_QD_NATURAL_COORDINATES_H

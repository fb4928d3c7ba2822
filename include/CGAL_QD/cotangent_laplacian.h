// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_COTANGENT_LAPLACIAN_H
#define CGAL_QD_COTANGENT_LAPLACIAN_H

/// \file cotangent_laplacian.h
/// The cotangent Laplacian of a triangle mesh and a Dirichlet solver that factors
/// it once and solves for many boundary data (DESIGN.md §3: one factorization,
/// h right-hand sides).
///
/// Negative cotangents are kept: clamping them (as `CGAL::Cotangent_weight` does
/// by default) breaks the discrete holomorphy of the rotated gradients.

#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/mesh_arrays.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_vector.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace CGAL_QD {

/// The default sparse solver: Eigen's simplicial LDLt (the Dirichlet Laplacian is
/// symmetric positive definite).
using Default_sparse_solver =
    CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>;

/// \brief Cotangent weights w_ij = (cot a + cot b)/2 per edge, and the positive
/// semi-definite Laplacian (L u)_i = sum_j w_ij (u_i - u_j).
struct Cotangent_weights {
  std::vector<double> edge_weight; ///< per edge of the mesh arrays
  std::size_t negative = 0;        ///< edges with a negative weight (obtuse opposite angles)
};

inline Cotangent_weights cotangent_weights(const internal::Mesh_arrays& A) {
  Cotangent_weights W;
  W.edge_weight.assign(A.num_edges(), 0.0);
  for (int f = 0; f < A.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      // the angle at corner k is opposite local edge k+1
      const internal::Vec3& p = A.position[A.corner[f][k]];
      internal::Vec3 a = A.position[A.corner[f][(k + 1) % 3]] - p;
      internal::Vec3 b = A.position[A.corner[f][(k + 2) % 3]] - p;
      double cot = a.dot(b) / a.cross(b).norm();
      W.edge_weight[A.edge_id[f][(k + 1) % 3]] += 0.5 * cot;
    }
  for (double w : W.edge_weight) W.negative += (w < 0);
  return W;
}

/// \brief The affine function of the positions that takes `values` on the `fixed`
/// vertices and solves L u = 0 (zero Neumann on the free border) at the others, when
/// there is one; empty otherwise.
///
/// The cotangent Laplacian reproduces affine functions on a planar mesh (its linear
/// precision), and so does the natural Neumann condition on a straight side parallel
/// to the gradient: a rectangle's map on a mesh of the rectangle (the flat
/// foliation's runs) is affine, and needs no factorization. Checked, not assumed:
/// the fit of the fixed values and every free vertex's equation, each to within
/// 1e-11 of its own terms.
inline std::optional<std::vector<double>> affine_harmonic_extension(const internal::Mesh_arrays& A,
                                                                     const Cotangent_weights& W,
                                                                     const std::vector<char>& fixed,
                                                                     const std::vector<double>& values) {
  const int n = A.num_vertices();
  std::vector<int> at;
  for (int v = 0; v < n; ++v)
    if (fixed[v]) at.push_back(v);
  if (at.size() < 3) return std::nullopt;
  internal::Vec3 centre = internal::Vec3::Zero();
  for (int v : at) centre += A.position[v] / double(at.size());
  Eigen::MatrixXd M(at.size(), 4);
  Eigen::VectorXd b(at.size());
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < at.size(); ++i) {
    const internal::Vec3 p = A.position[at[i]] - centre;
    M.row(Eigen::Index(i)) << p.x(), p.y(), p.z(), 1.0;
    b[Eigen::Index(i)] = values[at[i]];
    lo = std::min(lo, values[at[i]]);
    hi = std::max(hi, values[at[i]]);
  }
  // (rank-revealing: a planar mesh's z column is constant)
  const Eigen::Vector4d c = M.colPivHouseholderQr().solve(b);
  if (!c.allFinite()) return std::nullopt;
  std::vector<double> u(n);
  for (int v = 0; v < n; ++v) {
    const internal::Vec3 p = A.position[v] - centre;
    u[v] = c[0] * p.x() + c[1] * p.y() + c[2] * p.z() + c[3];
  }
  const double scale = std::max({std::abs(lo), std::abs(hi), hi - lo, 1e-300});
  for (int v : at)
    if (!(std::abs(u[v] - values[v]) <= 1e-11 * scale)) return std::nullopt;
  std::vector<double> residual(n, 0.0), terms(n, 0.0);
  for (int e = 0; e < A.num_edges(); ++e) {
    const int a = A.edge_vertices[e][0], o = A.edge_vertices[e][1];
    const double t = W.edge_weight[e] * (u[a] - u[o]);
    residual[a] += t;
    residual[o] -= t;
    terms[a] += std::abs(t);
    terms[o] += std::abs(t);
  }
  for (int v = 0; v < n; ++v)
    if (!fixed[v] && !(std::abs(residual[v]) <= 1e-11 * terms[v])) return std::nullopt;
  for (int v : at) u[v] = values[v];
  return u;
}

/// \brief Solves L u = 0 on free vertices with u prescribed on fixed vertices, for
/// many sets of prescribed values, with one factorization. Free vertices on the
/// border get the natural (zero Neumann) condition.
///
/// \tparam SparseSolver a model of CGAL's `SparseLinearAlgebraWithFactorTraits_d`
template <class SparseSolver = Default_sparse_solver>
class Dirichlet_solver {
public:
  using Matrix = typename SparseSolver::Matrix;
  using Vector = typename SparseSolver::Vector;

  /// `fixed[v]` marks the vertices whose value is prescribed; at least one must be
  /// fixed in every connected component, or the problem is singular.
  Dirichlet_solver(const internal::Mesh_arrays& A, const Cotangent_weights& W, const std::vector<char>& fixed,
                   SparseSolver solver = SparseSolver())
      : A_(A), W_(W), fixed_(fixed), solver_(solver) {
    const int n = A.num_vertices();
    free_index_.assign(n, -1);
    int m = 0;
    for (int v = 0; v < n; ++v)
      if (!fixed_[v]) free_index_[v] = m++;
    num_free_ = m;
    if (m == 0) return;
    L_ = std::make_unique<Matrix>(m, m);
    std::vector<double> diag(m, 0.0);
    for (int e = 0; e < A.num_edges(); ++e) {
      int a = A.edge_vertices[e][0], b = A.edge_vertices[e][1];
      double w = W.edge_weight[e];
      int ia = free_index_[a], ib = free_index_[b];
      if (ia >= 0) diag[ia] += w;
      if (ib >= 0) diag[ib] += w;
      if (ia >= 0 && ib >= 0) {
        L_->add_coef(ia, ib, -w);
        L_->add_coef(ib, ia, -w);
      }
    }
    for (int i = 0; i < m; ++i) L_->add_coef(i, i, diag[i]);
    L_->assemble_matrix();
    double D;
    if (!solver_.factor(*L_, D))
      throw numerical_failure("the cotangent Laplacian could not be factored (is every component anchored by a "
                              "fixed vertex? is the mesh degenerate?)");
  }

  Dirichlet_solver(const Dirichlet_solver&) = delete;
  Dirichlet_solver& operator=(const Dirichlet_solver&) = delete;

  int num_free() const { return num_free_; }

  /// Returns u on all vertices, equal to `values` on the fixed ones.
  std::vector<double> solve(const std::vector<double>& values) {
    const int n = A_.num_vertices();
    std::vector<double> u(n, 0.0);
    for (int v = 0; v < n; ++v)
      if (fixed_[v]) u[v] = values[v];
    if (num_free_ == 0) return u;
    Vector b(num_free_), x(num_free_);
    for (int i = 0; i < num_free_; ++i) b[i] = 0;
    for (int e = 0; e < A_.num_edges(); ++e) {
      int a = A_.edge_vertices[e][0], c = A_.edge_vertices[e][1];
      double w = W_.edge_weight[e];
      if (free_index_[a] >= 0 && fixed_[c]) b[free_index_[a]] += w * u[c];
      if (free_index_[c] >= 0 && fixed_[a]) b[free_index_[c]] += w * u[a];
    }
    return finish(b, std::move(u));
  }

  /// Solves L u = rhs on the free vertices (u = 0 on the fixed ones); used by the
  /// harmonic projection of closed 1-forms.
  std::vector<double> solve_rhs(const std::vector<double>& rhs) {
    std::vector<double> u(A_.num_vertices(), 0.0);
    if (num_free_ == 0) return u;
    Vector b(num_free_);
    for (int v = 0; v < A_.num_vertices(); ++v)
      if (free_index_[v] >= 0) b[free_index_[v]] = rhs[v];
    return finish(b, std::move(u));
  }

private:
  std::vector<double> finish(const Vector& b, std::vector<double> u) {
    Vector x(num_free_);
    if (!solver_.linear_solver(b, x)) throw numerical_failure("sparse solve of the cotangent Laplacian failed");
    for (int v = 0; v < A_.num_vertices(); ++v)
      if (free_index_[v] >= 0) u[v] = x[free_index_[v]];
    return u;
  }

  const internal::Mesh_arrays& A_;
  const Cotangent_weights& W_;
  std::vector<char> fixed_;
  SparseSolver solver_;
  std::unique_ptr<Matrix> L_; // the solver keeps a pointer to it: its address must not change
  std::vector<int> free_index_;
  int num_free_ = 0;
};

} // namespace CGAL_QD

#endif // CGAL_QD_COTANGENT_LAPLACIAN_H

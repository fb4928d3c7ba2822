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

#include <memory>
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

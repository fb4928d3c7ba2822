// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_HOLOMORPHIC_ONE_FORMS_H
#define CGAL_QD_HOLOMORPHIC_ONE_FORMS_H

/// \file holomorphic_one_forms.h
/// Third stage: holomorphic one-forms zeta_k = omega_k + i *omega_k, stored per face
/// as the complex coefficient a_k(f) of dz in the face's frame (DESIGN.md §3).
///
/// * exact forms (multiply-connected, annulus, disk): *du is the rotated gradient
///   n x grad u, so a_k = du/dx - i du/dy; for a cotan-harmonic u it is discretely
///   holomorphic (the rotated gradient is closed on dual cycles).
/// * closed surfaces: *omega_i = sum_j lambda_ij omega_j inside the harmonic span,
///   with lambda from the wedge system A lambda_i = B_i (Gu-Yau), A_kj = int w_k ^ w_j,
///   B_ki = <w_k, w_i>. The g holomorphic forms are the best-conditioned complex
///   combinations (top eigenvectors of the Hermitian Gram matrix of the 2g zetas).

#include <CGAL_QD/harmonic_one_forms.h>
#include <CGAL_QD/internal/mesh_arrays.h>

#include <Eigen/Dense>

#include <complex>
#include <vector>

namespace CGAL_QD {

struct Holomorphic_one_forms {
  using Complex = std::complex<double>;
  /// coefficient[k][f]: zeta_k = coefficient * dz in the frame of face f (normalised: int |zeta_k|^2 = 1)
  std::vector<std::vector<Complex>> coefficient;
  /// Closed surfaces: conj[k][f] is the face covector of the conjugate *omega_k found in the harmonic span.
  std::vector<std::vector<internal::Vec3>> conjugate_gradient;
  /// Closed surfaces: zeta_k of the real forms omega_k themselves (integer periods), not orthonormalised.
  std::vector<std::vector<Complex>> of_real_form;
  Eigen::MatrixXd wedge;     ///< closed: A_kj = int omega_k ^ omega_j
  Eigen::MatrixXd inner;     ///< closed: B_kj = <omega_k, omega_j>
  Eigen::MatrixXd conjugation; ///< closed: *omega_i = sum_j conjugation(i,j) omega_j
  double wedge_condition = 0;  ///< closed: condition number of the wedge matrix
  /// Closed: relative L2 distance between *omega_k and the rotated covector n x omega_k
  /// (a Cauchy-Riemann residual that falls under refinement).
  std::vector<double> cauchy_riemann_residual;
  std::size_t size() const { return coefficient.size(); }
};

namespace internal {

/// dz-part of the complex covector (g + i h) in the frame of face f.
inline Complex dz_part(const Mesh_arrays& A, int f, const Vec3& g, const Vec3& h) {
  Complex G = A.in_frame(f, g), Hc = A.in_frame(f, h);
  // zeta(v) = (g1 + i h1) v1 + (g2 + i h2) v2 ; coefficient of z = v1 + i v2
  return 0.5 * Complex(G.real() + Hc.imag(), Hc.real() - G.imag());
}

inline void normalise(const Mesh_arrays& A, std::vector<Complex>& a) {
  double e = 0;
  for (int f = 0; f < A.num_faces(); ++f) e += A.area[f] * std::norm(a[f]);
  if (e > 0)
    for (auto& x : a) x /= std::sqrt(e);
}

} // namespace internal

inline Holomorphic_one_forms compute_holomorphic_one_forms(const internal::Mesh_arrays& A,
                                                           const Harmonic_one_forms& H) {
  using namespace internal;
  Holomorphic_one_forms Z;
  const int nf = A.num_faces();
  const int m = int(H.size());
  if (H.kind != One_form_kind::closed_cohomology) {
    for (int k = 0; k < m; ++k) {
      std::vector<Complex> a(nf);
      for (int f = 0; f < nf; ++f) a[f] = std::conj(A.in_frame(f, H.face_gradient[k][f]));
      normalise(A, a);
      Z.coefficient.push_back(std::move(a));
    }
    return Z;
  }
  // Closed surface: wedge and inner-product matrices of the harmonic basis.
  Z.wedge = Eigen::MatrixXd::Zero(m, m);
  Z.inner = Eigen::MatrixXd::Zero(m, m);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < m; ++k)
      for (int j = 0; j < m; ++j) {
        const Vec3& gk = H.face_gradient[k][f];
        const Vec3& gj = H.face_gradient[j][f];
        Z.wedge(k, j) += A.area[f] * A.normal[f].dot(gk.cross(gj));
        Z.inner(k, j) += A.area[f] * gk.dot(gj);
      }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Z.wedge);
  const auto& sv = svd.singularValues();
  Z.wedge_condition = sv(sv.size() - 1) > 0 ? sv(0) / sv(sv.size() - 1) : INFINITY;
  if (!(sv(sv.size() - 1) > 1e-12 * sv(0)))
    throw numerical_failure("the wedge matrix of the harmonic one-forms is singular; the mesh may be too coarse");
  // Lambda^T = A^{-1} B  =>  *omega_i = sum_j Lambda(i, j) omega_j
  Eigen::MatrixXd LT = Z.wedge.fullPivLu().solve(Z.inner);
  Z.conjugation = LT.transpose();
  std::vector<std::vector<Complex>> zeta(m, std::vector<Complex>(nf));
  for (int i = 0; i < m; ++i) {
    std::vector<Vec3> conj(nf, Vec3::Zero());
    for (int f = 0; f < nf; ++f)
      for (int j = 0; j < m; ++j) conj[f] += Z.conjugation(i, j) * H.face_gradient[j][f];
    double res = 0, nrm = 0;
    for (int f = 0; f < nf; ++f) {
      const Vec3& g = H.face_gradient[i][f];
      res += A.area[f] * (conj[f] - A.normal[f].cross(g)).squaredNorm();
      nrm += A.area[f] * g.squaredNorm();
      zeta[i][f] = dz_part(A, f, g, conj[f]);
    }
    Z.cauchy_riemann_residual.push_back(std::sqrt(res / nrm));
    Z.conjugate_gradient.push_back(std::move(conj));
  }
  Z.of_real_form = zeta;
  // Hermitian Gram matrix; its top g eigenvectors span the g-dimensional space of
  // holomorphic forms with an orthonormal (well-conditioned) basis.
  Eigen::MatrixXcd G = Eigen::MatrixXcd::Zero(m, m);
  for (int f = 0; f < nf; ++f)
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) G(i, j) += A.area[f] * zeta[i][f] * std::conj(zeta[j][f]);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(G);
  const int g = m / 2;
  for (int k = 0; k < g; ++k) {
    Eigen::VectorXcd c = es.eigenvectors().col(m - 1 - k);
    std::vector<Complex> a(nf, Complex(0, 0));
    for (int f = 0; f < nf; ++f)
      for (int i = 0; i < m; ++i) a[f] += std::conj(c(i)) * zeta[i][f];
    normalise(A, a);
    Z.coefficient.push_back(std::move(a));
  }
  return Z;
}

} // namespace CGAL_QD

#endif // CGAL_QD_HOLOMORPHIC_ONE_FORMS_H

// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_QUADRATIC_DIFFERENTIAL_H
#define CGAL_QD_QUADRATIC_DIFFERENTIAL_H

/// \file quadratic_differential.h
/// Fourth stage: the holomorphic quadratic differential Phi = sum C_ij zeta_i zeta_j,
/// stored per face as the coefficient of dz^2 in the face's frame.
///
/// Defaults (DESIGN.md §3):
/// * multiply-connected: C = I on normalised forms. Any symmetric positive-definite C
///   makes every boundary loop a vertical trajectory (Phi(t,t) = -sum C_ij g_i g_j < 0
///   along a loop, g the normal derivatives), so horizontal leaves run boundary to
///   boundary and the cells are strips. The paper's literal zeta_1 zeta_2 is not SPD and
///   produces rings (design/three_holes_product_a1a2.png).
/// * disk: Phi = zeta^2 for the rectangle map: leaves run between two opposite arcs.
/// * annulus: Phi = -zeta^2: leaves are the closed level sets of the harmonic u.
/// * closed genus g >= 1: the Strebel differential Phi = -zeta^2 with Re zeta = omega a
///   harmonic form with integer periods: its horizontal leaves are level sets of the
///   circle-valued integral of omega, hence all closed.

#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/harmonic_one_forms.h>
#include <CGAL_QD/holomorphic_one_forms.h>

#include <Eigen/Dense>

#include <algorithm>
#include <complex>
#include <string>
#include <vector>

namespace CGAL_QD {

struct Quadratic_differential_options {
  /// Multiply-connected surfaces: the symmetric matrix C (h x h, h = number of holes);
  /// empty = identity.
  Eigen::MatrixXd coefficients;
  /// Closed surfaces: which harmonic basis form (integer periods) builds the Strebel differential.
  int strebel_form = 0;
  /// Closed surfaces: integer coefficients a_k, one per harmonic basis form (2g), not
  /// all 0: the Strebel differential of Re zeta = sum a_k omega_k, whose periods are
  /// integers too, so its leaves close as well. Empty: the basis form `strebel_form`.
  std::vector<int> strebel_combination;
};

struct Quadratic_differential {
  std::vector<std::complex<double>> phi; ///< per face, coefficient of dz^2 in the face frame
  std::string construction;              ///< in words, for the report
  Eigen::MatrixXd C;                     ///< the coefficient matrix used (multiply-connected)
  bool positive_definite = true;         ///< C symmetric positive definite (boundaries vertical)
  bool closed_leaves_expected = false;   ///< Strebel / annulus: every regular leaf closes
  /// When Phi = +-zeta^2: zeta per face (its zeros, with doubled order, are Phi's).
  std::vector<std::complex<double>> root_form;
  /// When Phi = -zeta^2 with Re zeta = omega_k: k, so that Im xi = int omega_k exactly.
  int leaf_potential_form = -1;
  /// When Phi = -zeta^2 with Re zeta = sum a_k omega_k, a combination of the closed
  /// surface's basis forms: the a_k (Im xi = int sum a_k omega_k exactly); else empty.
  std::vector<int> leaf_potential_combination;
};

/// \brief The combination sum a_k omega_k of harmonic basis forms in words: "omega_0 -
/// omega_3", "2 omega_1 + omega_2".
inline std::string strebel_combination_name(const std::vector<int>& a) {
  std::string s;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k] == 0) continue;
    const int m = a[k] < 0 ? -a[k] : a[k];
    s += s.empty() ? (a[k] < 0 ? "-" : "") : (a[k] < 0 ? " - " : " + ");
    s += (m == 1 ? std::string() : std::to_string(m) + " ") + "omega_" + std::to_string(k);
  }
  return s;
}

inline Quadratic_differential make_quadratic_differential(const internal::Mesh_arrays& A,
                                                          const Harmonic_one_forms& H,
                                                          const Holomorphic_one_forms& Z,
                                                          const Quadratic_differential_options& opt = {}) {
  using Complex = std::complex<double>;
  Quadratic_differential Q;
  const int nf = A.num_faces();
  Q.phi.assign(nf, Complex(0, 0));
  if (H.kind == One_form_kind::closed_cohomology) {
    const int forms = int(Z.of_real_form.size());
    if (opt.strebel_combination.empty()) {
      if (opt.strebel_form < 0 || opt.strebel_form >= forms) throw invalid_argument("strebel form index out of range");
      const auto& z = Z.of_real_form[opt.strebel_form];
      for (int f = 0; f < nf; ++f) Q.phi[f] = -z[f] * z[f];
      Q.root_form = z;
      Q.leaf_potential_form = opt.strebel_form;
      Q.construction = "Strebel: Phi = -zeta^2, Re zeta = harmonic form " + std::to_string(opt.strebel_form) +
                       " (integer periods)";
    } else {
      const std::vector<int>& a = opt.strebel_combination;
      if (int(a.size()) != forms)
        throw invalid_argument("the Strebel combination needs one coefficient per harmonic basis form (" +
                               std::to_string(forms) + "), got " + std::to_string(a.size()));
      if (std::all_of(a.begin(), a.end(), [](int c) { return c == 0; }))
        throw invalid_argument("the Strebel combination's coefficients are all 0");
      Q.root_form.assign(nf, Complex(0, 0));
      for (int k = 0; k < forms; ++k)
        if (a[k] != 0)
          for (int f = 0; f < nf; ++f) Q.root_form[f] += double(a[k]) * Z.of_real_form[k][f];
      for (int f = 0; f < nf; ++f) Q.phi[f] = -Q.root_form[f] * Q.root_form[f];
      Q.leaf_potential_combination = a;
      Q.construction = "Strebel: Phi = -zeta^2, Re zeta = " + strebel_combination_name(a) + " (integer periods)";
    }
    Q.closed_leaves_expected = true;
    return Q;
  }
  const int m = int(Z.size());
  if (H.kind == One_form_kind::disk_rectangle) {
    for (int f = 0; f < nf; ++f) Q.phi[f] = Z.coefficient[0][f] * Z.coefficient[0][f];
    Q.root_form = Z.coefficient[0];
    Q.construction = "disk: Phi = zeta^2 of the rectangle map (leaves run between two opposite boundary arcs)";
    return Q;
  }
  if (m == 1) {
    for (int f = 0; f < nf; ++f) Q.phi[f] = -Z.coefficient[0][f] * Z.coefficient[0][f];
    Q.root_form = Z.coefficient[0];
    Q.leaf_potential_form = 0;
    Q.construction = "annulus: Phi = -zeta^2 (leaves are the closed level sets of the harmonic function)";
    Q.closed_leaves_expected = true;
    return Q;
  }
  Eigen::MatrixXd C = opt.coefficients.size() ? opt.coefficients : Eigen::MatrixXd::Identity(m, m);
  if (C.rows() != m || C.cols() != m)
    throw invalid_argument("the coefficient matrix C must be " + std::to_string(m) + " x " + std::to_string(m) +
                           " (one row per hole)");
  if (!C.allFinite()) throw invalid_argument("the coefficient matrix C has non-finite entries");
  C = 0.5 * (C + C.transpose()); // Phi only sees the symmetric part
  Q.C = C;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(C);
  Q.positive_definite = es.eigenvalues().minCoeff() > 0;
  for (int f = 0; f < nf; ++f) {
    Complex s(0, 0);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        if (C(i, j) != 0) s += C(i, j) * Z.coefficient[i][f] * Z.coefficient[j][f];
    Q.phi[f] = s;
  }
  Q.construction = opt.coefficients.size() ? "Phi = sum C_ij zeta_i zeta_j (user C)"
                                           : "Phi = sum zeta_k^2 (C = I on normalised forms)";
  return Q;
}

} // namespace CGAL_QD

#endif // CGAL_QD_QUADRATIC_DIFFERENTIAL_H

// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_CHOLMOD_SOLVER_H
#define CGAL_QD_CHOLMOD_SOLVER_H

/// \file cholmod_solver.h
/// CHOLMOD's supernodal Cholesky factorization (SuiteSparse) as a model of CGAL's
/// `SparseLinearAlgebraWithFactorTraits_d`, to pass as the `sparse_linear_solver`
/// named parameter of `decompose_surface()` (or as the solver argument of
/// `compute_harmonic_one_forms()` and `compute_natural_coordinates()`).
///
/// Every matrix the pipeline factors is symmetric positive definite, so a Cholesky
/// factorization applies. CHOLMOD needs the SuiteSparse library (Debian:
/// `libsuitesparse-dev`); link the `CGAL_QD::CHOLMOD` CMake target, which exists
/// when CMake found it. `benchmark/bench_solvers` measures it against the default.
///
/// \code
/// #include <CGAL_QD/cholmod_solver.h>
/// auto S = CGAL_QD::decompose_surface(mesh, {},
///     CGAL::parameters::sparse_linear_solver(CGAL_QD::Cholmod_sparse_solver()));
/// \endcode

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>

#include <Eigen/CholmodSupport>

namespace CGAL_QD {

/// CHOLMOD's supernodal LLt in CGAL's sparse solver traits.
using Cholmod_sparse_solver =
    CGAL::Eigen_solver_traits<Eigen::CholmodSupernodalLLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>;

} // namespace CGAL_QD

#endif // CGAL_QD_CHOLMOD_SOLVER_H

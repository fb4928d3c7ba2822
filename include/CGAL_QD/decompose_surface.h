// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_DECOMPOSE_SURFACE_H
#define CGAL_QD_DECOMPOSE_SURFACE_H

/// \file decompose_surface.h
/// The pipeline up to the cells in one call: topology -> harmonic one-forms ->
/// holomorphic one-forms -> Phi -> zeros -> natural coordinates -> critical graph ->
/// cells. Each stage is a header of its own and can be called separately; this
/// function only wires them and times them.

#include <CGAL_QD/cells.h>
#include <CGAL_QD/critical_graph.h>
#include <CGAL_QD/harmonic_one_forms.h>
#include <CGAL_QD/holomorphic_one_forms.h>
#include <CGAL_QD/internal/mesh_arrays.h>
#include <CGAL_QD/natural_coordinates.h>
#include <CGAL_QD/quadratic_differential.h>
#include <CGAL_QD/topology.h>
#include <CGAL_QD/zeros.h>

#include <chrono>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_QD {

struct Decomposition_options {
  Harmonic_one_form_options forms;
  Quadratic_differential_options phi;
  Zero_options zeros;
  Critical_graph_options critical;
  /// Called with the name of each stage as it starts (progress reporting).
  std::function<void(const std::string&)> progress;
};

/// \brief Everything the pipeline computed, indexed like the mesh arrays; the maps
/// back to the descriptors of the input graph are in `mesh`.
template <class TriangleMesh>
struct Surface_decomposition {
  Topology<TriangleMesh> topology;
  internal::Indexed_mesh<TriangleMesh> mesh;
  Harmonic_one_forms harmonic;
  Holomorphic_one_forms holomorphic;
  Quadratic_differential phi;
  Zeros zeros;
  Natural_coordinates coordinates;
  Critical_graph critical;
  Cell_decomposition cells;
  std::vector<std::pair<std::string, double>> timings; ///< seconds per stage

  const internal::Mesh_arrays& arrays() const { return mesh.A(); }
};

/// \brief Runs the pipeline up to the cell decomposition on any triangle FaceGraph.
/// \param np optional named parameters:
///   * `vertex_point_map`: the positions (default: the graph's internal point map);
///   * `sparse_linear_solver`: a model of CGAL's `SparseLinearAlgebraWithFactorTraits_d`
///     used for every factorization (the Dirichlet Laplacians of the harmonic forms and
///     the least-squares system of the natural coordinates); default
///     `Default_sparse_solver` (Eigen's simplicial LDLt). Each stage factors its own
///     matrix in turn, so one solver object serves them all.
///     `CGAL_QD/cholmod_solver.h` offers CHOLMOD's supernodal Cholesky.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Surface_decomposition<TriangleMesh> decompose_surface(const TriangleMesh& tm, const Decomposition_options& opt = {},
                                                      const NamedParameters& np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  auto solver = choose_parameter<Default_sparse_solver>(get_parameter(np, CGAL::internal_np::sparse_linear_solver));
  Surface_decomposition<TriangleMesh> S;
  auto clock = std::chrono::steady_clock::now();
  auto stage = [&](const std::string& name) {
    auto now = std::chrono::steady_clock::now();
    if (!S.timings.empty())
      S.timings.back().second = std::chrono::duration<double>(now - clock).count();
    clock = now;
    S.timings.emplace_back(name, 0.0);
    if (opt.progress) opt.progress(name);
  };
  stage("topology");
  S.topology = compute_topology(tm, np);
  require_supported(S.topology);
  S.mesh = internal::index_mesh_np(tm, np);
  const internal::Mesh_arrays& A = S.mesh.A();
  stage("harmonic_one_forms");
  S.harmonic = compute_harmonic_one_forms(A, S.topology.genus, opt.forms, solver);
  stage("holomorphic_one_forms");
  S.holomorphic = compute_holomorphic_one_forms(A, S.harmonic);
  stage("quadratic_differential");
  S.phi = make_quadratic_differential(A, S.harmonic, S.holomorphic, opt.phi);
  stage("zeros");
  if (S.phi.root_form.empty()) {
    S.zeros = find_zeros(A, S.phi.phi, opt.zeros);
  } else {
    // Phi = +-zeta^2: the zeros of zeta, with doubled order (no branch points)
    Zero_options one = opt.zeros;
    one.power = 1;
    S.zeros = find_zeros(A, S.phi.root_form, one);
    for (auto* list : {&S.zeros.zeros, &S.zeros.corner_artefacts, &S.zeros.dipole_artefacts, &S.zeros.parity_artefacts})
      for (Zero& z : *list) { z.order *= 2; z.monodromy_odd = false; }
  }
  stage("natural_coordinates");
  // Im xi where it is a harmonic form's integral (a Strebel differential's leaves)
  std::vector<double> combined;
  const std::vector<double>* leaf_potential = nullptr;
  if (S.phi.leaf_potential_form >= 0) {
    leaf_potential = &S.harmonic.edge_value[S.phi.leaf_potential_form];
  } else if (!S.phi.leaf_potential_combination.empty()) {
    combined.assign(S.harmonic.edge_value[0].size(), 0.0);
    for (std::size_t k = 0; k < S.phi.leaf_potential_combination.size(); ++k)
      if (const int a = S.phi.leaf_potential_combination[k]; a != 0)
        for (std::size_t e = 0; e < combined.size(); ++e) combined[e] += double(a) * S.harmonic.edge_value[k][e];
    leaf_potential = &combined;
  }
  S.coordinates = compute_natural_coordinates(A, S.harmonic, S.phi.phi, S.zeros, leaf_potential, solver);
  stage("critical_graph");
  Critical_graph_options critical = opt.critical;
  critical.closed_leaves_expected = S.phi.closed_leaves_expected;
  critical.prongs_may_return = critical.prongs_may_return && !S.phi.positive_definite;
  S.critical = trace_critical_graph(A, S.coordinates, S.zeros, critical);
  stage("cells");
  S.cells = decompose_into_cells(A, S.coordinates, S.critical, S.phi.closed_leaves_expected);
  stage("done");
  S.timings.pop_back();
  return S;
}

} // namespace CGAL_QD

#endif // CGAL_QD_DECOMPOSE_SURFACE_H

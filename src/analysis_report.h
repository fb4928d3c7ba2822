// The `analyze` report (JSON) of a surface decomposition (its picture: CGAL_QD/plan_svg.h).
#ifndef CGAL_QD_SRC_ANALYSIS_REPORT_H
#define CGAL_QD_SRC_ANALYSIS_REPORT_H

#include "report_json.h"

#include <CGAL_QD/decompose_surface.h>

#include <nlohmann/json.hpp>

#include <string>

namespace cgal_qd_cli {

template <class Mesh>
nlohmann::json analysis_json(const Mesh& m, const CGAL_QD::Surface_decomposition<Mesh>& S) {
  using namespace CGAL_QD;
  const auto& A = S.arrays();
  nlohmann::json j;
  j["topology"] = topology_json(m, S.topology);
  j["holomorphic_forms"] = S.holomorphic.size();
  j["harmonic_forms"] = S.harmonic.size();
  j["quadratic_differential"] = {{"construction", S.phi.construction},
                                 {"positive_definite", S.phi.positive_definite},
                                 {"closed_leaves_expected", S.phi.closed_leaves_expected}};
  auto zero_json = [&](const Zero& z) {
    const auto& p = A.position[z.vertex];
    return nlohmann::json{{"position", {p.x(), p.y(), p.z()}}, {"order", z.order}, {"vertex", z.vertex}};
  };
  j["zeros"] = nlohmann::json::array();
  for (const Zero& z : S.zeros.zeros) j["zeros"].push_back(zero_json(z));
  j["discarded_zeros"] = {{"corner_artefacts", S.zeros.corner_artefacts.size()},
                          {"dipole_artefacts", S.zeros.dipole_artefacts.size()},
                           {"parity_artefacts", S.zeros.parity_artefacts.size()}};
  j["critical_trajectories"] = nlohmann::json::array();
  for (const auto& T : S.critical.trajectories) {
    nlohmann::json t{{"from_zero", T.zero}, {"ends_at", to_string(T.leaf.end)}, {"length", T.leaf.length}};
    if (T.leaf.end == Leaf_end::zero)
      for (std::size_t z = 0; z < S.critical.zeros.size(); ++z)
        if (S.critical.zeros[z].vertex == T.leaf.end_zero) t["to_zero"] = z;
    j["critical_trajectories"].push_back(t);
  }
  j["cells"] = nlohmann::json::array();
  bool rings = false;
  for (const Cell& c : S.cells.cells) {
    j["cells"].push_back({{"kind", to_string(c.kind)},
                          {"area", c.area},
                          {"zeros", std::vector<int>(c.zeros.begin(), c.zeros.end())},
                          {"boundary_loops", std::vector<int>(c.boundary_loops.begin(), c.boundary_loops.end())},
                          {"extent_im_xi", c.h_max - c.h_min}});
    rings = rings || c.kind != Cell_kind::strip;
  }
  j["dual_graph"] = {{"vertices", boost::num_vertices(S.cells.dual)}, {"edges", boost::num_edges(S.cells.dual)}};
  j["natural_coordinates"] = {{"relative_residual", S.coordinates.relative_residual},
                              {"cut_mismatch", S.coordinates.cut_mismatch}};
  if (!S.phi.positive_definite)
    j["warnings"].push_back("C is not positive definite: some boundary loops are not vertical trajectories, "
                            "leaves may close around holes (ring cells) instead of running boundary to boundary");
  nlohmann::json timings;
  for (const auto& t : S.timings) timings[t.first] = t.second;
  j["timings"] = timings;
  return j;
}

} // namespace cgal_qd_cli

#endif

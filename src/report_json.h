// JSON and text renderings of the pipeline's results for the command-line program.
#ifndef CGAL_QD_SRC_REPORT_JSON_H
#define CGAL_QD_SRC_REPORT_JSON_H

#include <CGAL_QD/topology.h>

#include <nlohmann/json.hpp>

#include <ostream>

namespace cgal_qd_cli {

template <class Mesh>
nlohmann::json topology_json(const Mesh& m, const CGAL_QD::Topology<Mesh>& T) {
  nlohmann::json t;
  t["class"] = CGAL_QD::to_string(T.surface_class);
  t["genus"] = T.genus;
  t["euler_characteristic"] = T.euler_characteristic;
  t["vertices"] = T.vertices;
  t["faces"] = T.faces;
  t["edges"] = T.edges;
  t["components"] = T.components;
  t["manifold"] = T.manifold;
  t["degenerate_faces"] = T.degenerate_faces;
  t["area"] = T.area;
  t["bbox"] = {T.bbox[0], T.bbox[1], T.bbox[2], T.bbox[3], T.bbox[4], T.bbox[5]};
  t["planar"] = T.planar;
  nlohmann::json loops = nlohmann::json::array();
  for (const auto& L : T.boundary_loops)
    loops.push_back({{"length", L.length}, {"vertices", L.halfedges.size()}, {"outer", L.is_outer}});
  t["boundary_loops"] = loops;
  if (!T.reason.empty()) t["reason"] = T.reason;
  return t;
}

template <class Mesh>
void print_topology(std::ostream& os, const Mesh& m, const CGAL_QD::Topology<Mesh>& T) {
  os << "class:                " << CGAL_QD::to_string(T.surface_class) << "\n";
  if (!T.reason.empty()) os << "reason:               " << T.reason << "\n";
  os << "vertices/edges/faces: " << T.vertices << " / " << T.edges << " / " << T.faces << "\n";
  os << "euler characteristic: " << T.euler_characteristic << "\n";
  os << "genus:                " << T.genus << "\n";
  os << "boundary loops:       " << T.boundary_loops.size() << "\n";
  for (std::size_t i = 0; i < T.boundary_loops.size(); ++i)
    os << "  loop " << i << ": " << T.boundary_loops[i].halfedges.size() << " vertices, length "
       << T.boundary_loops[i].length << (T.boundary_loops[i].is_outer ? " (outer)" : "") << "\n";
  os << "area:                 " << T.area << "\n";
  os << "bbox:                 [" << T.bbox[0] << ", " << T.bbox[1] << ", " << T.bbox[2] << "] - [" << T.bbox[3]
     << ", " << T.bbox[4] << ", " << T.bbox[5] << "]\n";
}

} // namespace cgal_qd_cli

#endif

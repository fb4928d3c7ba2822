// Loading whatever the user gives on the command line into one triangle mesh.
#ifndef CGAL_QD_SRC_DOMAIN_INPUT_H
#define CGAL_QD_SRC_DOMAIN_INPUT_H

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/geographic_projection.h>
#include <CGAL_QD/mesh_io.h>

#include <memory>

#include <optional>
#include <string>

namespace cgal_qd_cli {

struct Input_options {
  std::string geographic = "auto"; // auto | yes | no
  double max_edge = 0;             // 0: automatic
  std::size_t target_faces = 20000;
};

/// A domain ready for the pipeline: the triangle mesh and, for planar inputs,
/// where it came from.
struct Loaded_domain {
  CGAL_QD::Surface_mesh mesh;
  bool from_polygon = false;
  bool geographic = false;
  std::string projection; // description of the lon/lat -> metres transform, if any
  std::shared_ptr<CGAL_QD::Geographic_projection> polygon_projection; // to write outputs back in lon/lat
};

Loaded_domain load_domain(const std::string& path, const Input_options& opt);

} // namespace cgal_qd_cli

#endif

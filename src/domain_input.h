// Loading whatever the user gives on the command line into one triangle mesh.
#ifndef CGAL_QD_SRC_DOMAIN_INPUT_H
#define CGAL_QD_SRC_DOMAIN_INPUT_H

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/geographic_projection.h>
#include <CGAL_QD/mesh_io.h>
#include <CGAL_QD/polygon_domain.h>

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

/// The polygon reader's options for the command-line options `opt`.
CGAL_QD::Polygon_read_options polygon_read_options(const Input_options& opt);

// ---- checks of the numeric arguments, before the long computations

/// The number written in `text` (all of it, e.g. "0.15", "1e-2"; "nan" and "inf"
/// are numbers for the checks below to refuse). Throws CGAL_QD::invalid_argument
/// (exit 5) naming `option` if it is not a number.
double parse_number(const std::string& text, const std::string& option);

/// Throws CGAL_QD::invalid_argument unless `radius` is a positive finite number.
void check_radius(double radius, const char* option = "--radius");

/// Throws CGAL_QD::invalid_argument (exit 5) if a tool of radius `radius` that keeps
/// `clearance` (negative: the radius) from the boundary does not fit in the domain:
/// the radius exceeds the diagonal of the domain's bounding box, or no vertex or
/// face centroid of the mesh is farther than the clearance from the boundary (the
/// straight-line distance: exact for planar domains, a lower bound of the distance
/// along a curved surface). Closed surfaces have no boundary: only the first test.
void check_tool_fits(const CGAL_QD::Surface_mesh& mesh, double radius, double clearance);

} // namespace cgal_qd_cli

#endif

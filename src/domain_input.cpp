#include "domain_input.h"

#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/polygon_domain.h>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

#include <cmath>
#include <cctype>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace cgal_qd_cli {

CGAL_QD::Polygon_read_options polygon_read_options(const Input_options& opt) {
  CGAL_QD::Polygon_read_options ro;
  ro.geographic = opt.geographic == "yes"  ? CGAL_QD::Polygon_read_options::Geographic::yes
                  : opt.geographic == "no" ? CGAL_QD::Polygon_read_options::Geographic::no
                                           : CGAL_QD::Polygon_read_options::Geographic::automatic;
  return ro;
}

Loaded_domain load_domain(const std::string& path, const Input_options& opt) {
  Loaded_domain d;
  if (CGAL_QD::is_mesh_file(path)) {
    CGAL_QD::read_triangle_mesh(path, d.mesh);
    return d;
  }
  CGAL_QD::Polygon_domain poly = CGAL_QD::read_polygon_domain(path, polygon_read_options(opt));
  CGAL_QD::Polygon_meshing_options mo;
  mo.max_edge = opt.max_edge;
  mo.target_faces = opt.target_faces;
  CGAL_QD::mesh_polygon_domain(poly, d.mesh, mo);
  d.from_polygon = true;
  if (poly.projection) {
    d.geographic = true;
    d.projection = poly.projection->description();
    d.polygon_projection = std::make_shared<CGAL_QD::Geographic_projection>(*poly.projection);
  }
  return d;
}

double parse_number(const std::string& text, const std::string& option) {
  // strtod in the "C" locale (the program never calls setlocale): '.' is the decimal point
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0' || std::isspace(static_cast<unsigned char>(text[0])))
    throw CGAL_QD::invalid_argument(option + ": '" + text + "' is not a number");
  return v;
}

void check_radius(double radius, const char* option) {
  if (!std::isfinite(radius) || !(radius > 0)) {
    std::ostringstream s;
    s << option << ": the tool radius must be a positive finite number (got " << radius << ")";
    throw CGAL_QD::invalid_argument(s.str());
  }
}

void check_tool_fits(const CGAL_QD::Surface_mesh& mesh, double radius, double clearance) {
  using K = CGAL_QD::Kernel;
  const double c = clearance < 0 ? radius : clearance;
  CGAL::Bbox_3 box;
  for (auto v : mesh.vertices()) box += mesh.point(v).bbox();
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  std::ostringstream s;
  if (radius > diagonal) {
    s << "--radius " << radius << " is larger than the domain (the diagonal of its bounding box is " << diagonal
      << "); use a smaller tool radius";
    throw CGAL_QD::invalid_argument(s.str());
  }
  std::vector<K::Segment_3> border;
  for (auto h : mesh.halfedges())
    if (mesh.is_border(h)) border.emplace_back(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)));
  if (border.empty()) return;
  using Primitive = CGAL::AABB_segment_primitive<K, std::vector<K::Segment_3>::const_iterator>;
  CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> tree(border.cbegin(), border.cend());
  tree.accelerate_distance_queries();
  double farthest = 0; // the largest distance from a sample of the domain to its boundary
  auto sample = [&](const K::Point_3& p) { farthest = std::max(farthest, std::sqrt(tree.squared_distance(p))); };
  for (auto v : mesh.vertices()) sample(mesh.point(v));
  for (auto f : mesh.faces()) {
    auto h = mesh.halfedge(f);
    sample(CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                          mesh.point(mesh.target(mesh.next(h)))));
  }
  if (c >= farthest) {
    s << (clearance < 0 ? "--radius " : "--clearance ") << c
      << " is too large for this domain: no point of it is farther than " << farthest
      << " from its boundary, so no path can keep that clearance (use a "
      << (clearance < 0 ? "smaller radius, or a smaller --clearance" : "smaller clearance") << ")";
    throw CGAL_QD::invalid_argument(s.str());
  }
}

} // namespace cgal_qd_cli

#include "domain_input.h"

#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/polygon_domain.h>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdlib>
#include <functional>
#include <locale>
#include <set>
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

CGAL_QD::Surface_mesh mesh_polygon_input(const CGAL_QD::Polygon_domain& poly, const Input_options& opt,
                                         const std::string& path,
                                         const std::vector<std::vector<CGAL_QD::Point_2>>& constraint_rings,
                                         const CGAL_QD::Polygon_domain* tool_domain) {
  CGAL_QD::Polygon_meshing_options mo;
  mo.target_faces = opt.target_faces;
  // Meshed at the normalized scale too (power of two: the mesh scaled back is
  // exactly the one of the input coordinates).
  const Normalization n = normalization_for(poly, path);
  CGAL_QD::Polygon_domain scaled;
  scaled.outer = poly.outer;
  scaled.holes = poly.holes;
  apply_normalization(n, scaled);
  for (auto ring : constraint_rings) {
    for (auto& p : ring) p = CGAL_QD::Point_2(n.to_internal(p.x()), n.to_internal(p.y()));
    mo.constraint_rings.push_back(std::move(ring));
  }
  if (tool_domain) {
    mo.tool_domain.outer = tool_domain->outer;
    mo.tool_domain.holes = tool_domain->holes;
    apply_normalization(n, mo.tool_domain);
  }
  mo.max_edge = n.to_internal(opt.max_edge);
  mo.tool_radius = n.to_internal(opt.tool_radius);
  CGAL_QD::Surface_mesh mesh;
  CGAL_QD::mesh_polygon_domain(scaled, mesh, mo);
  for (auto v : mesh.vertices()) mesh.point(v) = n.to_input(mesh.point(v));
  return mesh;
}

Loaded_domain load_domain(const std::string& path, const Input_options& opt, bool mesh_polygon) {
  Loaded_domain d;
  if (CGAL_QD::is_mesh_file(path)) {
    CGAL_QD::read_triangle_mesh(path, d.mesh);
    return d;
  }
  CGAL_QD::Polygon_domain poly = CGAL_QD::read_polygon_domain(path, polygon_read_options(opt));
  if (mesh_polygon) d.mesh = mesh_polygon_input(poly, opt, path);
  d.from_polygon = true;
  if (poly.projection) {
    d.geographic = true;
    d.projection = poly.projection->description();
    d.polygon_projection = std::make_shared<CGAL_QD::Geographic_projection>(*poly.projection);
  }
  d.polygon = std::move(poly);
  return d;
}

Normalization choose_normalization(double diagonal, double max_abs_coordinate, const std::string& input) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  if (!(diagonal >= 1e-150 && diagonal <= 1e150)) {
    s << input << ": the domain is " << diagonal << " across (the diagonal of its bounding box); CGAL_QD works on "
      << "domains between 1e-150 and 1e150 units across: rescale the coordinates (change the unit)";
    throw CGAL_QD::invalid_input(s.str());
  }
  if (diagonal < 1e-9 * max_abs_coordinate) {
    s << input << ": the domain is " << diagonal << " across but lies " << max_abs_coordinate
      << " from the origin: its coordinates keep fewer than 6 significant digits of its shape; translate the "
      << "coordinates close to the origin";
    throw CGAL_QD::invalid_input(s.str());
  }
  Normalization n;
  if (diagonal < 1) {
    int e = 0;
    std::frexp(diagonal, &e); // diagonal = m 2^e, m in [0.5, 1)
    n.unit = std::ldexp(1.0, e - 1); // diagonal / unit in [1, 2)
  }
  return n;
}

void apply_normalization(const Normalization& n, CGAL_QD::Surface_mesh& mesh) {
  if (!n.active()) return;
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    mesh.point(v) = CGAL_QD::Point_3(p.x() / n.unit, p.y() / n.unit, p.z() / n.unit);
  }
}

void apply_normalization(const Normalization& n, CGAL_QD::Polygon_domain& domain) {
  if (!n.active()) return;
  auto scale = [&](std::vector<CGAL_QD::Point_2>& ring) {
    for (auto& p : ring) p = CGAL_QD::Point_2(p.x() / n.unit, p.y() / n.unit);
  };
  scale(domain.outer);
  for (auto& h : domain.holes) scale(h);
}

Normalization normalization_for(const CGAL_QD::Surface_mesh& mesh, const std::string& input) {
  CGAL::Bbox_3 box;
  for (auto v : mesh.vertices()) box += mesh.point(v).bbox();
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  double far = 0;
  for (double c : {box.xmin(), box.xmax(), box.ymin(), box.ymax(), box.zmin(), box.zmax()})
    far = std::max(far, std::abs(c));
  return choose_normalization(diagonal, far, input);
}

Normalization normalization_for(const CGAL_QD::Polygon_domain& poly, const std::string& input) {
  CGAL::Bbox_2 box;
  for (const auto& p : poly.outer) box += p.bbox();
  return choose_normalization(
      std::hypot(box.xmax() - box.xmin(), box.ymax() - box.ymin()),
      std::max({std::abs(box.xmin()), std::abs(box.xmax()), std::abs(box.ymin()), std::abs(box.ymax())}), input);
}

void denormalize_report(nlohmann::json& j, const Normalization& n) {
  if (!n.active()) return;
  static const std::set<std::string> lengths = {
      "length", "length_outside_domain", "length_tool_outside", "lower_bound", "radius", "clearance", "spacing",
      "step", "transversal_length", "worst_reachable_gap", "per_robot_lengths", "position", "bbox", "length_by_tag"};
  static const std::set<std::string> areas = {"area", "domain_area", "covered_area", "uncovered_area", "overlap_area"};
  std::function<void(nlohmann::json&, double)> scale_numbers = [&](nlohmann::json& v, double f) {
    if (v.is_number_float() || v.is_number_integer()) v = v.get<double>() * f;
    else if (v.is_array() || v.is_object())
      for (auto& x : v) scale_numbers(x, f);
  };
  std::function<void(nlohmann::json&)> walk = [&](nlohmann::json& v) {
    if (v.is_object()) {
      for (auto it = v.begin(); it != v.end(); ++it) {
        if (lengths.count(it.key())) scale_numbers(it.value(), n.unit);
        else if (areas.count(it.key())) scale_numbers(it.value(), n.unit * n.unit);
        else walk(it.value());
      }
    } else if (v.is_array()) {
      for (auto& x : v) walk(x);
    }
  };
  walk(j);
}

void denormalize_measures(CGAL_QD::Coverage_measures& m, const Normalization& n) {
  if (!n.active()) return;
  const double u = n.unit, a = n.unit * n.unit;
  for (double* l : {&m.radius, &m.length, &m.lower_bound, &m.length_outside_domain, &m.length_tool_outside,
                    &m.length_lane, &m.length_turn, &m.length_transfer, &m.length_perimeter, &m.length_passage,
                    &m.sample_spacing})
    *l *= u;
  for (double* x : {&m.domain_area, &m.covered_area, &m.uncovered_area, &m.overlap_area, &m.coverage_error_bound}) *x *= a;
  for (double& l : m.robot_lengths) l *= u;
}

void denormalize_point_coverage(CGAL_QD::Point_coverage& c, const Normalization& n,
                                const CGAL_QD::Geographic_projection* projection) {
  c.worst_reachable_gap *= n.unit;
  for (CGAL_QD::Point_3& p : c.missed) {
    p = n.to_input(p);
    if (projection) {
      const CGAL_QD::Point_2 q = projection->inverse(p.x(), p.y());
      p = CGAL_QD::Point_3(q.x(), q.y(), 0);
    }
  }
}

void denormalize_path(CGAL_QD::Coverage_path& path, const Normalization& n) {
  if (!n.active()) return;
  for (auto& p : path.points) p = n.to_input(p);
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
  // the largest distance from a sample of the domain to its boundary, as far as the
  // first sample beyond c (the domain then holds the tool; it is all the message needs)
  double farthest = 0;
  auto sample = [&](const K::Point_3& p) {
    farthest = std::max(farthest, std::sqrt(tree.squared_distance(p)));
    return farthest > c;
  };
  for (auto f : mesh.faces()) {
    auto h = mesh.halfedge(f);
    if (sample(CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                              mesh.point(mesh.target(mesh.next(h))))))
      return;
  }
  for (auto v : mesh.vertices())
    if (sample(mesh.point(v))) return;
  if (c >= farthest) {
    s << (clearance < 0 ? "--radius " : "--clearance ") << c
      << " is too large for this domain: no point of it is farther than " << farthest
      << " from its boundary, so no path can keep that clearance (use a "
      << (clearance < 0 ? "smaller radius, or a smaller --clearance" : "smaller clearance") << ")";
    throw CGAL_QD::invalid_argument(s.str());
  }
}

} // namespace cgal_qd_cli

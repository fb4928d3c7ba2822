// A field planned with straight lanes: the flat quadratic differential
// e^{2i theta} dz^2 (CGAL_QD/flat_differential.h). The field is meshed inside a
// rectangle along the sweep direction; the rectangle's rectangle map gives straight
// leaves, and the faces outside the field and inside its holes are islands that cut
// the lanes and that the path goes round. The two sweep directions the boustrophedon
// planner estimates best are planned, and the shorter path is kept.
// Writes the path (CSV: x,y,z,tag per point) and its picture (SVG).
//
//   plan_field_straight_lanes [DOMAIN.wkt] [RADIUS] [OUT.csv] [OUT.svg]
//
// Without arguments: the three-hole donut of include/CGAL_QD/synthetic_domains.h,
// radius 0.15, straight_path.csv and straight_plan.svg in the current directory.
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/flat_differential.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/path_io.h>
#include <CGAL_QD/plan_svg.h>
#include <CGAL_QD/polygon_domain.h>
#include <CGAL_QD/synthetic_domains.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>

int main(int argc, char** argv) {
  try {
    const std::string path_file = argc > 3 ? argv[3] : "straight_path.csv";
    const std::string svg_file = argc > 4 ? argv[4] : "straight_plan.svg";
    const CGAL_QD::Polygon_domain field =
        argc > 1 ? CGAL_QD::read_polygon_domain(argv[1]) : CGAL_QD::three_hole_donut();
    const double radius = argc > 2 ? std::stod(argv[2]) : 0.15;

    // the field itself, for the measures and for the safety net's check points
    CGAL_QD::Polygon_meshing_options meshing;
    meshing.tool_radius = radius;
    const CGAL_QD::Surface_mesh field_mesh = CGAL_QD::mesh_polygon_domain(field, meshing);

    // (on the heap, not moved: the decomposition refers to its mesh)
    struct Candidate {
      double angle = 0;
      CGAL_QD::Surface_mesh mesh;
      std::optional<CGAL_QD::Surface_decomposition<CGAL_QD::Surface_mesh>> decomposition;
      CGAL_QD::Coverage_plan plan;
    };
    std::unique_ptr<Candidate> best;
    for (double angle : CGAL_QD::flat_sweep_angles(field, radius, radius, 2)) {
      // 1. the field inside a rectangle along the sweep, its outline and holes meshed through
      const CGAL_QD::Flat_enclosure enclosure = CGAL_QD::flat_enclosure(field, angle, 2 * radius);
      CGAL_QD::Polygon_meshing_options m = meshing;
      m.constraint_rings = enclosure.rings;
      m.tool_domain = field; // (the fine band inside the field only: outside, the lanes are cut away)
      auto candidate = std::make_unique<Candidate>();
      Candidate& c = *candidate;
      c.angle = angle;
      c.mesh = CGAL_QD::mesh_polygon_domain(enclosure.rectangle, m);

      // 2. the decomposition of the rectangle: one cell, straight leaves across the
      // sweep (its corners are the disk's: u = 0 on the first side, 1 on the third)
      CGAL_QD::Decomposition_options d;
      for (const CGAL_QD::Point_2& p : enclosure.rectangle.outer) d.forms.disk_corner_points.push_back({p.x(), p.y(), 0});
      c.decomposition.emplace(CGAL_QD::decompose_surface(c.mesh, d));

      // 3. the path: what lies outside the field is an island
      CGAL_QD::Coverage_options options;
      options.radius = radius;
      options.island_faces = CGAL_QD::faces_outside_domain(c.mesh, field);
      options.margin = CGAL_QD::flat_lane_margin; // straight lanes: their gaps are exact
      for (auto v : field_mesh.vertices()) options.check_points.push_back(field_mesh.point(v));
      c.plan = CGAL_QD::plan_coverage_path(*c.decomposition, options);
      std::cout << "sweep " << angle << " deg: " << c.plan.lanes << " lanes, length " << c.plan.path.length() << "\n";
      if (!best || c.plan.path.length() < best->plan.path.length()) best = std::move(candidate);
    }
    if (!best) throw CGAL_QD::invalid_input("no sweep direction to plan");

    // 4. what it achieves, measured on the path itself
    const CGAL_QD::Coverage_measures m = CGAL_QD::measure_coverage(field_mesh, best->plan.path, radius);
    std::cout << "kept sweep " << best->angle << " deg: length " << m.length << " (" << m.length_ratio
              << " x A/2r), coverage " << 100 * m.coverage_rate << " %, overlap " << 100 * m.overlap_rate << " %\n";

    // 5. the path and its picture
    CGAL_QD::write_path(path_file, best->plan.path);
    CGAL_QD::write_plan_svg(svg_file, *best->decomposition, best->plan, radius);
    std::cout << "wrote " << path_file << " and " << svg_file << "\n";
    return m.coverage_rate > 0.95 ? 0 : 1;
  } catch (const CGAL_QD::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return e.exit_code();
  }
}

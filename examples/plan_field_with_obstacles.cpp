// A field with obstacles: the paper's three-hole donut, planned with the default
// guaranteed-coverage spacing for a tool of radius 0.15, on CGAL::Surface_mesh; small
// obstacles become islands.
// Writes the path (CSV: x,y,z,tag per point) and its picture (SVG).
//
//   plan_field_with_obstacles [DOMAIN.wkt] [RADIUS] [OUT.csv] [OUT.svg]
//
// Without arguments: the three-hole donut of include/CGAL_QD/synthetic_domains.h
// (the same as examples/data/three_hole_donut.wkt), radius 0.15, field_path.csv
// and field_plan.svg in the current directory.
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/islands.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/path_io.h>
#include <CGAL_QD/plan_svg.h>
#include <CGAL_QD/polygon_domain.h>
#include <CGAL_QD/synthetic_domains.h>

#include <iostream>
#include <string>

int main(int argc, char** argv) {
  try {
    const std::string path_file = argc > 3 ? argv[3] : "field_path.csv";
    const std::string svg_file = argc > 4 ? argv[4] : "field_plan.svg";

    // 1. the domain: a polygon with holes (WKT, GeoJSON or CGAL text). Holes at most
    //    a tenth of the field across are islands: meshed through, so that a pole does
    //    not draw the lanes of the whole field into it, and gone round by the path.
    //    The mesh is made for the tool: edges of radius/2 near the boundary and the
    //    islands, coarser inside.
    CGAL_QD::Polygon_domain domain =
        argc > 1 ? CGAL_QD::read_polygon_domain(argv[1]) : CGAL_QD::three_hole_donut();
    const double radius = argc > 2 ? std::stod(argv[2]) : 0.15;
    const CGAL_QD::Island_split split = CGAL_QD::split_islands(domain, 0.1 * CGAL_QD::outer_diameter(domain));
    CGAL_QD::Polygon_meshing_options meshing;
    meshing.tool_radius = radius;
    const CGAL_QD::Surface_mesh field = CGAL_QD::mesh_polygon_domain(domain, meshing); // for the measures
    meshing.constraint_rings = split.islands;
    CGAL_QD::Surface_mesh mesh = CGAL_QD::mesh_polygon_domain(split.domain, meshing);
    std::cout << split.islands.size() << " of " << domain.holes.size() << " holes are islands\n";

    // 2. the quadratic differential, its zeros and the cells they bound
    auto decomposition = CGAL_QD::decompose_surface(mesh);
    std::cout << decomposition.zeros.zeros.size() << " zeros, " << decomposition.cells.cells.size() << " cells\n";

    // 3. one continuous path: each strip cell is swept twice, in two interlaced passes
    CGAL_QD::Coverage_options options;
    options.radius = radius;
    options.islands = split.islands;
    CGAL_QD::Coverage_plan plan = CGAL_QD::plan_coverage_path(decomposition, options);

    // 4. what it achieves, measured on the path itself
    CGAL_QD::Coverage_measures m = CGAL_QD::measure_coverage(field, plan.path, radius);
    std::cout << plan.lanes << " lanes, length " << m.length << " (" << m.length_ratio << " x A/2r), coverage "
              << 100 * m.coverage_rate << " %, overlap " << 100 * m.overlap_rate << " %\n";

    // 5. the path and its picture
    CGAL_QD::write_path(path_file, plan.path);
    CGAL_QD::write_plan_svg(svg_file, decomposition, plan, radius);
    std::cout << "wrote " << path_file << " and " << svg_file << "\n";
    return m.coverage_rate > 0.95 ? 0 : 1;
  } catch (const CGAL_QD::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return e.exit_code();
  }
}

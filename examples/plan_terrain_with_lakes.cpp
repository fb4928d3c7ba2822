// A terrain with lakes: a height field (a surface in 3D, not a plane) with three
// holes, e.g. a field on a hillside to be sprayed around its ponds. The distances
// (lane spacing, clearance from the shores) are measured on the surface. Writes
// the path (CSV: x,y,z,tag per point) and its picture (SVG, seen from above).
//
//   plan_terrain_with_lakes [TERRAIN.off] [RADIUS] [OUT.csv] [OUT.svg]
//
// Without a mesh file: the terrain of include/CGAL_QD/synthetic_domains.h with
// about 20 k triangles (examples/data/terrain_three_lakes.off is the same terrain
// with 8 k triangles); radius 1.5 m; terrain_path.csv and terrain_plan.svg.
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/mesh_io.h>
#include <CGAL_QD/path_io.h>
#include <CGAL_QD/plan_svg.h>
#include <CGAL_QD/synthetic_domains.h>

#include <iostream>
#include <string>

int main(int argc, char** argv) {
  try {
    const double radius = argc > 2 ? std::stod(argv[2]) : 1.5;
    const std::string path_file = argc > 3 ? argv[3] : "terrain_path.csv";
    const std::string svg_file = argc > 4 ? argv[4] : "terrain_plan.svg";

    // 1. the surface: any triangle mesh file (OFF, OBJ, PLY, STL), checked on reading
    CGAL_QD::Surface_mesh terrain;
    if (argc > 1)
      CGAL_QD::read_triangle_mesh(argv[1], terrain);
    else
      terrain = CGAL_QD::terrain_with_three_lakes(20000);

    // 2. the decomposition: an annulus-like domain with three holes (genus 0, four
    //    boundary loops), so Phi has zeros and the cells are strips between them
    auto decomposition = CGAL_QD::decompose_surface(terrain);
    std::cout << CGAL_QD::to_string(decomposition.topology.surface_class) << ", "
              << decomposition.topology.boundary_loops.size() << " boundary loops: "
              << decomposition.zeros.zeros.size() << " zeros, " << decomposition.cells.cells.size() << " cells\n";

    // 3. the path, keeping the tool radius from the shores and the field's edge
    CGAL_QD::Coverage_options options;
    options.radius = radius;
    CGAL_QD::Coverage_plan plan = CGAL_QD::plan_coverage_path(decomposition, options);

    // 4. the measures (on a surface: 3D distances to the path)
    CGAL_QD::Coverage_measures m = CGAL_QD::measure_coverage(terrain, plan.path, radius);
    std::cout << plan.lanes << " lanes, length " << m.length << " m, coverage " << 100 * m.coverage_rate
              << " % (" << m.method << "), overlap " << 100 * m.overlap_rate << " %\n";
    for (const std::string& w : plan.warnings) std::cout << "warning: " << w << "\n";

    // 5. the path and its picture
    CGAL_QD::write_path(path_file, plan.path);
    CGAL_QD::write_plan_svg(svg_file, decomposition, plan, radius);
    std::cout << "wrote " << path_file << " and " << svg_file << "\n";
    return m.coverage_rate > 0.9 ? 0 : 1;
  } catch (const CGAL_QD::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return e.exit_code();
  }
}

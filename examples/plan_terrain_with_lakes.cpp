// A terrain with lakes: a height field (a surface in 3D, not a plane) with three
// holes, e.g. a field on a hillside to be sprayed around its ponds. The distances
// (lane spacing, clearance from the shores) are measured on the surface. The lakes
// are planned as holes and filled as islands, and the shorter path kept. Writes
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
#include <CGAL_QD/mesh_islands.h>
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

    // 2. the lakes as holes, or filled as islands: as holes every lake draws a fan of
    //    lanes from the whole terrain; filled (faired patches), the decomposition sees
    //    a disk and the lanes are only cut at the shores. Plan both, keep the better.
    const CGAL_QD::Mesh_loop_diameters loops = CGAL_QD::mesh_loop_diameters(terrain);
    CGAL_QD::Mesh_island_fill lakes_filled =
        CGAL_QD::fill_mesh_islands(terrain, CGAL_QD::every_hole_island_size(loops.holes));
    auto with_holes = CGAL_QD::decompose_surface(terrain);
    auto with_islands = CGAL_QD::decompose_surface(lakes_filled.filled);
    std::cout << CGAL_QD::to_string(with_holes.topology.surface_class) << ", "
              << with_holes.topology.boundary_loops.size() << " boundary loops: " << with_holes.zeros.zeros.size()
              << " zeros, " << with_holes.cells.cells.size() << " cells; with the " << lakes_filled.island_hole.size()
              << " lakes filled: " << with_islands.zeros.zeros.size() << " zeros, " << with_islands.cells.cells.size()
              << " cells\n";

    // 3. the paths, keeping the tool radius from the shores and the field's edge
    CGAL_QD::Coverage_options options;
    options.radius = radius;
    CGAL_QD::Coverage_plan plan = CGAL_QD::plan_coverage_path(with_holes, options);
    CGAL_QD::Coverage_options island_options = options;
    island_options.island_faces = lakes_filled.island_faces;
    CGAL_QD::Coverage_plan island_plan = CGAL_QD::plan_coverage_path(with_islands, island_options);
    std::cout << "lakes as holes: " << plan.path.length() << " m; as islands: " << island_plan.path.length() << " m\n";
    const bool islands_win = CGAL_QD::better_plan(island_plan, plan, options);
    if (islands_win) plan = std::move(island_plan);
    const auto& decomposition = islands_win ? with_islands : with_holes;

    // 4. the measures, on the terrain with its lakes (on a surface: 3D distances to the path)
    CGAL_QD::Coverage_measures m = CGAL_QD::measure_coverage(terrain, plan.path, radius);
    std::cout << "kept the lakes as " << (islands_win ? "islands" : "holes") << ": " << plan.lanes
              << " lanes, length " << m.length << " m, coverage " << 100 * m.coverage_rate << " % (" << m.method
              << "), overlap " << 100 * m.overlap_rate << " %\n";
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

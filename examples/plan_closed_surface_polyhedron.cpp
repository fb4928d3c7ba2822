// A closed surface of genus 2 (an inspection crawler on a part), on
// CGAL::Polyhedron_3: the algorithms take any triangle FaceGraph. The quadratic
// differential is a Strebel differential, so the cells are cylinders swept by
// spirals. Writes the path (OBJ polyline) and its picture (SVG: the surface seen
// along its thinnest axis, hidden parts of the path hidden).
//
//   plan_closed_surface_polyhedron MESH.off [RADIUS] [OUT.obj] [OUT.svg]
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/mesh_io.h>
#include <CGAL_QD/path_io.h>
#include <CGAL_QD/plan_svg.h>
#include <CGAL_QD/remesh_for_tool.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <iostream>
#include <string>

using Polyhedron = CGAL::Polyhedron_3<CGAL::Exact_predicates_inexact_constructions_kernel>;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " MESH.off [RADIUS] [OUT.obj] [OUT.svg]\n";
    return 2;
  }
  try {
    const double radius = argc > 2 ? std::stod(argv[2]) : 0.03;
    const std::string path_file = argc > 3 ? argv[3] : "surface_path.obj";
    const std::string svg_file = argc > 4 ? argv[4] : "surface_plan.svg";

    Polyhedron surface;
    CGAL_QD::read_triangle_mesh(argv[1], surface);
    // A mesh with edges longer than the tool radius does not resolve the lane spacing
    // (on eight.off, mean edge 0.07 for a radius of 0.03, 3 % of the surface is
    // missed): remesh it to edges of about half the radius first.
    const CGAL_QD::Tool_remeshing remeshing = CGAL_QD::remesh_for_tool(surface, radius);
    if (remeshing.done)
      std::cout << "remeshed to edges of " << remeshing.target_edge << ": " << CGAL::num_faces(surface) << " triangles\n";
    auto decomposition = CGAL_QD::decompose_surface(surface);
    std::cout << CGAL_QD::to_string(decomposition.topology.surface_class) << ", genus "
              << decomposition.topology.genus << ": " << decomposition.phi.construction << "\n"
              << decomposition.zeros.zeros.size() << " zeros, " << decomposition.cells.cells.size() << " cells\n";
    for (const CGAL_QD::Cell& c : decomposition.cells.cells)
      std::cout << "  " << CGAL_QD::to_string(c.kind) << " of area " << c.area << "\n";

    CGAL_QD::Coverage_options options;
    options.radius = radius;
    CGAL_QD::Coverage_plan plan = CGAL_QD::plan_coverage_path(decomposition, options);
    CGAL_QD::Coverage_measures m = CGAL_QD::measure_coverage(surface, plan.path, radius);
    std::cout << plan.lanes << " lanes, coverage " << 100 * m.coverage_rate << " % (" << m.method
              << " distances), length " << m.length << "\n";

    CGAL_QD::write_path(path_file, plan.path);
    CGAL_QD::write_plan_svg(svg_file, decomposition, plan, radius);
    std::cout << "wrote " << path_file << " and " << svg_file << "\n";
    return m.coverage_rate > 0.9 ? 0 : 1;
  } catch (const CGAL_QD::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return e.exit_code();
  }
}

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/mesh_io.h>
#include <CGAL_QD/topology.h>
#include <iostream>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  CGAL_QD::Surface_mesh m;
  CGAL_QD::read_triangle_mesh(argv[1], m);
  auto T = CGAL_QD::compute_topology(m);
  std::cout << CGAL_QD::to_string(T.surface_class) << " genus " << T.genus << "\n";
  return T.genus == 2 ? 0 : 1;
}

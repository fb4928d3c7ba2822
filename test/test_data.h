// Bundled test meshes (test/data, sources in test/data/README), shared by the test files.
#ifndef CGAL_QD_TEST_DATA_H
#define CGAL_QD_TEST_DATA_H

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/mesh_io.h>

#include <string>

namespace CGAL_QD_test {

inline std::string data(const std::string& f) { return std::string(CGAL_QD_TEST_DATA_DIR) + "/" + f; }

inline CGAL_QD::Surface_mesh mesh_file(const std::string& f) {
  CGAL_QD::Surface_mesh m;
  CGAL_QD::read_triangle_mesh(data(f), m);
  return m;
}

} // namespace CGAL_QD_test

#endif

#include "domain_input.h"

namespace cgal_qd_cli {

Loaded_domain load_domain(const std::string& path, const Input_options& opt) {
  Loaded_domain d;
  CGAL_QD::read_triangle_mesh(path, d.mesh);
  return d;
}

} // namespace cgal_qd_cli

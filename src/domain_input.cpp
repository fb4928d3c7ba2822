#include "domain_input.h"

#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/polygon_domain.h>

namespace cgal_qd_cli {

Loaded_domain load_domain(const std::string& path, const Input_options& opt) {
  Loaded_domain d;
  if (CGAL_QD::is_mesh_file(path)) {
    CGAL_QD::read_triangle_mesh(path, d.mesh);
    return d;
  }
  CGAL_QD::Polygon_read_options ro;
  ro.geographic = opt.geographic == "yes"  ? CGAL_QD::Polygon_read_options::Geographic::yes
                  : opt.geographic == "no" ? CGAL_QD::Polygon_read_options::Geographic::no
                                           : CGAL_QD::Polygon_read_options::Geographic::automatic;
  CGAL_QD::Polygon_domain poly = CGAL_QD::read_polygon_domain(path, ro);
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

} // namespace cgal_qd_cli

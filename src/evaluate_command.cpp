// cgal_qd evaluate: the measures of any coverage path on a domain.
#include "commands.h"
#include "output_files.h"

#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/path_io.h>
#include <CGAL_QD/report_json.h>

#include <nlohmann/json.hpp>

#include <iostream>

namespace cgal_qd_cli {

int run_evaluate(const std::string& domain_path, const std::string& path_file, double radius, bool json,
                 const Input_options& in_opt, const std::string& report_file, bool check) {
  check_radius(radius);  // before the (possibly slow) meshing
  Output_files outputs;
  outputs.add_input(domain_path);
  outputs.add_input(path_file);
  const std::string report_tmp = outputs.add(report_file, "--report");
  Loaded_domain d = load_domain(domain_path, in_opt);
  CGAL_QD::Path_read_options ro;
  if (d.polygon_projection) {
    auto proj = d.polygon_projection;
    ro.from_file = [proj](const CGAL_QD::Point_2& p) { return proj->forward(p); };
  }
  CGAL_QD::Coverage_path path = CGAL_QD::read_path(path_file, ro);
  // measured at unit scale like plan computes, reported in input units
  const Normalization n = normalization_for(d.mesh, domain_path);
  apply_normalization(n, d.mesh);
  for (auto& p : path.points) p = CGAL_QD::Point_3(p.x() / n.unit, p.y() / n.unit, p.z() / n.unit);
  CGAL_QD::Coverage_measures m = CGAL_QD::measure_coverage(d.mesh, path, n.to_internal(radius));
  denormalize_measures(m, n);
  nlohmann::json j = CGAL_QD::to_json(m);
  CGAL_QD::Point_coverage pc;
  if (check) {
    pc = CGAL_QD::check_point_coverage(d.mesh, path, n.to_internal(radius));
    denormalize_point_coverage(pc, n, d.polygon_projection.get());
    j["point_check"] = CGAL_QD::to_json(pc);
  }
  j["input"] = domain_path;
  j["path_file"] = path_file;
  if (d.geographic) {
    j["projection"] = d.projection;
    j["units"] = "metres";
  }
  if (!report_file.empty()) write_json_report(report_tmp, report_file, j);
  outputs.commit();
  if (json) {
    std::cout << j.dump(2) << "\n";
  } else {
    if (d.geographic) std::cout << "projection:            " << d.projection << " (lengths and areas in metres)\n";
    CGAL_QD::write_measures_text(std::cout, m);
    if (check)
      std::cout << "vertices and centroids: " << pc.points << ", within the radius (+1 %) " << pc.covered
              << ", unreachable by the tool " << pc.unreachable << ", missed " << pc.uncovered_reachable << "\n";
  }
  return 0;
}

} // namespace cgal_qd_cli

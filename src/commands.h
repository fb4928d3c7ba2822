// Subcommands of the cgal_qd program that live outside cgal_qd.cpp.
//
// Each returns the process exit code (0) and reports failures by throwing
// CGAL_QD::Error, which main() turns into a message and its exit code.
#ifndef CGAL_QD_SRC_COMMANDS_H
#define CGAL_QD_SRC_COMMANDS_H

#include "domain_input.h"

#include <CGAL_QD/coverage_path.h>

#include <string>

namespace cgal_qd_cli {

/// `cgal_qd evaluate INPUT PATH --radius R [--json] [--report F]`: the measures
/// (coverage, overlap, length ratio, turns, ...) of any path file (CSV, GeoJSON,
/// OBJ) on the domain INPUT. For a lon/lat polygon domain, CSV and GeoJSON path
/// coordinates are lon/lat too and are projected like the domain. Prints a text
/// report, or JSON with `json`; writes the JSON to `report_file` if it is not empty.
/// \throws CGAL_QD::Error invalid_argument (exit 5) if `radius` is not a positive
/// finite number, invalid_input (exit 2) for a bad domain or path file.
int run_evaluate(const std::string& domain_path, const std::string& path_file, double radius, bool json,
                 const Input_options& in_opt, const std::string& report_file);

/// `cgal_qd plan INPUT --method boustrophedon --radius R ...`: the baseline planner
/// (boustrophedon cellular decomposition) on a planar polygon domain (WKT, GeoJSON,
/// CGAL polygon-with-holes text; meshes are refused). `clearance < 0` means the
/// tool radius. Writes the path to `out_path` (CSV/GeoJSON/OBJ by extension, back in
/// lon/lat for lon/lat inputs; empty: not written), a picture to `svg` (empty: none)
/// and the JSON report to `report_file` (empty: none); prints a summary on stdout.
int run_plan_boustrophedon(const std::string& domain_path, const Input_options& in_opt, double radius,
                           double clearance, const std::string& out_path, const std::string& svg,
                           const std::string& report_file);

/// Throws CGAL_QD::invalid_argument unless `radius` is a positive finite number.
int run_plan_qd(const std::string& input, const Input_options& in_opt, const CGAL_QD::Coverage_options& opt,
                const std::string& out_path, const std::string& svg, const std::string& report_file);

void check_radius(double radius, const char* option = "--radius");

} // namespace cgal_qd_cli

#endif

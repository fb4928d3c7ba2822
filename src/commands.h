// Subcommands of the cgal_qd program that live outside cgal_qd.cpp.
//
// Each returns the process exit code (0) and reports failures by throwing
// CGAL_QD::Error, which main() turns into a message and its exit code.
#ifndef CGAL_QD_SRC_COMMANDS_H
#define CGAL_QD_SRC_COMMANDS_H

#include "domain_input.h"
#include "output_files.h"

#include <CGAL_QD/coverage_path.h>

#include <optional>
#include <string>

namespace cgal_qd_cli {

/// `cgal_qd evaluate INPUT PATH --radius R [--json] [--report F] [--check]`: the
/// measures (coverage, overlap, length ratio, turns, ...) of any path file (CSV,
/// GeoJSON, OBJ) on the domain INPUT; with `check`, also the exact point check
/// (point_coverage.h), which can cost more than the measures. For a lon/lat polygon domain, CSV and GeoJSON path
/// coordinates are lon/lat too and are projected like the domain. Prints a text
/// report, or JSON with `json`; writes the JSON to `report_file` if it is not empty.
/// \throws CGAL_QD::Error invalid_argument (exit 5) if `radius` is not a positive
/// finite number, invalid_input (exit 2) for a bad domain or path file.
int run_evaluate(const std::string& domain_path, const std::string& path_file, double radius, bool json,
                 const Input_options& in_opt, const std::string& report_file, bool check);

/// The boustrophedon planner's own options (`--sweep-angle`, `--objective`).
struct Boustrophedon_cli_options {
  std::optional<double> sweep_angle_deg;  ///< empty: chosen (CGAL_QD::Boustrophedon_options)
  bool fewest_turns = false;              ///< choose the direction with the fewest turns, not the shortest path
};

/// `cgal_qd plan INPUT --method boustrophedon --radius R ...`: the baseline planner
/// (boustrophedon cellular decomposition) on a planar polygon domain (WKT, GeoJSON,
/// CGAL polygon-with-holes text; meshes are refused). `clearance < 0` means the
/// tool radius. Writes the path to `out_path` (CSV/GeoJSON/OBJ by extension, back in
/// lon/lat for lon/lat inputs; empty: not written), a picture to `svg` (empty: none)
/// and the JSON report to `report_file` (empty: none); prints a summary on stdout.
/// With `check` the report also has the exact point check (`point_check`).
/// Warnings go to stderr (the first three) and to the report's `warnings`.
int run_plan_boustrophedon(const std::string& domain_path, const Input_options& in_opt, double radius,
                           double clearance, const Boustrophedon_cli_options& bcd, const std::string& out_path,
                           const std::string& svg, const std::string& report_file, bool check);

/// `cgal_qd plan INPUT --method auto ...`: on a polygon domain, plans with both
/// methods and keeps the better path (higher coverage by more than 0.5 %, else
/// shorter, or with fewer turns when `opt.objective` is turns); the report gets an
/// `auto` block with both candidates. On a mesh, the same as run_plan_qd.
int run_plan_auto(const std::string& input, const Input_options& in_opt, const CGAL_QD::Coverage_options& opt,
                  const Boustrophedon_cli_options& bcd, const std::string& out_path, const std::string& svg,
                  const std::string& report_file, bool check, bool quiet);

/// The temporaries to write the outputs of `plan` to (empty: that output is not
/// asked for), reserved in `outputs` after checking the `-o` format and the places.
struct Plan_outputs {
  std::string path, svg, report;
};
Plan_outputs reserve_plan_outputs(Output_files& outputs, const std::string& input, const std::string& out_path,
                                  const std::string& svg, const std::string& report_file);

/// `cgal_qd plan INPUT --radius R ...` with the quadratic-differential method on
/// any input (mesh, surface or polygon domain): decomposition, lanes, tour, path.
/// Outputs and `check` as for run_plan_boustrophedon. The arguments, the output places and the
/// size of the tool are checked before the computation (CGAL_QD::invalid_argument,
/// exit 5); the outputs are written all or none (see output_files.h). Stage lines, and
/// on a terminal a progress line for the lanes, go to stderr unless `quiet`.
int run_plan_qd(const std::string& input, const Input_options& in_opt, const CGAL_QD::Coverage_options& opt,
                const std::string& out_path, const std::string& svg, const std::string& report_file, bool check,
                bool quiet = false);

} // namespace cgal_qd_cli

#endif

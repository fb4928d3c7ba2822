// cgal_qd plan --method auto: on a polygon domain, plans with both methods (the
// quadratic differential and the boustrophedon baseline) and keeps the better path
// by the objective (--objective length|turns); on a mesh it is the QD method. Each
// method runs as it would alone, into a private temporary directory; the kept
// method's files are then written to the places asked for, all or none, and its
// report gets an `auto` block with both candidates.
#include "commands.h"

#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/mesh_io.h>

#include <nlohmann/json.hpp>

#include <stdlib.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace cgal_qd_cli {

namespace {

namespace fs = std::filesystem;

// A directory of its own under the system's temporary directory, removed with it.
class Private_directory {
public:
  Private_directory() {
    std::string name = (fs::temp_directory_path() / "cgal_qd-auto-XXXXXX").string();
    if (!mkdtemp(name.data())) throw CGAL_QD::invalid_argument("--method auto: cannot create a temporary directory");
    path_ = name;
  }
  Private_directory(const Private_directory&) = delete;
  Private_directory& operator=(const Private_directory&) = delete;
  ~Private_directory() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
  fs::path path_;
};

// One method's run: what it printed (stdout and stderr, captured) and its report.
struct Candidate {
  std::string method;
  bool ok = false;
  std::string out, err, error;
  std::optional<CGAL_QD::Error_kind> error_kind; ///< empty: an internal error

  nlohmann::json report;
  double seconds = 0;
  std::string path_file, svg_file, report_file;
};

void run_captured(Candidate& c, const std::function<int()>& run) {
  std::ostringstream out, err;
  std::streambuf* old_out = std::cout.rdbuf(out.rdbuf());
  std::streambuf* old_err = std::cerr.rdbuf(err.rdbuf());
  const auto t0 = std::chrono::steady_clock::now();
  try {
    run();
    std::ifstream in(c.report_file);
    c.report = nlohmann::json::parse(in);
    c.ok = true;
  } catch (const CGAL_QD::Error& e) {
    c.error = e.what();
    c.error_kind = e.kind();
  } catch (const std::exception& e) {
    c.error = e.what();
  }
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  c.out = out.str();
  c.err = err.str();
}

double measure(const Candidate& c, const char* key) { return c.report.at("measures").at(key).get<double>(); }

// Whether a is the better plan: coverage first (more than half a point apart), then
// the objective, then length.
bool better(const Candidate& a, const Candidate& b, bool fewest_turns) {
  if (!b.ok) return a.ok;
  if (!a.ok) return false;
  const double ca = measure(a, "coverage_rate"), cb = measure(b, "coverage_rate");
  if (std::abs(ca - cb) > 0.005) return ca > cb;
  if (fewest_turns && measure(a, "turns") != measure(b, "turns")) return measure(a, "turns") < measure(b, "turns");
  return measure(a, "length") < measure(b, "length");
}

} // namespace

int run_plan_auto(const std::string& input, const Input_options& in_opt, const CGAL_QD::Coverage_options& opt,
                  const Boustrophedon_cli_options& bcd, const std::string& out_path, const std::string& svg,
                  const std::string& report_file, bool check, bool quiet) {
  if (CGAL_QD::is_mesh_file(input)) return run_plan_qd(input, in_opt, opt, out_path, svg, report_file, check, quiet);
  // the places asked for are checked (and reserved) before either plan
  Output_files outputs;
  const Plan_outputs tmp = reserve_plan_outputs(outputs, input, out_path, svg, report_file);
  const Private_directory dir;
  const std::string path_extension = out_path.empty() ? ".csv" : fs::path(out_path).extension().string();
  std::vector<Candidate> candidates(2);
  candidates[0].method = "quadratic_differential";
  candidates[1].method = "boustrophedon";
  for (Candidate& c : candidates) {
    c.path_file = out_path.empty() ? "" : dir.file(c.method + path_extension);
    c.svg_file = svg.empty() ? "" : dir.file(c.method + ".svg");
    c.report_file = dir.file(c.method + ".json");
    if (!quiet) std::cerr << "cgal_qd: planning with " << (c.method == "boustrophedon" ? "the boustrophedon baseline" : "the quadratic differential") << "\n";
    run_captured(c, [&]() {
      return c.method == "boustrophedon"
                 ? run_plan_boustrophedon(input, in_opt, opt.radius, opt.clearance, bcd, c.path_file, c.svg_file,
                                          c.report_file, check)
                 : run_plan_qd(input, in_opt, opt, c.path_file, c.svg_file, c.report_file, check, true);
    });
  }
  const bool fewest_turns = opt.objective == CGAL_QD::Path_objective::turns;
  const Candidate& kept = better(candidates[1], candidates[0], fewest_turns) ? candidates[1] : candidates[0];
  if (!kept.ok) { // both failed: the QD method's error is the answer
    const Candidate& q = candidates[0];
    std::istringstream err(q.err);
    for (std::string line; std::getline(err, line);)
      if (line.rfind("cgal_qd: error", 0) != 0) std::cerr << line << "\n";
    if (!q.error_kind) throw std::runtime_error(q.error);
    throw CGAL_QD::Error(*q.error_kind, q.error);
  }
  nlohmann::json report = kept.report;
  nlohmann::json all = nlohmann::json::array();
  for (const Candidate& c : candidates) {
    nlohmann::json e = {{"method", c.method}, {"seconds", c.seconds}, {"planned", c.ok}};
    if (c.ok) {
      e["length"] = measure(c, "length");
      e["turns"] = c.report.at("measures").at("turns");
      e["coverage_rate"] = measure(c, "coverage_rate");
      e["overlap_rate"] = measure(c, "overlap_rate");
    } else {
      e["error"] = c.error;
      report["warnings"].push_back("--method auto: " + c.method + " failed: " + c.error);
    }
    all.push_back(e);
  }
  report["auto"] = {{"objective", fewest_turns ? "turns" : "length"}, {"kept", kept.method}, {"candidates", all},
                    {"why", "both methods planned; the kept one has the higher coverage (by more than 0.5 %), "
                            "else the shorter path (objective length) or fewer turns (objective turns)"}};
  if (!out_path.empty()) fs::copy_file(kept.path_file, tmp.path, fs::copy_options::overwrite_existing);
  if (!svg.empty()) fs::copy_file(kept.svg_file, tmp.svg, fs::copy_options::overwrite_existing);
  if (!report_file.empty()) write_json_report(tmp.report, report_file, report);
  // what the kept method printed, without the names of its private files
  std::istringstream err(kept.err);
  for (std::string line; std::getline(err, line);)
    if (line.rfind("wrote ", 0) != 0) std::cerr << line << "\n";
  for (const Candidate& c : candidates)
    if (!c.ok) std::cerr << "cgal_qd: warning: --method auto: " << c.method << " failed: " << c.error << "\n";
  std::cout << kept.out;
  std::cout << "auto: kept " << kept.method;
  const char* separator = " (";
  for (const Candidate& c : candidates)
    if (c.ok) {
      std::cout << separator << c.method << " " << measure(c, "length") << " long, " << measure(c, "turns") << " turns";
      separator = "; ";
    }
  std::cout << ")\n";
  outputs.commit(&std::cerr);
  return 0;
}

} // namespace cgal_qd_cli

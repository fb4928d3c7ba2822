// Loading whatever the user gives on the command line into one triangle mesh.
#ifndef CGAL_QD_SRC_DOMAIN_INPUT_H
#define CGAL_QD_SRC_DOMAIN_INPUT_H

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/geographic_projection.h>
#include <CGAL_QD/mesh_io.h>
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/path.h>
#include <CGAL_QD/point_coverage.h>
#include <CGAL_QD/polygon_domain.h>

#include <nlohmann/json.hpp>

#include <memory>

#include <optional>
#include <string>

namespace cgal_qd_cli {

struct Input_options {
  std::string geographic = "auto"; // auto | yes | no
  double max_edge = 0;             // 0: automatic
  std::size_t target_faces = 20000;
  /// plan, polygon domains: holes at most this wide become islands; negative: each
  /// of CGAL_QD::automatic_island_sizes, the better plan kept; infinity: every hole;
  /// 0: none
  double island_size = -1;
  /// > 0: mesh for a tool of this radius. Polygon domains: edges of radius / 2 near
  /// the boundary, graded coarser inside (Polygon_meshing_options::tool_radius);
  /// meshes (plan): remeshed if coarser than radius / 2, border kept (remesh_for_tool)
  double tool_radius = 0;
  /// plan, polygon domains: the foliations planned, the better path kept: harmonic
  /// (the rectangle map or the harmonic forms), flat (straight lanes:
  /// CGAL_QD/flat_differential.h) or auto (both)
  std::string foliation = "auto";
  /// flat foliation: the best estimated directions planned (flat_sweep_angles); 0: the
  /// two best and the best one's perpendicular
  std::size_t flat_directions = 0;
  std::optional<double> flat_sweep_deg;  ///< flat foliation: this direction only
  /// plan: the candidate runs (island splits, flat directions, other disk corners) are
  /// planned while their total work stays within this budget, the split with the most
  /// islands and the best flat direction first; a run's work is A / (2 R^2), the lower
  /// bound of its path length in tool radii (at least one run is planned)
  double candidate_budget = 500000;
  /// plan, closed surfaces of genus g >= 1: the harmonic basis form (0 .. 2g - 1) whose
  /// Strebel differential -zeta^2 gives the lanes; -1: each form is a candidate, the
  /// better path kept (the lanes of two forms can differ by 10 % and more in length)
  int strebel_form = -1;
  /// plan: the lane margin was given (--lane-margin): every run takes it; otherwise
  /// the flat foliation's runs take CGAL_QD::flat_lane_margin, the others the default
  bool lane_margin_given = false;
};

/// A domain ready for the pipeline: the triangle mesh and, for planar inputs,
/// where it came from.
struct Loaded_domain {
  CGAL_QD::Surface_mesh mesh;
  bool from_polygon = false;
  bool geographic = false;
  std::string projection; // description of the lon/lat -> metres transform, if any
  std::shared_ptr<CGAL_QD::Geographic_projection> polygon_projection; // to write outputs back in lon/lat
  std::optional<CGAL_QD::Polygon_domain> polygon; // planar inputs: the domain, in the mesh's coordinates
};

/// Reads `path`; a polygon domain is meshed unless `mesh_polygon` is false (the
/// caller then meshes `polygon` with `mesh_polygon_input`, e.g. alongside another mesh).
Loaded_domain load_domain(const std::string& path, const Input_options& opt, bool mesh_polygon = true);

/// The mesh of a polygon domain read from `path`, meshed with `opt` at the
/// normalized scale and scaled back; `constraint_rings` (islands) are meshed through.
/// `tool_domain`: where the tool works, when `poly` is more than that (see
/// `Polygon_meshing_options::tool_domain`).
CGAL_QD::Surface_mesh mesh_polygon_input(const CGAL_QD::Polygon_domain& poly, const Input_options& opt,
                                         const std::string& path,
                                         const std::vector<std::vector<CGAL_QD::Point_2>>& constraint_rings = {},
                                         const CGAL_QD::Polygon_domain* tool_domain = nullptr);

/// A rescaling of the domain by a power of two (exact in floating point, so it
/// changes no digit of the geometry) for the computation, and back for every
/// output. The pipeline's tolerances are tuned for domains at least about one unit
/// across: a domain a few 1e-30 across made `plan` hang. A domain smaller than 1
/// is scaled up to between 1 and 2 across; others are left as they are (`unit` 1).
struct Normalization {
  double unit = 1; ///< an input length is `unit` times an internal one
  bool active() const { return unit != 1; }
  double to_internal(double length) const { return length / unit; }
  double to_input(double length) const { return length * unit; }
  CGAL_QD::Point_3 to_input(const CGAL_QD::Point_3& p) const
  {
    return CGAL_QD::Point_3(p.x() * unit, p.y() * unit, p.z() * unit);
  }
};

/// Refuses (invalid_input, exit 2) a domain whose size is not representable with
/// room to spare (below 1e-150 or above 1e150 across, where squared lengths
/// underflow or overflow) or that is too small for its distance from the origin
/// (fewer than ~6 significant digits left of its coordinates); then chooses the
/// power of two of `Normalization` for a domain with bounding-box diagonal `diagonal`.
Normalization choose_normalization(double diagonal, double max_abs_coordinate, const std::string& input);

/// Scales `mesh` by 1/n.unit (exactly: a power of two).
void apply_normalization(const Normalization& n, CGAL_QD::Surface_mesh& mesh);
void apply_normalization(const Normalization& n, CGAL_QD::Polygon_domain& domain);

/// The normalization `choose_normalization()` picks for `mesh`, or for the outer ring of `poly`.
Normalization normalization_for(const CGAL_QD::Surface_mesh& mesh, const std::string& input);
Normalization normalization_for(const CGAL_QD::Polygon_domain& poly, const std::string& input);

/// Scales a report computed on the normalized domain back to input units: the
/// numbers under length keys ("length", "radius", "spacing", "position", "bbox", ...)
/// by n.unit, those under area keys ("area", "covered_area", ...) by n.unit^2.
void denormalize_report(nlohmann::json& j, const Normalization& n);

/// Measures computed on the normalized domain, back in input units.
void denormalize_measures(CGAL_QD::Coverage_measures& m, const Normalization& n);
/// The point check in input units; its missed points also back in lon/lat when
/// the domain was projected (`projection`), as the path file is written.
void denormalize_point_coverage(CGAL_QD::Point_coverage& c, const Normalization& n,
                                const CGAL_QD::Geographic_projection* projection = nullptr);

/// A path computed on the normalized domain, back in input units.
void denormalize_path(CGAL_QD::Coverage_path& path, const Normalization& n);

/// The polygon reader's options for the command-line options `opt`.
CGAL_QD::Polygon_read_options polygon_read_options(const Input_options& opt);

// ---- checks of the numeric arguments, before the long computations

/// The number written in `text` (all of it, e.g. "0.15", "1e-2"; "nan" and "inf"
/// are numbers for the checks below to refuse). Throws CGAL_QD::invalid_argument
/// (exit 5) naming `option` if it is not a number.
double parse_number(const std::string& text, const std::string& option);

/// Throws CGAL_QD::invalid_argument unless `radius` is a positive finite number.
void check_radius(double radius, const char* option = "--radius");

/// Throws CGAL_QD::invalid_argument (exit 5) if a tool of radius `radius` that keeps
/// `clearance` (negative: the radius) from the boundary does not fit in the domain:
/// the radius exceeds the diagonal of the domain's bounding box, or no vertex or
/// face centroid of the mesh is farther than the clearance from the boundary (the
/// straight-line distance: exact for planar domains, a lower bound of the distance
/// along a curved surface). Closed surfaces have no boundary: only the first test.
void check_tool_fits(const CGAL_QD::Surface_mesh& mesh, double radius, double clearance);

} // namespace cgal_qd_cli

#endif

// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_GEOGRAPHIC_PROJECTION_H
#define CGAL_QD_GEOGRAPHIC_PROJECTION_H

/// \file geographic_projection.h
/// Longitude/latitude <-> local metres, for planar domains given in WGS 84
/// (GeoJSON fields, WKT exported from a GIS). Every later stage measures in
/// metres (tool radius, path length, coverage area), so geographic input is
/// projected once, on reading, and paths are mapped back with `inverse()`.

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>

#include <proj.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_QD {

/// \brief A conformal projection of WGS 84 longitude/latitude (degrees) to
/// planar metres around a reference point, backed by PROJ.
///
/// Choice of projection: a *local* transverse Mercator (`+proj=tmerc`) whose
/// central meridian and origin are the reference point, with scale factor 1,
/// rather than the UTM zone of the point. UTM has scale 0.9996 on its central
/// meridian and up to 1.0010 at a zone edge, so a path length or a covered area
/// would be off by up to 0.1 % (0.2 % in area) depending on where in its zone the
/// field happens to lie, and a field straddling a zone border (or in the
/// Norway/Svalbard exceptions) would need special cases. The local projection
/// has scale error about (d/R)^2/2, i.e. below 1e-8 for a domain a few
/// kilometres across, so metres are metres. It is also defined entirely by a
/// PROJ string, so it does not need PROJ's database (`proj.db`) at run time.
/// The price is that the planar coordinates are not a registered CRS; they are
/// metres east/north of the reference point, and `description()` gives the exact
/// PROJ definition for anyone who needs to reproduce them.
///
/// The object owns its own `PJ_CONTEXT` and `PJ` (RAII), so distinct objects can
/// be used from distinct threads; one object is not safe to share between
/// threads (PROJ transformations keep per-object state). Copies build a fresh
/// context and transformation from the reference point; a moved-from object may
/// only be destroyed or assigned to.
class Geographic_projection {
public:
  /// Projection centred at longitude `lon0`, latitude `lat0` (degrees, WGS 84).
  /// Throws `invalid_argument` for a reference outside [-180,180] x (-90,90):
  /// a transverse Mercator centred on a pole is not what anyone means.
  Geographic_projection(double lon0, double lat0) : lon0_(lon0), lat0_(lat0) { create(); }

  Geographic_projection(const Geographic_projection& other)
    : lon0_(other.lon0_), lat0_(other.lat0_) { create(); }

  Geographic_projection(Geographic_projection&& other) noexcept = default;

  Geographic_projection& operator=(const Geographic_projection& other)
  {
    if (this != &other) {
      Geographic_projection copy(other); // strong guarantee: build first, then swap
      *this = std::move(copy);
    }
    return *this;
  }

  Geographic_projection& operator=(Geographic_projection&& other) noexcept = default;

  ~Geographic_projection() = default;

  /// Longitude/latitude (degrees) to metres east/north of the reference point.
  Point_2 forward(double lon, double lat) const
  {
    PJ_COORD c = proj_coord(lon, lat, 0, 0);
    return transform(c, PJ_FWD, lon, lat);
  }
  Point_2 forward(const Point_2& lonlat) const { return forward(lonlat.x(), lonlat.y()); }

  /// Metres east/north of the reference point back to longitude/latitude (degrees).
  Point_2 inverse(double x, double y) const
  {
    PJ_COORD c = proj_coord(x, y, 0, 0);
    return transform(c, PJ_INV, x, y);
  }
  Point_2 inverse(const Point_2& xy) const { return inverse(xy.x(), xy.y()); }

  double reference_longitude() const { return lon0_; }
  double reference_latitude() const { return lat0_; }

  /// The PROJ pipeline used (input: lon, lat in degrees; output: metres).
  std::string proj_definition() const
  {
    // Shortest round-trip form: the string reproduces the projection exactly.
    auto number = [](double v) {
      char buf[32];
      return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    };
    return "+proj=pipeline +step +proj=unitconvert +xy_in=deg +xy_out=rad +step +proj=tmerc +lat_0=" +
           number(lat0_) + " +lon_0=" + number(lon0_) + " +k=1 +x_0=0 +y_0=0 +ellps=WGS84";
  }

  /// A sentence for logs and reports: what the planar coordinates mean.
  std::string description() const
  {
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s << std::setprecision(10)
      << "local transverse Mercator on the WGS 84 ellipsoid, metres east/north of lon "
      << lon0_ << ", lat " << lat0_ << " (" << proj_definition() << ")";
    return s.str();
  }

private:
  struct Context_deleter { void operator()(PJ_CONTEXT* c) const { proj_context_destroy(c); } };
  struct Pj_deleter { void operator()(PJ* p) const { proj_destroy(p); } };

  void create()
  {
    if (!(std::isfinite(lon0_) && std::isfinite(lat0_) && lon0_ >= -180 && lon0_ <= 180 &&
          lat0_ > -90 && lat0_ < 90)) {
      std::ostringstream s;
      s << "cannot centre a projection at lon " << lon0_ << ", lat " << lat0_
        << ": longitude must be in [-180, 180] and latitude in (-90, 90)";
      throw invalid_argument(s.str());
    }
    ctx_.reset(proj_context_create());
    if (!ctx_) throw invalid_argument("PROJ could not create a context (out of memory?)");
    // Errors are reported through exceptions; keep PROJ from printing on stderr.
    proj_log_level(ctx_.get(), PJ_LOG_NONE);
    pj_.reset(proj_create(ctx_.get(), proj_definition().c_str()));
    if (!pj_) {
      throw invalid_argument("PROJ refused the projection '" + proj_definition() + "': " +
                             proj_context_errno_string(ctx_.get(), proj_context_errno(ctx_.get())));
    }
  }

  Point_2 transform(PJ_COORD c, PJ_DIRECTION dir, double in_x, double in_y) const
  {
    if (!pj_) throw invalid_argument("use of a moved-from Geographic_projection");
    proj_errno_reset(pj_.get());
    const PJ_COORD r = proj_trans(pj_.get(), dir, c);
    const double x = r.xy.x, y = r.xy.y;
    if (proj_errno(pj_.get()) != 0 || !std::isfinite(x) || !std::isfinite(y) ||
        x == HUGE_VAL || y == HUGE_VAL) {
      std::ostringstream s;
      s << std::setprecision(12) << "cannot " << (dir == PJ_FWD ? "project" : "unproject")
        << " the point (" << in_x << ", " << in_y << ") with the projection centred at lon "
        << lon0_ << ", lat " << lat0_ << (dir == PJ_FWD ? " (is it a longitude/latitude pair near the domain?)" : "");
      throw invalid_input(s.str());
    }
    return Point_2(x, y);
  }

  double lon0_, lat0_;
  // Declared before pj_ so that the transformation is destroyed before its context.
  std::unique_ptr<PJ_CONTEXT, Context_deleter> ctx_;
  std::unique_ptr<PJ, Pj_deleter> pj_;
};

/// \brief Whether planar coordinates look like longitude/latitude degrees of a
/// robot-sized domain: every x in [-180,180], every y in [-90,90], and the
/// bounding box less than 5 degrees across in both directions.
///
/// This is a heuristic for formats that carry no coordinate system (WKT, CGAL
/// text). One guard is added: a bounding box that lies entirely within
/// [-5,5] x [-5,5] is taken as planar. Such coordinates are far more often a
/// small room or test domain in metres (a 4 m x 3 m kitchen) than a field in
/// the Gulf of Guinea, which is almost all open sea; projecting the former as
/// degrees would turn it into a 400 km domain. Callers that know better pass
/// `Polygon_read_options::Geographic::yes` or `no`.
inline bool looks_geographic(const std::vector<Point_2>& points)
{
  if (points.empty()) return false;
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const Point_2& p : points) {
    const double x = p.x(), y = p.y();
    if (!(x >= -180 && x <= 180 && y >= -90 && y <= 90)) return false; // also rejects NaN
    xmin = (std::min)(xmin, x); xmax = (std::max)(xmax, x);
    ymin = (std::min)(ymin, y); ymax = (std::max)(ymax, y);
  }
  if (xmax - xmin >= 5 || ymax - ymin >= 5) return false;
  if (xmin >= -5 && xmax <= 5 && ymin >= -5 && ymax <= 5) return false; // see the guard above
  return true;
}

} // namespace CGAL_QD

#endif // CGAL_QD_GEOGRAPHIC_PROJECTION_H

// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_SVG_WRITER_H
#define CGAL_QD_INTERNAL_SVG_WRITER_H

// A tiny SVG writer for the pictures of plan_svg.h and of the cgal_qd program:
// world coordinates in, y up; one uniform scale so that shapes are not distorted.
// Point types only need x() and y() (CGAL Point_2 / Point_3; z is ignored).
//
//   std::ofstream os("plan.svg");
//   Svg_writer svg(os);
//   svg.begin({xmin, ymin, xmax, ymax});          // picture of that box, longer side 900 px
//   svg.polygon_with_holes(rings, "#eeeeee", "black", 1.5);
//   svg.polyline(path.points, "#d62728", 1.2);
//   svg.circle(p, 4, "#1f4fd6");
//   svg.end();                                     // also done by the destructor
//
// Stroke widths and radii are in pixels, unless a function says "world": then they
// are in the units of the domain (e.g. the tool swath, 2 delta wide). The `*_px`
// functions take pixel coordinates (origin top left), for legends.

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <locale>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL_QD {
namespace internal {

class Svg_writer {
public:
  /// Writes to `os` (its locale and precision are changed until the writer ends).
  explicit Svg_writer(std::ostream& os) : os_(os), old_locale_(os.getloc()), old_precision_(os.precision()) {
    os_.imbue(std::locale::classic());
    os_ << std::setprecision(7);
  }
  Svg_writer(const Svg_writer&) = delete;
  Svg_writer& operator=(const Svg_writer&) = delete;
  ~Svg_writer() {
    try { end(); } catch (...) {}
  }

  /// Pixels per world unit of the picture of `bbox` whose longer side is `size_px`.
  static double scale_for(const std::array<double, 4>& bbox, double size_px, double margin_px) {
    const double ext = std::max(bbox[2] - bbox[0], bbox[3] - bbox[1]);
    return (ext > 0 && std::isfinite(ext)) ? (size_px - 2 * margin_px) / ext : 1;
  }
  /// {width, height} in pixels of that picture, margins included.
  static std::array<double, 2> picture_size_px(const std::array<double, 4>& bbox, double size_px, double margin_px) {
    const double s = scale_for(bbox, size_px, margin_px);
    return {(bbox[2] - bbox[0]) * s + 2 * margin_px, (bbox[3] - bbox[1]) * s + 2 * margin_px};
  }

  /// Starts the picture of the world box {xmin, ymin, xmax, ymax} (a margin of
  /// `margin_px` pixels is added around it), its longer side `size_px` pixels, with
  /// a band of `extra_bottom_px` pixels below it (for a legend).
  void begin(const std::array<double, 4>& bbox, double size_px = 900, double margin_px = 10,
             double extra_bottom_px = 0) {
    xmin_ = bbox[0];
    ymax_ = bbox[3];
    scale_ = scale_for(bbox, size_px, margin_px);
    margin_ = margin_px;
    const std::array<double, 2> wh = picture_size_px(bbox, size_px, margin_px);
    width_ = wh[0];
    picture_height_ = wh[1];
    const double H = picture_height_ + extra_bottom_px;
    os_ << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width_ << "' height='" << H << "' viewBox='0 0 "
        << width_ << ' ' << H << "'>\n<rect width='100%' height='100%' fill='white'/>\n";
    open_ = true;
  }

  /// Pixels per world unit.
  double scale() const { return scale_; }
  /// Width of the picture, and height of its part above the bottom band, in pixels.
  double width_px() const { return width_; }
  double picture_height_px() const { return picture_height_; }

  /// A closed polygon.
  template <class Points>
  void polygon(const Points& ring, const std::string& fill, const std::string& stroke = "none",
               double stroke_px = 1, double opacity = 1) {
    os_ << "<polygon fill='" << fill << "' stroke='" << stroke << "' stroke-width='" << stroke_px << "'"
        << opacity_attr(opacity) << " points='";
    for (const auto& p : ring) os_ << X(p) << ',' << Y(p) << ' ';
    os_ << "'/>\n";
  }

  /// A polygon with holes (the first ring is the outer one), filled even-odd.
  template <class Rings>
  void polygon_with_holes(const Rings& rings, const std::string& fill, const std::string& stroke = "none",
                          double stroke_px = 1, double opacity = 1) {
    os_ << "<path fill-rule='evenodd' fill='" << fill << "' stroke='" << stroke << "' stroke-width='" << stroke_px
        << "'" << opacity_attr(opacity) << " d='" << path_data(rings) << "'/>\n";
  }

  /// An open polyline, `stroke_px` pixels wide; `dash` is an SVG dash array ("4,3").
  template <class Points>
  void polyline(const Points& pts, const std::string& stroke, double stroke_px = 1, double opacity = 1,
                const std::string& dash = "") {
    polyline_raw(pts, stroke, stroke_px, opacity,
                 dash.empty() ? std::string(" stroke-linejoin='round'")
                              : " stroke-linejoin='round' stroke-dasharray='" + dash + "'");
  }

  /// An open polyline `world_width` domain units wide with round caps and joins:
  /// drawn with width 2 delta it is exactly the area swept by a tool of radius delta.
  template <class Points>
  void swath(const Points& pts, const std::string& stroke, double world_width, double opacity = 0.35) {
    polyline_raw(pts, stroke, world_width * scale_, opacity, " stroke-linecap='round' stroke-linejoin='round'");
  }

  /// A segment.
  template <class P>
  void line(const P& a, const P& b, const std::string& stroke, double stroke_px = 1, const std::string& dash = "") {
    line_px(X(a), Y(a), X(b), Y(b), stroke, stroke_px, dash);
  }

  /// A disk of radius `r_px` pixels.
  template <class P>
  void circle(const P& c, double r_px, const std::string& fill, const std::string& stroke = "none",
              double stroke_px = 1) {
    os_ << "<circle cx='" << X(c) << "' cy='" << Y(c) << "' r='" << r_px << "' fill='" << fill << "' stroke='"
        << stroke << "' stroke-width='" << stroke_px << "'/>\n";
  }

  /// A label at `p`, `size_px` pixels high.
  template <class P>
  void text(const P& p, const std::string& s, double size_px = 12, const std::string& fill = "black") {
    text_px(X(p), Y(p), s, size_px, fill);
  }

  /// Everything drawn until `end_group()` is clipped to the polygon with holes
  /// `rings` (e.g. the tool swath clipped to the domain).
  template <class Rings>
  void begin_clip(const Rings& rings) {
    const std::string id = "clip" + std::to_string(++clip_count_);
    os_ << "<clipPath id='" << id << "'><path clip-rule='evenodd' d='" << path_data(rings) << "'/></clipPath>\n"
        << "<g clip-path='url(#" << id << ")'>\n";
  }
  void end_group() { os_ << "</g>\n"; }

  /// In pixel coordinates: a segment, a rectangle, a disk and a label (baseline at y).
  void line_px(double x1, double y1, double x2, double y2, const std::string& stroke, double stroke_px = 1,
               const std::string& dash = "") {
    os_ << "<line x1='" << x1 << "' y1='" << y1 << "' x2='" << x2 << "' y2='" << y2 << "' stroke='" << stroke
        << "' stroke-width='" << stroke_px << "'";
    if (!dash.empty()) os_ << " stroke-dasharray='" << dash << "'";
    os_ << "/>\n";
  }
  void rect_px(double x, double y, double w, double h, const std::string& fill, const std::string& stroke = "none",
               double opacity = 1) {
    os_ << "<rect x='" << x << "' y='" << y << "' width='" << w << "' height='" << h << "' fill='" << fill
        << "' stroke='" << stroke << "'" << opacity_attr(opacity) << "/>\n";
  }
  void circle_px(double x, double y, double r_px, const std::string& fill, const std::string& stroke = "none") {
    os_ << "<circle cx='" << x << "' cy='" << y << "' r='" << r_px << "' fill='" << fill << "' stroke='" << stroke
        << "'/>\n";
  }
  void text_px(double x, double y, const std::string& s, double size_px = 12, const std::string& fill = "black") {
    os_ << "<text x='" << x << "' y='" << y << "' font-family='sans-serif' font-size='" << size_px << "' fill='"
        << fill << "'>" << escape(s) << "</text>\n";
  }

  /// Closes the document (not the stream) and restores the stream's locale and
  /// precision.
  void end() {
    if (!open_) return;
    open_ = false;
    os_ << "</svg>\n";
    os_.imbue(old_locale_);
    os_.precision(old_precision_);
  }

  /// The world box of a set of rings / point lists: {xmin, ymin, xmax, ymax}.
  template <class Points>
  static void extend_bbox(std::array<double, 4>& b, const Points& pts) {
    for (const auto& p : pts) {
      b[0] = std::min(b[0], double(p.x()));
      b[1] = std::min(b[1], double(p.y()));
      b[2] = std::max(b[2], double(p.x()));
      b[3] = std::max(b[3], double(p.y()));
    }
  }
  static std::array<double, 4> empty_bbox() { return {1e300, 1e300, -1e300, -1e300}; }

private:
  template <class P> double X(const P& p) const { return (double(p.x()) - xmin_) * scale_ + margin_; }
  template <class P> double Y(const P& p) const { return (ymax_ - double(p.y())) * scale_ + margin_; }

  static std::string opacity_attr(double o) {
    if (o >= 1) return "";
    return " opacity='" + std::to_string(o) + "'";
  }
  static std::string escape(const std::string& s) {
    std::string o;
    for (char c : s) {
      if (c == '<') o += "&lt;";
      else if (c == '>') o += "&gt;";
      else if (c == '&') o += "&amp;";
      else if (c == '\'') o += "&apos;";
      else o += c;
    }
    return o;
  }
  template <class Rings>
  std::string path_data(const Rings& rings) const {
    std::ostringstream d;
    d.imbue(std::locale::classic());
    d << std::setprecision(7);
    for (const auto& ring : rings) {
      bool first = true;
      for (const auto& p : ring) {
        d << (first ? 'M' : 'L') << X(p) << ',' << Y(p) << ' ';
        first = false;
      }
      if (!first) d << "Z ";
    }
    return d.str();
  }
  template <class Points>
  void polyline_raw(const Points& pts, const std::string& stroke, double stroke_px, double opacity,
                    const std::string& extra) {
    os_ << "<polyline fill='none' stroke='" << stroke << "' stroke-width='" << stroke_px << "'"
        << opacity_attr(opacity) << extra << " points='";
    for (const auto& p : pts) os_ << X(p) << ',' << Y(p) << ' ';
    os_ << "'/>\n";
  }

  std::ostream& os_;
  std::locale old_locale_;
  std::streamsize old_precision_;
  double xmin_ = 0, ymax_ = 0, scale_ = 1, margin_ = 10, width_ = 0, picture_height_ = 0;
  int clip_count_ = 0;
  bool open_ = false;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_SVG_WRITER_H

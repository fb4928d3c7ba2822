// A tiny SVG writer for the command-line program's pictures (boustrophedon plan,
// QD plan): world coordinates in, y up; one uniform scale so that shapes are not
// distorted. Point types only need x() and y() (CGAL Point_2 / Point_3; z is ignored).
//
//   Svg_writer svg("plan.svg");
//   svg.begin({xmin, ymin, xmax, ymax});          // picture of that box, 900 px wide
//   svg.polygon_with_holes(rings, "#eeeeee", "black", 1.5);
//   svg.polyline(path.points, "#d62728", 1.2);
//   svg.circle(p, 4, "#1f4fd6");
//   svg.end();                                     // also done by the destructor
//
// Stroke widths and radii are in pixels, unless a function says "world": then they
// are in the units of the domain (e.g. the tool swath, 2 delta wide).
#ifndef CGAL_QD_SRC_SVG_WRITER_H
#define CGAL_QD_SRC_SVG_WRITER_H

#include <CGAL_QD/exceptions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

namespace cgal_qd_cli {

class Svg_writer {
public:
  /// Opens `filename` for writing; throws CGAL_QD::invalid_argument if it cannot.
  explicit Svg_writer(const std::string& filename) : os_(filename), name_(filename) {
    if (!os_) throw CGAL_QD::invalid_argument("cannot write the picture '" + filename + "'");
    os_.imbue(std::locale::classic());
    os_ << std::setprecision(7);
  }
  Svg_writer(const Svg_writer&) = delete;
  Svg_writer& operator=(const Svg_writer&) = delete;
  ~Svg_writer() {
    try { end(); } catch (...) {}
  }

  /// Starts the picture of the world box {xmin, ymin, xmax, ymax} (a margin of
  /// `margin_px` pixels is added around it), `width_px` pixels wide.
  void begin(const std::array<double, 4>& bbox, double width_px = 900, double margin_px = 10) {
    xmin_ = bbox[0];
    ymax_ = bbox[3];
    const double w = bbox[2] - bbox[0], h = bbox[3] - bbox[1];
    const double ext = std::max(w, h);
    scale_ = (ext > 0 && std::isfinite(ext)) ? (width_px - 2 * margin_px) / ext : 1;
    margin_ = margin_px;
    const double W = w * scale_ + 2 * margin_px, H = h * scale_ + 2 * margin_px;
    os_ << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' viewBox='0 0 " << W
        << ' ' << H << "'>\n<rect width='100%' height='100%' fill='white'/>\n";
    open_ = true;
  }

  /// Pixels per world unit.
  double scale() const { return scale_; }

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

  /// An open polyline, `stroke_px` pixels wide.
  template <class Points>
  void polyline(const Points& pts, const std::string& stroke, double stroke_px = 1, double opacity = 1) {
    polyline_raw(pts, stroke, stroke_px, opacity, "");
  }

  /// An open polyline `world_width` domain units wide with round caps and joins:
  /// drawn with width 2 delta it is exactly the area swept by a tool of radius delta.
  template <class Points>
  void swath(const Points& pts, const std::string& stroke, double world_width, double opacity = 0.35) {
    polyline_raw(pts, stroke, world_width * scale_, opacity, " stroke-linecap='round' stroke-linejoin='round'");
  }

  /// A segment.
  template <class P>
  void line(const P& a, const P& b, const std::string& stroke, double stroke_px = 1) {
    os_ << "<line x1='" << X(a) << "' y1='" << Y(a) << "' x2='" << X(b) << "' y2='" << Y(b) << "' stroke='"
        << stroke << "' stroke-width='" << stroke_px << "'/>\n";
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
    os_ << "<text x='" << X(p) << "' y='" << Y(p) << "' font-family='sans-serif' font-size='" << size_px
        << "' fill='" << fill << "'>" << escape(s) << "</text>\n";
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

  /// Closes the document and the file; throws if writing failed.
  void end() {
    if (!open_) return;
    open_ = false;
    os_ << "</svg>\n";
    os_.close();
    if (!os_) throw CGAL_QD::invalid_argument("error while writing the picture '" + name_ + "'");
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
                    const char* extra) {
    os_ << "<polyline fill='none' stroke='" << stroke << "' stroke-width='" << stroke_px << "'"
        << opacity_attr(opacity) << extra << " points='";
    for (const auto& p : pts) os_ << X(p) << ',' << Y(p) << ' ';
    os_ << "'/>\n";
  }

  std::ofstream os_;
  std::string name_;
  double xmin_ = 0, ymax_ = 0, scale_ = 1, margin_ = 10;
  int clip_count_ = 0;
  bool open_ = false;
};

} // namespace cgal_qd_cli

#endif

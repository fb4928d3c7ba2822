// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_PLAN_SVG_H
#define CGAL_QD_PLAN_SVG_H

/// \file plan_svg.h
/// Pictures (SVG) of a surface decomposition and of a coverage plan on it, for any
/// triangle mesh type the decomposition was computed on:
///
/// \code
/// auto S = CGAL_QD::decompose_surface(mesh);
/// auto plan = CGAL_QD::plan_coverage_path(S, options);
/// CGAL_QD::write_plan_svg("plan.svg", S, plan, options.radius);
/// CGAL_QD::write_decomposition_svg("cells.svg", S);   // cells, critical graph, zeros
/// CGAL_QD::write_path_svg("other.svg", mesh, path, radius); // any path on any mesh
/// \endcode
///
/// The view is orthographic, along the axis in which the surface is thinnest (a
/// planar domain is seen from above, a terrain from the sky), from the side that
/// keeps the picture unmirrored. A planar domain is drawn as its outline with the
/// area swept by the tool (the path dilated by the radius, clipped to the domain);
/// a curved surface as shaded faces, back to front, the path and the critical graph
/// hidden where the surface is in front of them.
///
/// Lanes are coloured by the traversal of their strip they belong to
/// (`Coverage_plan::segment_pass`: the two interlaced passes in two colours, the
/// lanes of cells swept once in a third); turns and transfers are thin; perimeter
/// passes have their own colour; the critical graph is thin dark red; zeros are red
/// dots; each robot's start is a green dot and its end a white one.
/// A legend below the picture names what is drawn.

#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/boundary_loops.h>
#include <CGAL_QD/internal/mesh_arrays.h>
#include <CGAL_QD/internal/svg_writer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL_QD {

/// \brief What `write_plan_svg()` and `write_decomposition_svg()` draw.
struct Plan_svg_options {
  double width_px = 1000;     ///< the longer side of the picture (without the legend), in pixels
  bool swath = true;          ///< planar domains: the area swept by the tool
  bool cells = false;         ///< tint the surface by cell (always on for the decomposition picture)
  bool critical_graph = true; ///< the critical trajectories, which bound the cells
  bool legend = true;         ///< a legend below the picture
  /// Points to mark with a red cross, e.g. `Point_coverage::missed` (planar pictures),
  /// so that a reader sees where the path leaves reachable points uncovered.
  std::vector<Point_3> missed_points;
};

namespace internal {

/// The view of plan_svg.h: coordinates `ax`, `ay` of the picture, depth along `drop`.
struct Svg_view {
  int ax = 0, ay = 1, drop = 2;
  double sign = 1;  ///< depth = sign * coordinate `drop`; larger is nearer the viewer
  bool flat = true; ///< the surface lies in a plane orthogonal to `drop`
  std::array<double, 4> box{{0, 0, 0, 0}}; ///< the bounding box in the picture's coordinates
  template <class P> Point_2 operator()(const P& p) const { return Point_2(double(p[ax]), double(p[ay])); }
  template <class P> double depth(const P& p) const { return sign * double(p[drop]); }
};

inline Svg_view make_svg_view(const Mesh_arrays& A) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const Vec3& p : A.position)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  Svg_view v;
  v.drop = 0;
  for (int k = 1; k < 3; ++k)
    if (hi[k] - lo[k] < hi[v.drop] - lo[v.drop]) v.drop = k;
  v.ax = v.drop == 0 ? 1 : 0;
  v.ay = v.drop == 2 ? 1 : 2;
  v.sign = v.drop == 1 ? -1 : 1; // (x, z) is seen from -y, so that x x z points at the viewer
  const double ext = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  v.flat = hi[v.drop] - lo[v.drop] <= 1e-9 * ext;
  v.box = {lo[v.ax], lo[v.ay], hi[v.ax], hi[v.ay]};
  return v;
}

/// The strokes of the pictures: what a segment of the path (or of the critical graph) is.
enum Svg_stroke {
  svg_pass0, svg_pass1, svg_once, svg_lane, svg_turn, svg_transfer, svg_perimeter, svg_critical, svg_passage,
  svg_strokes
};

struct Svg_stroke_style {
  const char* colour;
  double width_px;
  const char* dash;
  const char* label;
};

inline const Svg_stroke_style& svg_stroke_style(int s) {
  static const Svg_stroke_style styles[svg_strokes] = {
      {"#1f4fd6", 1.6, "", "lanes, first crossing of a strip"},
      {"#e6550d", 1.6, "", "lanes, second crossing (interlaced)"},
      {"#2ca02c", 1.6, "", "lanes of cells swept once"},
      {"#1f4fd6", 1.2, "", "lanes"},
      {"#525252", 0.7, "", "turns"},
      {"#7b3294", 0.9, "4,2", "transfers"},
      {"#00a6b4", 1.4, "", "perimeter passes"},
      {"#8b0000", 0.8, "", "critical graph"},
      {"#e7298a", 1.8, "3,2", "narrow passages (below the clearance)"}};
  return styles[s];
}

/// What the picture shows: a mesh and, optionally, the decomposition and a path.
struct Svg_content {
  const Mesh_arrays* A = nullptr;
  const Cell_decomposition* cells = nullptr;
  const Critical_graph* critical = nullptr;
  const Zeros* zeros = nullptr;
  const Coverage_path* path = nullptr;
  const std::vector<int>* segment_pass = nullptr; ///< per path point, as Coverage_plan::segment_pass
  double radius = 0;
};

/// The stroke of the path segment starting at point i.
inline int svg_stroke_of(const Svg_content& c, std::size_t i) {
  switch (c.path->tags[i]) {
    case Path_tag::turn: return svg_turn;
    case Path_tag::transfer: return svg_transfer;
    case Path_tag::perimeter: return svg_perimeter;
    case Path_tag::passage: return svg_passage;
    case Path_tag::lane: break;
  }
  if (!c.segment_pass || c.segment_pass->size() != c.path->points.size()) return svg_lane;
  const int pass = (*c.segment_pass)[i];
  return pass == 0 ? svg_pass0 : pass == 1 ? svg_pass1 : svg_once;
}

inline const char* svg_cell_colour(int cell) {
  static const char* palette[] = {"#8dd3c7", "#ffffb3", "#bebada", "#fb8072", "#80b1d3", "#fdb462",
                                  "#b3de69", "#fccde5", "#d9d9d9", "#bc80bd", "#ccebc5", "#ffed6f"};
  return palette[(cell < 0 ? 0 : cell) % 12];
}

/// `hex` ("#rrggbb") darkened by the factor `f` in [0, 1].
inline std::string svg_shade(const std::string& hex, double f) {
  char out[8];
  int c[3];
  for (int k = 0; k < 3; ++k) c[k] = int(std::lround(std::stoi(hex.substr(1 + 2 * k, 2), nullptr, 16) * f));
  std::snprintf(out, sizeof out, "#%02x%02x%02x", c[0], c[1], c[2]);
  return out;
}

constexpr const char* svg_domain_fill = "#e3e3e3";
constexpr const char* svg_swath_fill = "#cfe3f3";
constexpr const char* svg_missed_colour = "#ff0000";

/// A legend entry: a stroke, or a patch / dot of colour `colour`.
struct Svg_legend_entry {
  enum Kind { stroke, patch, dot } kind;
  int stroke_kind;
  std::string colour, label;
};

/// Where the legend entries go: (x, row) of each, rows wrapped at `width_px`.
inline std::vector<std::pair<double, int>> svg_legend_layout(const std::vector<Svg_legend_entry>& entries,
                                                            double width_px) {
  std::vector<std::pair<double, int>> at;
  double x = 10;
  int row = 0;
  for (const auto& e : entries) {
    const double w = 48 + 6.6 * double(e.label.size()); // sample, gap, text of 12 px, space
    if (x + w > width_px - 10 && x > 10) { x = 10; ++row; }
    at.emplace_back(x, row);
    x += w;
  }
  return at;
}

inline double svg_legend_height(const std::vector<Svg_legend_entry>& entries, double width_px) {
  const auto at = svg_legend_layout(entries, width_px);
  return at.empty() ? 0 : 20.0 * (at.back().second + 1) + 8;
}

inline void svg_legend(Svg_writer& svg, const std::vector<Svg_legend_entry>& entries) {
  const auto at = svg_legend_layout(entries, svg.width_px());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const Svg_legend_entry& e = entries[k];
    const double x = at[k].first, y = svg.picture_height_px() + 14 + 20.0 * at[k].second;
    if (e.kind == Svg_legend_entry::stroke) {
      const Svg_stroke_style& s = svg_stroke_style(e.stroke_kind);
      svg.line_px(x, y, x + 24, y, s.colour, std::max(1.5, s.width_px), s.dash);
    } else if (e.kind == Svg_legend_entry::patch) {
      svg.rect_px(x, y - 6, 24, 12, e.colour, "#999999");
    } else {
      svg.circle_px(x + 12, y, 4.5, e.colour, "black");
    }
    svg.text_px(x + 30, y + 4, e.label, 12);
  }
}

/// The picture of `c`; the faces are tinted by cell if `tint_cells` (and there are cells).
inline void write_surface_svg(std::ostream& os, const Svg_content& c, const Plan_svg_options& opt, bool tint_cells) {
  const Mesh_arrays& A = *c.A;
  const Svg_view view = make_svg_view(A);
  const Coverage_path* P = c.path;
  const double radius = c.radius;
  const bool swath = P && opt.swath && view.flat && radius > 0 && !P->empty();
  const std::vector<Zero> no_zeros;
  const std::vector<Zero>& zeros = c.zeros ? c.zeros->zeros : no_zeros;

  // which strokes occur: for the legend
  std::vector<char> used(svg_strokes, 0);
  if (P)
    for (std::size_t i = 0; i + 1 < P->points.size(); ++i)
      if (P->has_segment(i)) used[svg_stroke_of(c, i)] = 1;
  const bool critical = opt.critical_graph && c.critical && !c.critical->trajectories.empty();
  used[svg_critical] = critical;
  std::vector<Svg_legend_entry> legend;
  if (opt.legend) {
    for (int s = 0; s < svg_strokes; ++s)
      if (used[s]) legend.push_back({Svg_legend_entry::stroke, s, "", svg_stroke_style(s).label});
    if (!zeros.empty()) legend.push_back({Svg_legend_entry::dot, 0, "#d62728", "zeros of the differential"});
    if (P && !P->empty()) {
      legend.push_back({Svg_legend_entry::dot, 0, "#2ca02c", "start"});
      legend.push_back({Svg_legend_entry::dot, 0, "#ffffff", "end"});
    }
    if (swath) {
      char r[64];
      std::snprintf(r, sizeof r, "swept by the tool (radius %g)", radius);
      legend.push_back({Svg_legend_entry::patch, 0, svg_swath_fill, r});
      legend.push_back({Svg_legend_entry::patch, 0, svg_domain_fill, "not swept"});
    }
    if (view.flat && !opt.missed_points.empty()) {
      char r[64];
      std::snprintf(r, sizeof r, "missed points (%zu)", opt.missed_points.size());
      legend.push_back({Svg_legend_entry::dot, 0, svg_missed_colour, r});
    }
  }
  Svg_writer svg(os);
  const double margin = 10;
  svg.begin(view.box, opt.width_px, margin,
            svg_legend_height(legend, Svg_writer::picture_size_px(view.box, opt.width_px, margin)[0]));

  const bool tint = (tint_cells || opt.cells) && c.cells && !c.cells->pieces.empty();
  const std::vector<Array_loop> loops = boundary_loops(A, view.flat);
  std::vector<std::vector<Point_2>> rings;
  for (const Array_loop& L : loops) {
    rings.emplace_back();
    for (int v : L.vertices) rings.back().push_back(view(A.position[v]));
  }
  auto draw_zero = [&](const Zero& z) { svg.circle(view(A.position[z.vertex]), 4.5, "#d62728", "black"); };

  if (view.flat) {
    // ---- a planar domain: outline, cells, swath, critical graph, path, zeros
    svg.polygon_with_holes(rings, svg_domain_fill, "none");
    if (tint)
      for (const Face_piece& p : c.cells->pieces) {
        std::vector<Point_2> poly;
        for (const Vec3& q : p.polygon) poly.push_back(view(q));
        svg.polygon(poly, svg_cell_colour(p.cell), svg_cell_colour(p.cell), 0.3);
      }
    if (swath) {
      svg.begin_clip(rings);
      for (std::size_t r = 0; r < P->robot_count(); ++r) {
        const auto [b, e] = P->robot_range(r);
        std::vector<Point_2> pts;
        for (std::size_t i = b; i < e; ++i) pts.push_back(view(P->points[i]));
        svg.swath(pts, svg_swath_fill, 2 * radius, 1.0);
      }
      svg.end_group();
    }
    if (P) // one polyline per run of segments with the same stroke
      for (std::size_t i = 0; i + 1 < P->points.size();) {
        if (!P->has_segment(i)) { ++i; continue; }
        const int s = svg_stroke_of(c, i);
        std::vector<Point_2> run{view(P->points[i])};
        while (i + 1 < P->points.size() && P->has_segment(i) && svg_stroke_of(c, i) == s)
          run.push_back(view(P->points[++i]));
        const Svg_stroke_style& st = svg_stroke_style(s);
        svg.polyline(run, st.colour, st.width_px, 1, st.dash);
      }
    if (critical) // on top of the lanes, which run along it near the zeros
      for (const auto& T : c.critical->trajectories) {
        std::vector<Point_2> pts;
        for (const Vec3& q : T.leaf.points) pts.push_back(view(q));
        const Svg_stroke_style& s = svg_stroke_style(svg_critical);
        svg.polyline(pts, s.colour, s.width_px, 1, s.dash);
      }
    svg.polygon_with_holes(rings, "none", "black", 1.5);
    for (const Zero& z : zeros) draw_zero(z);
    for (const Point_3& q : opt.missed_points) svg.circle(view(q), 2.5, svg_missed_colour, "black", 0.5);
  } else {
    // ---- a curved surface: faces (or cell pieces) and segments, back to front
    Vec3 eye = Vec3::Zero();
    eye[view.drop] = view.sign;
    struct Item {
      double depth;
      int kind;   // 0 face or piece, 1 path segment, 2 critical segment, 3 zero
      int index;  // face/piece, path point, critical segment, zero
    };
    std::vector<Item> items;
    std::vector<std::pair<Vec3, Vec3>> critical_segments;
    // A face is keyed by its farthest point, a segment by its nearest one: a segment
    // on a face comes after it, and the surface in front of a segment (a layer of
    // the surface nearer to the viewer) after the segment.
    auto farthest = [&](const auto& pts) {
      double d = 1e300;
      for (const auto& q : pts) d = std::min(d, view.depth(q));
      return d;
    };
    if (tint) {
      for (std::size_t k = 0; k < c.cells->pieces.size(); ++k)
        if (!c.cells->pieces[k].polygon.empty())
          items.push_back({farthest(c.cells->pieces[k].polygon), 0, int(k)});
    } else {
      for (int f = 0; f < A.num_faces(); ++f) {
        const std::array<Vec3, 3> tri{A.position[A.corner[f][0]], A.position[A.corner[f][1]],
                                      A.position[A.corner[f][2]]};
        items.push_back({farthest(tri), 0, f});
      }
    }
    const double lift = 1e-3 * A.mean_edge_length;
    auto nearest = [&](const auto& a, const auto& b) { return std::max(view.depth(a), view.depth(b)) + lift; };
    if (P)
      for (std::size_t i = 0; i + 1 < P->points.size(); ++i)
        if (P->has_segment(i)) items.push_back({nearest(P->points[i], P->points[i + 1]), 1, int(i)});
    if (critical)
      for (const auto& T : c.critical->trajectories)
        for (std::size_t k = 0; k + 1 < T.leaf.points.size(); ++k) {
          items.push_back({nearest(T.leaf.points[k], T.leaf.points[k + 1]), 2, int(critical_segments.size())});
          critical_segments.emplace_back(T.leaf.points[k], T.leaf.points[k + 1]);
        }
    for (std::size_t z = 0; z < zeros.size(); ++z)
      items.push_back({view.depth(A.position[zeros[z].vertex]) + lift, 3, int(z)});
    std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.depth < b.depth; });
    for (const Item& it : items) {
      if (it.kind == 0) {
        std::vector<Point_2> poly;
        int f = it.index, cell = -1;
        if (tint) {
          const Face_piece& p = c.cells->pieces[it.index];
          for (const Vec3& q : p.polygon) poly.push_back(view(q));
          f = p.face;
          cell = p.cell;
        } else {
          for (int k = 0; k < 3; ++k) poly.push_back(view(A.position[A.corner[f][k]]));
        }
        const double light = 0.55 + 0.45 * std::abs(A.normal[f].dot(eye));
        const std::string fill = svg_shade(tint ? svg_cell_colour(cell) : "#eeeeee", light);
        svg.polygon(poly, fill, fill, 0.4);
      } else if (it.kind == 1) {
        const Svg_stroke_style& s = svg_stroke_style(svg_stroke_of(c, std::size_t(it.index)));
        svg.line(view(P->points[it.index]), view(P->points[it.index + 1]), s.colour, s.width_px, s.dash);
      } else if (it.kind == 2) {
        const Svg_stroke_style& s = svg_stroke_style(svg_critical);
        svg.line(view(critical_segments[it.index].first), view(critical_segments[it.index].second), s.colour,
                 s.width_px);
      } else {
        draw_zero(zeros[it.index]);
      }
    }
    for (const auto& ring : rings) {
      std::vector<Point_2> closed = ring;
      if (!closed.empty()) closed.push_back(closed.front());
      svg.polyline(closed, "black", 1.2);
    }
  }
  if (P)
    for (std::size_t r = 0; r < P->robot_count(); ++r) {
      const auto [b, e] = P->robot_range(r);
      svg.circle(view(P->points[b]), 5, "#2ca02c", "black");
      svg.circle(view(P->points[e - 1]), 5, "#ffffff", "black", 2);
    }
  svg_legend(svg, legend);
  svg.end();
}

template <class Writer>
void write_svg_file(const std::string& filename, const Writer& write) {
  std::ofstream os(filename);
  if (!os) throw invalid_argument("cannot write the picture '" + filename + "'");
  write(os);
  os.close();
  if (!os) throw invalid_argument("error while writing the picture '" + filename + "'");
}

} // namespace internal

/// \brief Writes the picture of `plan` on the decomposition `S` it was planned on:
/// the domain, the area swept by a tool of radius `radius` (planar domains), the
/// path coloured by segment kind and strip pass, the critical graph and the zeros.
template <class Mesh>
void write_plan_svg(std::ostream& os, const Surface_decomposition<Mesh>& S, const Coverage_plan& plan, double radius,
                    const Plan_svg_options& opt = {}) {
  internal::Svg_content c;
  c.A = plan.free_space ? plan.free_space.get() : &S.arrays(); // islands are holes of the picture
  c.cells = &S.cells;
  c.critical = &S.critical;
  c.zeros = &S.zeros;
  c.path = &plan.path;
  c.segment_pass = &plan.segment_pass;
  c.radius = radius;
  internal::write_surface_svg(os, c, opt, false);
}

/// \brief The same, to the file `filename`; throws `invalid_argument` if it cannot be written.
template <class Mesh>
void write_plan_svg(const std::string& filename, const Surface_decomposition<Mesh>& S, const Coverage_plan& plan,
                    double radius, const Plan_svg_options& opt = {}) {
  internal::write_svg_file(filename, [&](std::ostream& os) { write_plan_svg(os, S, plan, radius, opt); });
}

/// \brief Writes the picture of the decomposition `S`: the surface tinted by cell,
/// the critical graph and the zeros.
template <class Mesh>
void write_decomposition_svg(std::ostream& os, const Surface_decomposition<Mesh>& S, const Plan_svg_options& opt = {}) {
  internal::Svg_content c;
  c.A = &S.arrays();
  c.cells = &S.cells;
  c.critical = &S.critical;
  c.zeros = &S.zeros;
  internal::write_surface_svg(os, c, opt, true);
}

/// \brief The same, to the file `filename`; throws `invalid_argument` if it cannot be written.
template <class Mesh>
void write_decomposition_svg(const std::string& filename, const Surface_decomposition<Mesh>& S,
                             const Plan_svg_options& opt = {}) {
  internal::write_svg_file(filename, [&](std::ostream& os) { write_decomposition_svg(os, S, opt); });
}

/// \brief Writes the picture of any coverage path on the triangle mesh `tm` it
/// runs on (e.g. one made by another planner, or read with `read_path()`): the
/// surface, the area swept by a tool of radius `radius` (planar meshes) and the
/// path coloured by segment kind. `vpm` is the vertex point map of `tm`.
template <class TriangleMesh, class VertexPointMap>
void write_path_svg(std::ostream& os, const TriangleMesh& tm, VertexPointMap vpm, const Coverage_path& path,
                    double radius, const Plan_svg_options& opt = {}) {
  const internal::Indexed_mesh<TriangleMesh> M = internal::index_mesh(tm, vpm);
  internal::Svg_content c;
  c.A = &M.A();
  c.path = &path;
  c.radius = radius;
  internal::write_surface_svg(os, c, opt, false);
}

/// \brief The same through the mesh's own points, to the file `filename`; throws
/// `invalid_argument` if it cannot be written.
template <class TriangleMesh>
void write_path_svg(const std::string& filename, const TriangleMesh& tm, const Coverage_path& path, double radius,
                    const Plan_svg_options& opt = {}) {
  internal::write_svg_file(filename, [&](std::ostream& os) {
    write_path_svg(os, tm, get(CGAL::vertex_point, tm), path, radius, opt);
  });
}

} // namespace CGAL_QD

#endif // CGAL_QD_PLAN_SVG_H

// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Regenerates the synthetic files of examples/data from the functions of
// <CGAL_QD/synthetic_domains.h>, so that every file there can be traced to code:
//
//   generate_data <output directory>
//
// Writes three_hole_donut.wkt, four_hole_domain.wkt, five_hole_domain.wkt, annulus.wkt,
// square_kilometre_field.wkt, field_lonlat.geojson, terrain_three_lakes.off and the two
// holed pillows (closed surfaces of genus 3 and 4).

#include <CGAL_QD/geographic_projection.h>
#include <CGAL_QD/polygon_domain.h>
#include <CGAL_QD/synthetic_domains.h>

#include <CGAL/IO/OFF.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using CGAL_QD::Point_2;

/// A field of about 425 m x 315 m near Zurich (8.5 E, 47.4 N) with two ponds,
/// drawn in metres east/north of (8.5, 47.4) and converted to lon/lat rounded
/// to 1e-7 degrees (about 1 cm), as a GIS export would give it. A Point
/// feature (the field gate) rides along to exercise the rule that a
/// FeatureCollection's non-polygon features are ignored.
std::string field_lonlat_geojson()
{
  const CGAL_QD::Geographic_projection projection(8.5, 47.4);
  auto lonlat = [&](double x, double y) {
    const Point_2 p = projection.inverse(x, y);
    auto round7 = [](double v) { return std::round(v * 1e7) / 1e7; };
    return nlohmann::json::array({round7(p.x()), round7(p.y())});
  };
  auto ring_json = [&](const std::vector<Point_2>& ring) {
    nlohmann::json r = nlohmann::json::array();
    for (std::size_t i = 0; i <= ring.size(); ++i) r.push_back(lonlat(ring[i % ring.size()].x(), ring[i % ring.size()].y()));
    return r;
  };
  // Counterclockwise outline, holes clockwise (RFC 7946 winding).
  const std::vector<Point_2> outline = {{-210, -140}, {-20, -155}, {190, -130}, {215, 10},
                                        {170, 150}, {40, 160}, {-120, 135}, {-200, 40}};
  std::vector<Point_2> pond1 = CGAL_QD::internal::ellipse_ring(-85, 35, 38, 22, 0.35, 18);
  std::vector<Point_2> pond2 = CGAL_QD::internal::circle_ring(105, -45, 26, 20);
  std::reverse(pond1.begin(), pond1.end());
  std::reverse(pond2.begin(), pond2.end());

  nlohmann::json field = {
    {"type", "Feature"},
    {"properties", {{"name", "field with two ponds (synthetic)"}}},
    {"geometry", {{"type", "Polygon"},
                  {"coordinates", nlohmann::json::array({ring_json(outline), ring_json(pond1), ring_json(pond2)})}}}};
  nlohmann::json gate = {{"type", "Feature"},
                         {"properties", {{"name", "gate"}}},
                         {"geometry", {{"type", "Point"}, {"coordinates", lonlat(-20, -155)}}}};
  nlohmann::json collection = {{"type", "FeatureCollection"}, {"features", nlohmann::json::array({field, gate})}};
  return collection.dump() + "\n";
}

void write_text(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
  std::cout << "wrote " << path << "\n";
}

} // namespace

int main(int argc, char** argv)
{
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " <output directory>\n";
    return 1;
  }
  const std::string dir = std::string(argv[1]) + "/";
  try {
    write_text(dir + "three_hole_donut.wkt", CGAL_QD::to_wkt(CGAL_QD::three_hole_donut()));
    write_text(dir + "four_hole_domain.wkt", CGAL_QD::to_wkt(CGAL_QD::four_hole_domain()));
    write_text(dir + "five_hole_domain.wkt", CGAL_QD::to_wkt(CGAL_QD::five_hole_domain()));
    write_text(dir + "annulus.wkt", CGAL_QD::to_wkt(CGAL_QD::annulus(7, 10)));
    write_text(dir + "square_kilometre_field.wkt", CGAL_QD::to_wkt(CGAL_QD::square_kilometre_field()));
    write_text(dir + "field_lonlat.geojson", field_lonlat_geojson());
    const CGAL_QD::Surface_mesh terrain = CGAL_QD::terrain_with_three_lakes(8000);
    if (!CGAL::IO::write_OFF(dir + "terrain_three_lakes.off", terrain, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write terrain_three_lakes.off");
    std::cout << "wrote " << dir << "terrain_three_lakes.off (" << terrain.number_of_faces() << " faces)\n";
    auto write_pillow = [&dir](const std::string& name, const CGAL_QD::Surface_mesh& pillow) {
      if (!CGAL::IO::write_OFF(dir + name, pillow, CGAL::parameters::stream_precision(10)))
        throw std::runtime_error("cannot write " + name);
      std::cout << "wrote " << dir << name << " (" << pillow.number_of_faces() << " faces)\n";
    };
    write_pillow("pillow_three_holes.off", CGAL_QD::holed_pillow(CGAL_QD::three_hole_donut(), 1.0, 0.5, 12000));
    write_pillow("pillow_four_holes.off", CGAL_QD::holed_pillow(CGAL_QD::four_hole_domain(), 0.8, 0.4, 12000));
  } catch (const std::exception& e) {
    std::cerr << "generate_data: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

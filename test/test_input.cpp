// Stage 1: reading meshes and understanding their topology.
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/mesh_io.h>
#include <CGAL_QD/remesh_for_tool.h>
#include <CGAL_QD/topology.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <set>

using namespace CGAL_QD;

namespace {

std::string data(const std::string& f) { return std::string(CGAL_QD_TEST_DATA_DIR) + "/" + f; }

Topology<Surface_mesh> topology_of(const std::string& file) {
  Surface_mesh m;
  read_triangle_mesh(data(file), m);
  return compute_topology(m);
}

std::string write_temp(const std::string& name, const std::string& content) {
  std::string p = ::testing::TempDir() + name;
  std::ofstream(p) << content;
  return p;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(Topology, EightIsClosedGenusTwo) {
  auto T = topology_of("eight.off");
  EXPECT_EQ(T.surface_class, Surface_class::closed_higher_genus);
  EXPECT_EQ(T.genus, 2);
  EXPECT_EQ(T.euler_characteristic, -2);
  EXPECT_TRUE(T.boundary_loops.empty());
}

TEST(Topology, TorusIsClosedGenusOne) {
  auto T = topology_of("torus.obj");
  EXPECT_EQ(T.surface_class, Surface_class::closed_genus_one);
  EXPECT_EQ(T.genus, 1);
  EXPECT_EQ(T.euler_characteristic, 0);
}

TEST(Topology, BladeIsAnnulus) {
  auto T = topology_of("blade.off");
  EXPECT_EQ(T.surface_class, Surface_class::annulus);
  EXPECT_EQ(T.boundary_loops.size(), 2u);
  EXPECT_EQ(T.genus, 0);
}

TEST(Topology, PlaneAndThreePeaksAreDisks) {
  for (const char* f : {"plane.off", "three_peaks.off"}) {
    auto T = topology_of(f);
    EXPECT_EQ(T.surface_class, Surface_class::disk) << f;
    EXPECT_EQ(T.boundary_loops.size(), 1u) << f;
    EXPECT_EQ(T.euler_characteristic, 1) << f;
  }
}

TEST(Topology, SharkHasFourLoopsGenusZero) {
  auto T = topology_of("mech-holes-shark.off");
  EXPECT_EQ(T.surface_class, Surface_class::multiply_connected);
  EXPECT_EQ(T.boundary_loops.size(), 4u);
  EXPECT_EQ(T.holes(), 3u);
  EXPECT_EQ(T.genus, 0);
  EXPECT_EQ(std::count_if(T.boundary_loops.begin(), T.boundary_loops.end(), [](auto& l) { return l.is_outer; }), 1);
}

TEST(Topology, SphereIsRefusedWithReason) {
  auto T = topology_of("sphere.off");
  EXPECT_EQ(T.surface_class, Surface_class::sphere);
  EXPECT_FALSE(T.supported());
  std::string msg = error_of([&] { require_supported(T); });
  EXPECT_NE(msg.find("sphere"), std::string::npos);
  EXPECT_NE(msg.find("holomorphic"), std::string::npos);
}

TEST(Topology, BoundaryLoopsAreClosedCycles) {
  Surface_mesh m;
  read_triangle_mesh(data("mech-holes-shark.off"), m);
  auto T = compute_topology(m);
  std::size_t border = 0;
  for (auto h : halfedges(m)) border += is_border(h, m);
  std::size_t in_loops = 0;
  for (const auto& L : T.boundary_loops) {
    in_loops += L.halfedges.size();
    for (std::size_t i = 0; i < L.halfedges.size(); ++i) {
      EXPECT_TRUE(is_border(L.halfedges[i], m));
      EXPECT_EQ(next(L.halfedges[i], m), L.halfedges[(i + 1) % L.halfedges.size()]);
    }
  }
  EXPECT_EQ(in_loops, border);
}

TEST(Topology, GenericOverPolyhedron) {
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  for (const char* f : {"eight.off", "mech-holes-shark.off", "blade.off"}) {
    Polyhedron p;
    read_triangle_mesh(data(f), p);
    Surface_mesh s;
    read_triangle_mesh(data(f), s);
    auto Tp = compute_topology(p);
    auto Ts = compute_topology(s);
    EXPECT_EQ(Tp.surface_class, Ts.surface_class) << f;
    EXPECT_EQ(Tp.genus, Ts.genus) << f;
    EXPECT_EQ(Tp.boundary_loops.size(), Ts.boundary_loops.size()) << f;
    EXPECT_NEAR(Tp.area, Ts.area, 1e-9 * Ts.area) << f;
  }
}

TEST(BadInput, EmptyFile) {
  Surface_mesh m;
  auto p = write_temp("empty.off", "");
  EXPECT_NE(error_of([&] { read_triangle_mesh(p, m); }).find("empty"), std::string::npos);
}

TEST(BadInput, Garbage) {
  Surface_mesh m;
  auto p = write_temp("garbage.off", "this is not a mesh\n\x01\x02 42 ???\n");
  EXPECT_FALSE(error_of([&] { read_triangle_mesh(p, m); }).empty());
}

TEST(BadInput, TruncatedOff) {
  Surface_mesh m;
  auto p = write_temp("truncated.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 2\n");
  EXPECT_FALSE(error_of([&] { read_triangle_mesh(p, m); }).empty());
}

TEST(BadInput, NanCoordinates) {
  Surface_mesh m;
  auto p = write_temp("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n1 1 0\n3 0 1 2\n");
  std::string msg = error_of([&] { read_triangle_mesh(p, m); });
  EXPECT_FALSE(msg.empty());
}

TEST(BadInput, NonManifoldEdge) {
  // Three triangles sharing the edge 0-1.
  Surface_mesh m;
  auto p = write_temp("nonmanifold.off",
                      "OFF\n5 3 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  EXPECT_NE(error_of([&] { read_triangle_mesh(p, m); }).find("manifold"), std::string::npos);
}

TEST(BadInput, NonManifoldVertex) {
  // Two triangles touching at one vertex: the soup is read, the topology says why it is unusable.
  Surface_mesh m;
  auto p = write_temp("bowtie.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n");
  std::string msg = error_of([&] {
    read_triangle_mesh(p, m);
    require_supported(compute_topology(m));
  });
  EXPECT_TRUE(msg.find("manifold") != std::string::npos || msg.find("component") != std::string::npos) << msg;
}

TEST(BadInput, TwoComponents) {
  Surface_mesh m;
  auto p = write_temp("two.off", "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n3 0 1 2\n3 3 4 5\n");
  read_triangle_mesh(p, m);
  auto T = compute_topology(m);
  EXPECT_EQ(T.components, 2u);
  EXPECT_EQ(T.surface_class, Surface_class::invalid);
  EXPECT_NE(error_of([&] { require_supported(T); }).find("2 connected components"), std::string::npos);
}

TEST(BadInput, UnknownExtension) {
  Surface_mesh m;
  EXPECT_NE(error_of([&] { read_triangle_mesh("foo.xyz", m); }).find("format"), std::string::npos);
}

TEST(Input, PolygonalFacesAreTriangulatedAndStlMerged) {
  Surface_mesh m;
  auto p = write_temp("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  read_triangle_mesh(p, m);
  EXPECT_EQ(num_faces(m), 2u);
  EXPECT_EQ(compute_topology(m).surface_class, Surface_class::disk);
  // Write as STL (corners stored per triangle) and read back: connectivity restored.
  Surface_mesh s;
  read_triangle_mesh(data("mech-holes-shark.off"), s);
  std::string stl = ::testing::TempDir() + "shark.stl";
  write_triangle_mesh(stl, s);
  Surface_mesh back;
  read_triangle_mesh(stl, back);
  EXPECT_EQ(num_vertices(back), num_vertices(s));
  EXPECT_EQ(compute_topology(back).boundary_loops.size(), 4u);
}

// ---- issue 13: inputs that used to hang, crash or pass silently

namespace {
std::string expect_refused(const std::string& file) {
  Surface_mesh m;
  const std::string msg = error_of([&] { read_triangle_mesh(file, m); });
  EXPECT_FALSE(msg.empty()) << file << " was accepted";
  return msg;
}

// `text`, written to the temporary file `file`, is refused with a message that says `why`.
void expect_refused_saying(const std::string& file, const std::string& text, const std::string& why) {
  const std::string msg = expect_refused(write_temp(file, text));
  EXPECT_NE(msg.find(why), std::string::npos) << msg;
}
} // namespace

TEST(BadInput, AbsurdHeaderCountsAreRefusedAtOnce) {
  // Each header claims a billion elements over a body of a few lines: refused
  // before any allocation, with the count in the message.
  for (const char* f : {"bad/huge_count.off", "bad/huge_face_count.off", "bad/huge_count.ply"}) {
    const std::string msg = expect_refused(data(f));
    EXPECT_NE(msg.find("claims 1000000000"), std::string::npos) << msg;
  }
  // A count beyond 64 bits, and a binary STL whose count the 84 + 50 n bytes do not hold.
  EXPECT_NE(expect_refused(write_temp("over.off", "OFF\n99999999999999999999999 1 0\n0 0 0\n")).find("claims"),
            std::string::npos);
  std::string stl(84, '\0');
  stl[80] = '\xff'; stl[81] = '\xff'; stl[82] = '\xff'; stl[83] = '\x7f';
  EXPECT_NE(expect_refused(write_temp("huge.stl", stl)).find("claims 2147483647 triangles"), std::string::npos);
  // Found by fuzz_mesh: CGAL's PLY reader crashes on a property before any element,
  // and reads an element count of -1 as 2^64 - 1.
  EXPECT_NE(expect_refused(data("bad/property_before_element.ply")).find("before any element"), std::string::npos);
  EXPECT_NE(expect_refused(write_temp("minus.ply", "ply\nformat ascii 1.0\nelement vertex -1\nproperty float x\n"
                                                    "end_header\n0\n")).find("not a non-negative integer"),
            std::string::npos);
  // A face whose vertex count the file cannot hold (CGAL sizes the face before reading it).
  EXPECT_NE(expect_refused(write_temp("bigface.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n"))
                .find("a face claims 1000000000 vertices"),
            std::string::npos);
  // Found by fuzz_mesh (session 8): CGAL sizes a PLY list by the count it reads, so a
  // list count of 3e9 in a few bytes allocated gigabytes; and it read on without an
  // end_header line.
  const std::string ply_head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                               "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n";
  expect_refused_saying("list.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n3000000000 0 1 2\n", "claims 3000000000 items");
  std::string ply_bin = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                        "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n";
  ply_bin += std::string(36, '\0');              // three vertices at the origin
  ply_bin += std::string("\x00\x5e\xd0\xb2", 4); // 3 000 000 000, little-endian
  ply_bin += std::string(12, '\0');
  expect_refused_saying("list_bin.ply", ply_bin, "claims 3000000000 items");
  // CGAL takes the format from the second line's second word, whatever the first
  // ("fo2mat binary_little_endian 1.0": fuzz_mesh, session 9)
  std::string tag = ply_bin;
  tag.replace(tag.find("format"), 6, "fo2mat");
  expect_refused_saying("tag_bin.ply", tag, "claims 3000000000 items");
  // ... and reads a count past the end of a binary body into a variable it never
  // set: a binary body that ends early is refused (fuzz_mesh, session 9)
  std::string cut = ply_bin.substr(0, ply_bin.size() - 16) + std::string("\x03", 1);
  expect_refused_saying("cut_bin.ply", cut, "body ends after 37 bytes, inside element 'face' 1 of 1");
  // CGAL takes the signature after leading whitespace: the checks must too (a
  // property before any element crashed its reader behind "\v\vply")
  expect_refused_saying("vt.ply", "\v\vply\nformat ascii 1.0\nemement vertex 2\nproperty float x\nend_header\n0\n",
                        "before any element");
  expect_refused_saying("no_end.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n0\n", "no end_header");
  // and CGAL casts an OFF face's numbers, read as doubles, to size_t (undefined
  // beyond its range, UBSan), and doubles the leading integer of the edge count
  expect_refused_saying("cast.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 4e19 0 1\n",
                        "face 0 of the OFF file gives a vertex index 4e+19");
  expect_refused_saying("cast2.off", "OFF\n3 1 0\n# a comment\n0 0 0\n1 0 0\n\n0 1 0\n-5 0 1 2\n", "the vertex count -5");
  expect_refused_saying("edges.off", "OFF\n3 1 1111111111x\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "edges");
  // ... and an OFF keyword ends at its first byte that is no letter or digit, which
  // CGAL drops: "OFF\x82" "402 99999999 ..." claims 99999999 faces (fuzz_mesh)
  expect_refused_saying("byte.off", "OFF\x82" "402 99999999 9995653\n0 0 0\n", "claims");
  // ... and read on past a type it does not know ("floacommentperty"), to such a list
  expect_refused_saying("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty floa x\nend_header\n0\n",
                        "gives the type 'floa', which is not a PLY type");
  // ... and in ASCII reads every number after one that failed (a token that is no
  // number, or the end of the body) into an uninitialized variable: a list count read
  // then sized 2.56 GB (fuzz_mesh, session 12; the input is bad/junk_before_list.ply)
  expect_refused_saying("junk.ply", ply_head + "0 0 0\n1 0 0\n0 1 zero\n3 0 1 2\n",
                        "has 'zero' where element 'vertex' 3 needs a number");
  expect_refused_saying("short.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n", "ends inside element 'face' 1 of 1");
  expect_refused_saying("short_list.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 1", "claims 3 items where the rest of the file holds at most 2");
  std::string real_count = ply_head;
  real_count.replace(real_count.find("list uint"), 9, "list float");
  expect_refused_saying("real_count.ply", real_count + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "counts a list by the real type");
  EXPECT_NE(expect_refused(data("bad/junk_before_list.ply")).find("needs a number"), std::string::npos);
  // ... and takes "fo#mat ascii 1.0" for the tag "fo#mat" and the format ascii: a '#'
  // there starts no comment (fuzz_mesh, session 13)
  std::string hash = ply_head + "0 0 0\n1 0 0\n0 1 0\n3000000000 0 1 2\n";
  hash.replace(hash.find("format"), 6, "fo#mat");
  expect_refused_saying("hash.ply", hash, "claims 3000000000 items");
  // CGAL reads what follows the edge count on its line as the first entry: a face of
  // "-03" vertices, cast to size_t (UBSan; fuzz_mesh, session 13)
  expect_refused_saying("rest.off", "OFF 0\n1 1-03\n", "goes on after the edge count, with '-03'");
  Surface_mesh comment_ok;
  EXPECT_NO_THROW(read_triangle_mesh(write_temp("counts_comment.off", "OFF\n3 1 0 # counts\r\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                                     comment_ok));
  // the same list count that the file does hold is read, and reals in any decimal form
  Surface_mesh ok;
  EXPECT_NO_THROW(read_triangle_mesh(write_temp("list_ok.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), ok));
  EXPECT_EQ(ok.number_of_faces(), 1u);
  EXPECT_NO_THROW(read_triangle_mesh(write_temp("reals_ok.ply", ply_head + "0 -0. +0\n1e0 0.0 .0\n0 1.5E-1 -2e+1\n3 0 1 2\n"), ok));
  // ... and dereferences a null pointer on a vertex coordinate that is not float or double.
  EXPECT_NE(expect_refused(data("bad/integer_coordinate.ply")).find("property 'y' of element 'vertex' has type 'uint8'"),
            std::string::npos);
  // Found by fuzz_mesh (session 6): a binary OFF's counts are big-endian int32 after
  // the BINARY line ("BINARY?" counts as BINARY); CGAL reads a negative vertex count
  // as 2^64 - |n| and doubles the edge count in an int.
  auto be32 = [](std::int32_t v) {
    const auto u = std::uint32_t(v);
    return std::string{char(u >> 24), char(u >> 16), char(u >> 8), char(u)};
  };
  const std::string bin = "OFF BINARY\n";
  EXPECT_NE(expect_refused(write_temp("bin.off", bin + be32(1000000000) + be32(1) + be32(0) + std::string(40, '\0')))
                .find("claims 1000000000 vertices"),
            std::string::npos);
  EXPECT_NE(expect_refused(write_temp("bin_neg.off", bin + be32(-5) + be32(1) + be32(0) + std::string(40, '\0')))
                .find("claims -5 vertices"),
            std::string::npos);
  EXPECT_NE(expect_refused(write_temp("bin_kw.off", "OFF\nBINARY??junk\n" + be32(3) + be32(1) + be32(2000000000) +
                                                        std::string(40, '\0')))
                .find("claims 2000000000 edges"),
            std::string::npos);
  // The byte that ends CGAL's keyword is dropped, whatever it is: "OFF\x8aBINARY" is binary.
  EXPECT_NE(expect_refused(write_temp("bin_byte.off", "OFF\x8a" "BINARY\n" + be32(1000000000) + be32(1) + be32(0) +
                                                          std::string(40, '\0')))
                .find("claims 1000000000 vertices"),
            std::string::npos);
  EXPECT_NE(expect_refused(write_temp("edges.off", "OFF\n3 1 2000000000\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"))
                .find("claims 2000000000 edges"),
            std::string::npos);
  // ... and likewise on a coordinate given as a list (fuzz_mesh, session 6).
  EXPECT_NE(expect_refused(write_temp("list.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                                   "property list uchar float y\nproperty float z\nend_header\n0 1 0 0\n"))
                .find("has type 'list uchar float'"),
            std::string::npos);
  // An honest header passes the check.
  Surface_mesh m;
  read_triangle_mesh(write_temp("ok.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), m);
  EXPECT_EQ(num_faces(m), 1u);
}

TEST(BadInput, DuplicatedAndDegenerateFacesAreRefused) {
  EXPECT_NE(expect_refused(data("bad/duplicate_face.off")).find("face 3 has the same vertices as face 1"),
            std::string::npos);
  EXPECT_NE(expect_refused(data("bad/duplicate_face_flipped.off")).find("duplicated face"), std::string::npos);
  EXPECT_NE(expect_refused(data("bad/degenerate_face.off")).find("degenerate face"), std::string::npos);
  // Two corners of a face at the same point (distinct indices, same coordinates).
  EXPECT_NE(expect_refused(write_temp("coincide.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 0 0\n3 0 1 2\n3 0 3 1\n"))
                .find("same point"),
            std::string::npos);
  // A needle: height 1e-12 of a unit edge.
  EXPECT_NE(expect_refused(write_temp("needle.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0.5 1e-12 0\n3 0 1 2\n")).find("needle"),
            std::string::npos);
}

TEST(BadInput, VerticesOfNoFaceAreDropped) {
  // A 3 x 3 grid of unit quads less the middle one, written with all 16 grid points:
  // none is isolated here, but the quad-mesh finding of issue 13 (a 10 x 10 grid less
  // 2 x 2 quads) keeps the point in the middle of the hole, used by no face; left in,
  // the Laplacian could not be factored.
  std::string off = "OFF\n17 8 0\n";
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) off += std::to_string(i) + " " + std::to_string(j) + " 0\n";
  off += "1.5 1.5 0\n"; // vertex 16: in the hole, in no face
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      if (i == 1 && j == 1) continue;
      const int a = 4 * j + i;
      off += "4 " + std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + 5) + " " +
             std::to_string(a + 4) + "\n";
    }
  Surface_mesh m;
  read_triangle_mesh(write_temp("isolated.off", off), m);
  EXPECT_EQ(num_vertices(m), 16u);
  EXPECT_EQ(num_faces(m), 16u);
  EXPECT_EQ(compute_topology(m).surface_class, Surface_class::annulus);
}

TEST(BadInput, SpikesAreRefused) {
  // plane.off (in the plane y = 0) with three vertices pulled 1e6 away from it.
  Surface_mesh m;
  read_triangle_mesh(data("plane.off"), m);
  std::size_t k = 0;
  for (auto v : m.vertices())
    if (k++ % 97 == 0 && k < 300) m.point(v) = m.point(v) + Kernel::Vector_3(0, 1e6, 0);
  const std::string spiky = ::testing::TempDir() + "spiky.off";
  write_triangle_mesh(spiky, m);
  EXPECT_NE(expect_refused(spiky).find("times longer than its median edge"), std::string::npos);
  // Pulled within the plane, the faces around them become needles.
  for (auto v : m.vertices())
    if (m.point(v).y() > 1) m.point(v) = CGAL_QD::Point_3(m.point(v).x(), 0, m.point(v).z() + 1e6);
  write_triangle_mesh(spiky, m);
  EXPECT_NE(expect_refused(spiky).find("needle face (its height is less than 1e-10 times"), std::string::npos);
}

TEST(Input, ByteOrderMarkIsSkipped) {
  const std::string off = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::string stl = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                          "endloop\nendfacet\nendsolid t\n";
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"bom.off", off}, {"bom.obj", obj}, {"bom.stl", stl}}) {
    Surface_mesh m;
    read_triangle_mesh(write_temp(name, "\xEF\xBB\xBF" + text), m);
    EXPECT_EQ(num_faces(m), 1u) << name;
  }
}

TEST(Input, BundledMeshesPassTheGeometryChecks) {
  for (const char* f : {"blade.off", "eight.off", "mech-holes-shark.off", "plane.off", "sphere.off", "three_peaks.off", "torus.obj"}) {
    Surface_mesh m;
    EXPECT_NO_THROW(read_triangle_mesh(data(f), m)) << f;
  }
}

// ---- mesh from the tool (remesh_for_tool)

namespace {

template <class Mesh>
double mean_edge_length(const Mesh& m) {
  double sum = 0;
  for (auto e : edges(m)) sum += CGAL::Polygon_mesh_processing::edge_length(e, m);
  return sum / double(num_edges(m));
}

// What remeshing must keep: the border as a set of points (every input border vertex
// is still a border vertex, at the same place, and the border's length is the same),
// the area (planar meshes), the topology; and what it must achieve: mean edge at most
// half the tool radius, no triangle with three border vertices and fewer than three
// border edges.
template <class Mesh>
void expect_remeshed_for(Mesh m, double radius, bool planar, const std::string& name) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  const auto border_points = [](const Mesh& g) {
    std::set<std::array<double, 3>> pts;
    for (auto v : vertices(g))
      if (CGAL::is_border(v, g)) pts.insert({get(CGAL::vertex_point, g, v).x(), get(CGAL::vertex_point, g, v).y(),
                                              get(CGAL::vertex_point, g, v).z()});
    return pts;
  };
  const auto border_length = [](const Mesh& g) {
    double l = 0;
    for (auto e : edges(g))
      if (CGAL::is_border(e, g)) l += PMP::edge_length(e, g);
    return l;
  };
  const auto before = border_points(m);
  const double length_before = border_length(m), area_before = PMP::area(m);
  const auto topo_before = compute_topology(m);
  const Tool_remeshing r = remesh_for_tool(m, radius);
  ASSERT_TRUE(r.done) << name << ": " << r.reason;
  EXPECT_GT(r.mean_edge, 0.5 * radius) << name;
  EXPECT_GT(r.faces_after, r.faces_before) << name;
  EXPECT_EQ(r.faces_after, num_faces(m)) << name;
  EXPECT_LE(mean_edge_length(m), 0.5 * radius) << name;
  const auto after = border_points(m);
  for (const auto& p : before) EXPECT_EQ(after.count(p), 1u) << name << ": a border vertex moved or went";
  EXPECT_NEAR(border_length(m), length_before, 1e-9 * length_before) << name;
  if (planar) EXPECT_NEAR(PMP::area(m), area_before, 1e-9 * area_before) << name;
  else EXPECT_NEAR(PMP::area(m), area_before, 0.02 * area_before) << name;
  for (auto f : faces(m)) {
    int bv = 0, be = 0;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) {
      bv += CGAL::is_border(target(h, m), m) ? 1 : 0;
      be += CGAL::is_border(opposite(h, m), m) ? 1 : 0;
    }
    EXPECT_FALSE(bv == 3 && be < 3) << name << ": a triangle with three border vertices";
  }
  const auto topo_after = compute_topology(m);
  EXPECT_EQ(topo_after.genus, topo_before.genus) << name;
  EXPECT_EQ(topo_after.boundary_loops.size(), topo_before.boundary_loops.size()) << name;
}

} // namespace

TEST(RemeshForTool, CoarseMeshesAreRemeshedWithTheirBorderKept) {
  // plane.off: a disk in the plane; blade.off: an annulus in 3D; torus.obj: closed.
  Surface_mesh plane, blade, torus;
  read_triangle_mesh(data("plane.off"), plane);
  read_triangle_mesh(data("blade.off"), blade);
  read_triangle_mesh(data("torus.obj"), torus);
  // a tool for which each mesh is twice too coarse
  expect_remeshed_for(plane, mean_edge_length(plane), true, "plane.off");
  expect_remeshed_for(blade, mean_edge_length(blade), false, "blade.off");
  expect_remeshed_for(torus, mean_edge_length(torus), false, "torus.obj");
  // The same on a Polyhedron_3 (any MutableFaceGraph).
  CGAL::Polyhedron_3<Kernel> p;
  read_triangle_mesh(data("plane.off"), p);
  expect_remeshed_for(p, mean_edge_length(plane), true, "plane.off as Polyhedron_3");
}

TEST(RemeshForTool, FineMeshesAndHugeRemeshingsAreLeftAlone) {
  Surface_mesh m;
  read_triangle_mesh(data("plane.off"), m);
  const std::size_t faces = num_faces(m);
  const double edge = mean_edge_length(m);
  Tool_remeshing r = remesh_for_tool(m, 2.5 * edge); // edges of 0.4 radius: fine enough
  EXPECT_FALSE(r.done);
  EXPECT_EQ(num_faces(m), faces);
  EXPECT_NE(r.reason.find("at most 0.5 x the tool radius"), std::string::npos) << r.reason;
  Tool_remeshing_options few;
  few.max_faces = 10 * faces; // a tool of a hundredth of the edge would need ~1e4 x the faces
  r = remesh_for_tool(m, 0.01 * edge, few);
  EXPECT_FALSE(r.done);
  EXPECT_EQ(num_faces(m), faces);
  EXPECT_NE(r.reason.find("not remeshed"), std::string::npos) << r.reason;
  EXPECT_THROW(remesh_for_tool(m, -1.0), Error);
  EXPECT_THROW(remesh_for_tool(m, std::nan("")), Error);
}

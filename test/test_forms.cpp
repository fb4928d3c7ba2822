// Stages 2-3: harmonic and holomorphic one-forms.
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/harmonic_one_forms.h>
#include <CGAL_QD/holomorphic_one_forms.h>
#include <CGAL_QD/mesh_io.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/natural_coordinates.h>
#include <CGAL_QD/synthetic_domains.h>
#include <CGAL_QD/topology.h>
#include <CGAL_QD/zeros.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <gtest/gtest.h>

#include "test_data.h"

#include <cmath>

using namespace CGAL_QD;

namespace {

using CGAL_QD_test::data;
using CGAL_QD_test::mesh_file;

// Zeros of a one-form (power 1): what the counts are about.
Zeros one_form_zeros(const internal::Mesh_arrays& A, const std::vector<std::complex<double>>& a) {
  Zero_options o;
  o.power = 1;
  return find_zeros(A, a, o);
}

template <class Mesh>
internal::Indexed_mesh<Mesh> indexed(const Mesh& m) {
  return internal::index_mesh(m, get(CGAL::vertex_point, m));
}

// Max error of the discrete u against log(r/r1)/log(r2/r1) on an annulus r1 = 1 < r < r2 = 3,
// with u = 1 on the inner circle (the hole) and 0 on the outer one: u = log(r2/r)/log(r2/r1).
double annulus_error(std::size_t faces, double& h) {
  Polygon_meshing_options o;
  o.target_faces = faces;
  Surface_mesh m = mesh_polygon_domain(annulus(1.0, 3.0, 16 * std::size_t(std::sqrt(double(faces)) / 4)), o);
  auto M = indexed(m);
  Harmonic_one_forms H = compute_harmonic_one_forms(M.A(), 0);
  EXPECT_EQ(H.size(), 1u);
  double err = 0;
  for (int v = 0; v < M.A().num_vertices(); ++v) {
    double r = std::hypot(M.A().position[v].x(), M.A().position[v].y());
    double exact = std::log(3.0 / r) / std::log(3.0);
    err = std::max(err, std::abs(H.potential[0][v] - exact));
  }
  h = M.A().mean_edge_length;
  return err;
}

} // namespace

TEST(HarmonicForms, AnnulusConvergesAtSecondOrder) {
  double h1, h2, h3;
  double e1 = annulus_error(2000, h1), e2 = annulus_error(8000, h2), e3 = annulus_error(32000, h3);
  double rate12 = std::log(e1 / e2) / std::log(h1 / h2), rate23 = std::log(e2 / e3) / std::log(h2 / h3);
  std::cout << "annulus max error " << e1 << " " << e2 << " " << e3 << " rates " << rate12 << " " << rate23 << "\n";
  EXPECT_LT(e3, e2);
  EXPECT_LT(e2, e1);
  EXPECT_GT(rate23, 1.6);
  EXPECT_LT(e3, 2e-3);
}

TEST(HarmonicForms, MultiplyConnectedInvariants) {
  Surface_mesh m = mesh_polygon_domain(three_hole_donut());
  auto M = indexed(m);
  Harmonic_one_forms H = compute_harmonic_one_forms(M.A(), 0);
  ASSERT_EQ(H.size(), 3u);
  ASSERT_EQ(H.loops.size(), 4u);
  for (std::size_t k = 0; k < 3; ++k) {
    // maximum principle
    for (int v = 0; v < M.A().num_vertices(); ++v) {
      EXPECT_GE(H.potential[k][v], -1e-12);
      EXPECT_LE(H.potential[k][v], 1 + 1e-12);
    }
    // flux over all loops sums to zero
    double total = H.flux.row(k).sum(), scale = H.flux.row(k).cwiseAbs().maxCoeff();
    EXPECT_LT(std::abs(total), 1e-10 * scale);
  }
  // period matrix (flux of u_k through hole m) is symmetric positive definite
  Eigen::MatrixXd P(3, 3);
  for (int k = 0; k < 3; ++k)
    for (int m2 = 0; m2 < 3; ++m2) P(k, m2) = H.flux(k, H.form_loop[m2]);
  EXPECT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-10 * P.cwiseAbs().maxCoeff());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (P + P.transpose()));
  EXPECT_GT(es.eigenvalues().minCoeff(), 0);
}

TEST(HolomorphicForms, EachThreeHoleFormHasTwoSimpleZeros) {
  Surface_mesh m = mesh_polygon_domain(three_hole_donut());
  auto M = indexed(m);
  Harmonic_one_forms H = compute_harmonic_one_forms(M.A(), 0);
  Holomorphic_one_forms Z = compute_holomorphic_one_forms(M.A(), H);
  ASSERT_EQ(Z.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    Zeros z = one_form_zeros(M.A(), Z.coefficient[k]);
    ASSERT_EQ(z.zeros.size(), 2u) << "form " << k; // h - 1 = 2
    for (const Zero& x : z.zeros) EXPECT_EQ(x.order, 1);
  }
}

TEST(HolomorphicForms, GenusTwoHasFourFormsAndTwoZerosEach) {
  Surface_mesh m = mesh_file("eight.off");
  auto M = indexed(m);
  Harmonic_one_forms H = compute_harmonic_one_forms(M.A(), 2);
  ASSERT_EQ(H.size(), 4u);
  Holomorphic_one_forms Z = compute_holomorphic_one_forms(M.A(), H);
  EXPECT_LT(Z.wedge_condition, 1e6);
  EXPECT_EQ(Z.size(), 2u);
  // wedge matrix is antisymmetric and non-singular
  EXPECT_LT((Z.wedge + Z.wedge.transpose()).cwiseAbs().maxCoeff(), 1e-9);
  for (const auto& a : Z.coefficient) EXPECT_EQ(one_form_zeros(M.A(), a).total_order(), 2); // 2g - 2
}

TEST(HolomorphicForms, TorusFormHasNoZeros) {
  Surface_mesh m = mesh_file("torus.obj");
  auto M = indexed(m);
  Harmonic_one_forms H = compute_harmonic_one_forms(M.A(), 1);
  ASSERT_EQ(H.size(), 2u);
  Holomorphic_one_forms Z = compute_holomorphic_one_forms(M.A(), H);
  ASSERT_EQ(Z.size(), 1u);
  EXPECT_EQ(one_form_zeros(M.A(), Z.coefficient[0]).zeros.size(), 0u);
  for (double r : Z.cauchy_riemann_residual) EXPECT_LT(r, 0.1);
}

// A torus of revolution (radii R > r) is conformal to the flat torus of the rectangle
// 1 x sqrt(R^2 - r^2)/r. For a flat a x b torus the harmonic forms dual to the two
// generators have norms sqrt(b/a) and sqrt(a/b): their ratio is the period ratio a/b.
TEST(HolomorphicForms, TorusPeriodRatioMatchesConformalModulus) {
  const double R = 3.0, r = 1.0, expected = std::sqrt(R * R - r * r) / r;
  double previous_error = 1e300;
  for (int n : {12, 24, 48}) {
    const int nx = 3 * n, ny = n;
    Surface_mesh m;
    std::vector<Surface_mesh::Vertex_index> V(nx * ny);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double u = 2 * M_PI * i / nx, v = 2 * M_PI * j / ny, rr = R + r * std::cos(v);
        V[j * nx + i] = m.add_vertex(Point_3(rr * std::cos(u), rr * std::sin(u), r * std::sin(v)));
      }
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        auto p = V[j * nx + i], q = V[j * nx + (i + 1) % nx], t = V[((j + 1) % ny) * nx + (i + 1) % nx],
             s = V[((j + 1) % ny) * nx + i];
        m.add_face(p, q, t);
        m.add_face(p, t, s);
      }
    ASSERT_EQ(compute_topology(m).surface_class, Surface_class::closed_genus_one);
    auto M = indexed(m);
    Harmonic_one_forms H = compute_harmonic_one_forms(M.A(), 1);
    Holomorphic_one_forms Z = compute_holomorphic_one_forms(M.A(), H);
    // The generators may be any basis of H_1: Gauss-reduce the Gram matrix of the
    // dual forms (normalised by the wedge, det = 1) to the rectangle's diag(b/a, a/b).
    double w = std::abs(Z.wedge(0, 1));
    double B11 = Z.inner(0, 0) / w, B12 = Z.inner(0, 1) / w, B22 = Z.inner(1, 1) / w;
    for (int it = 0; it < 100; ++it) {
      if (B11 > B22) std::swap(B11, B22);
      double k = std::round(B12 / B11);
      if (k == 0) break;
      B22 = B22 - 2 * k * B12 + k * k * B11;
      B12 = B12 - k * B11;
    }
    EXPECT_LT(std::abs(B12), 1e-2 * B11); // a rectangle: orthogonal reduced basis
    double ratio = std::sqrt(B22 / B11);
    double error = std::abs(ratio / expected - 1);
    std::cout << "torus n=" << n << " period ratio " << ratio << " expected " << expected << " CR residual "
              << Z.cauchy_riemann_residual[0] << "\n";
    EXPECT_LT(error, 0.02);
    EXPECT_LT(error, previous_error);
    previous_error = error;
  }
}

TEST(HarmonicForms, DiskGetsRectangleMapWithFourCorners) {
  Surface_mesh m = mesh_file("plane.off");
  auto M = indexed(m);
  Harmonic_one_forms H = compute_harmonic_one_forms(M.A(), 0);
  ASSERT_EQ(H.kind, One_form_kind::disk_rectangle);
  ASSERT_EQ(H.size(), 1u);
  ASSERT_EQ(H.disk_corners.size(), 1u);
  for (int v = 0; v < M.A().num_vertices(); ++v) {
    EXPECT_GE(H.potential[0][v], -1e-12);
    EXPECT_LE(H.potential[0][v], 1 + 1e-12);
  }
  // the square keeps its corners: u is linear across it, so its gradient is constant
  double gmin = 1e300, gmax = 0;
  for (const auto& g : H.face_gradient[0]) { gmin = std::min(gmin, g.norm()); gmax = std::max(gmax, g.norm()); }
  EXPECT_LT(gmax / gmin, 1.0 + 1e-6);
}

// The flat foliation's rectangle: its corners given as points, in the boundary's
// order, fix the rectangle map's sides (u = 0 from the first to the second, 1 from
// the third to the fourth), and u is then linear, to the solver's precision; the
// next rotation of the same corners exchanges the sides.
TEST(HarmonicForms, DiskCornerPointsFixTheRectangleSides) {
  const Point_2 P[4] = {Point_2(0, 0), Point_2(3, 0), Point_2(3, 2), Point_2(0, 2)};
  Polygon_domain rectangle;
  rectangle.outer.assign(P, P + 4);
  Polygon_meshing_options mo;
  mo.target_faces = 3000;
  const Surface_mesh m = mesh_polygon_domain(rectangle, mo);
  auto M = indexed(m);
  const internal::Mesh_arrays& A = M.A();
  for (int rotation : {0, 1}) {
    Harmonic_one_form_options opt;
    for (int k = 0; k < 4; ++k) {
      const Point_2& p = P[(k + rotation) % 4];
      opt.disk_corner_points.push_back({p.x(), p.y(), 0});
    }
    const Harmonic_one_forms H = compute_harmonic_one_forms(A, 0, opt);
    ASSERT_EQ(H.kind, One_form_kind::disk_rectangle);
    EXPECT_TRUE(H.disk_corner_spreads.empty()); // no candidate tried
    double worst = 0;
    for (int v = 0; v < A.num_vertices(); ++v) {
      const double expected = rotation == 0 ? A.position[v].y() / 2 : 1 - A.position[v].x() / 3;
      worst = std::max(worst, std::abs(H.potential[0][v] - expected));
    }
    EXPECT_LT(worst, 1e-8) << "rotation " << rotation;
  }
  Harmonic_one_form_options three, crossed;
  for (int k = 0; k < 3; ++k) three.disk_corner_points.push_back({P[k].x(), P[k].y(), 0});
  for (int k : {0, 2, 1, 3}) crossed.disk_corner_points.push_back({P[k].x(), P[k].y(), 0});
  EXPECT_THROW(compute_harmonic_one_forms(A, 0, three), Error);
  EXPECT_THROW(compute_harmonic_one_forms(A, 0, crossed), Error);
}

// The flat foliation's two solves are skipped where their answer is affine, and
// checked, not assumed: a rectangle's map is the affine function (the solver's to
// 1e-9), while a trapezoid's free slanted sides (zero Neumann) and a boundary value
// off the plane by 1e-3 have none. A constant field is integrated exactly on the
// wedges; a rotating one (not a gradient) is not.
TEST(HarmonicForms, AffineAnswersAreTakenOnlyWhereTheySolve) {
  auto boundary_problem = [](const Polygon_domain& d, const internal::Mesh_arrays& A, std::vector<char>& fixed,
                             std::vector<double>& values) {
    fixed.assign(A.num_vertices(), 0);
    values.assign(A.num_vertices(), 0.0);
    const double top = d.outer[2].y();
    for (int v = 0; v < A.num_vertices(); ++v) {
      const double y = A.position[v].y();
      if (std::abs(y) < 1e-12 || std::abs(y - top) < 1e-12) {
        fixed[v] = 1;
        values[v] = y / top;
      }
    }
  };
  Polygon_meshing_options mo;
  mo.target_faces = 3000;
  Polygon_domain rectangle, trapezoid;
  rectangle.outer = {Point_2(0, 0), Point_2(3, 0), Point_2(3, 2), Point_2(0, 2)};
  trapezoid.outer = {Point_2(0, 0), Point_2(3, 0), Point_2(2.5, 2), Point_2(0.5, 2)};
  for (const Polygon_domain* d : {&rectangle, &trapezoid}) {
    const Surface_mesh m = mesh_polygon_domain(*d, mo);
    auto M = indexed(m);
    const internal::Mesh_arrays& A = M.A();
    const Cotangent_weights W = cotangent_weights(A);
    std::vector<char> fixed;
    std::vector<double> values;
    boundary_problem(*d, A, fixed, values);
    const auto affine = affine_harmonic_extension(A, W, fixed, values);
    if (d == &trapezoid) {
      EXPECT_FALSE(affine); // (the solver's u bends towards the slanted sides)
      continue;
    }
    ASSERT_TRUE(affine);
    Dirichlet_solver<> D(A, W, fixed);
    const std::vector<double> solved = D.solve(values);
    for (int v = 0; v < A.num_vertices(); ++v) ASSERT_NEAR((*affine)[v], solved[v], 1e-9) << v;
    for (int v = 0; v < A.num_vertices(); ++v)
      if (fixed[v] && values[v] > 0.5) { values[v] += 1e-3; break; }
    EXPECT_FALSE(affine_harmonic_extension(A, W, fixed, values));

    // the wedges of a mesh with no cut: one per vertex, vertex 0 pinned
    Natural_coordinates N;
    N.num_wedges = A.num_vertices();
    N.cut_edge.assign(A.num_edges(), 0);
    N.wedge = A.corner;
    std::vector<char> pinned(A.num_vertices(), 0);
    pinned[0] = 1;
    const internal::Vec3 G(0.3, -1.2, 0), p0 = A.position[0];
    std::vector<double> x;
    ASSERT_TRUE(internal::integrate_exact_gradient(A, N, pinned, [&](int) { return G; }, x));
    for (int v = 0; v < A.num_vertices(); ++v) ASSERT_NEAR(x[v], G.dot(A.position[v] - p0), 1e-12) << v;
    EXPECT_FALSE(internal::integrate_exact_gradient(A, N, pinned, [&](int f) {
      const internal::Vec3 c = A.centroid(f);
      return internal::Vec3(-c.y(), c.x(), 0); // (curl 2: no potential)
    }, x));
  }
}

namespace {
Surface_mesh mesh_of_about(const Polygon_domain& d, std::size_t faces) {
  Polygon_meshing_options mo;
  mo.target_faces = faces;
  return mesh_polygon_domain(d, mo);
}

// The lane excess of a disk's chosen rectangle map, which no candidate's is below;
// infinity if the surface is not a disk.
double chosen_lane_excess(const internal::Mesh_arrays& A, const Harmonic_one_forms& H, std::size_t min_candidates) {
  EXPECT_EQ(H.kind, One_form_kind::disk_rectangle);
  EXPECT_GE(H.disk_corner_spreads.size(), min_candidates);
  if (H.kind != One_form_kind::disk_rectangle) return std::numeric_limits<double>::infinity();
  const double chosen = internal::lane_spread(A, H.potential[0]);
  for (double s : H.disk_corner_spreads) EXPECT_LE(chosen, s * (1 + 1e-9));
  return chosen;
}
} // namespace

// A field outline is rarely a clean quadrilateral. A 40 x 10 strip with rounded
// corners (turns of 11 degrees) and zigzag sides (turns of 28 degrees every unit) has
// dozens of turns sharper than its corners, so "the four sharpest turns" would put
// all four rectangle corners on one side. The corners are chosen among candidate sets
// by how evenly the lanes would be spaced: the enclosing rectangle's corners win, and
// the rectangle map is then nearly affine (|grad u| varies little).
TEST(HarmonicForms, DiskCornersGiveEvenLanesOnAJaggedStrip) {
  Polygon_domain d;
  const double L = 40, W = 10, a = 0.25;
  auto arc = [&](double cx, double cy, double from_deg) {
    for (int k = 0; k < 8; ++k) {
      const double t = (from_deg + 90.0 * k / 8) * M_PI / 180;
      d.outer.push_back(Point_2(cx + std::cos(t), cy + std::sin(t)));
    }
  };
  for (int i = 1; i <= 38; ++i) d.outer.push_back(Point_2(i, (i % 2) * a));
  arc(L - 1, 1, -90);
  for (int i = 1; i <= 8; ++i) d.outer.push_back(Point_2(L, i));
  arc(L - 1, W - 1, 0);
  for (int i = 1; i <= 38; ++i) d.outer.push_back(Point_2(L - i, W - (i % 2) * a));
  arc(1, W - 1, 90);
  for (int i = 1; i <= 8; ++i) d.outer.push_back(Point_2(0, W - i));
  arc(1, 1, 180);
  Surface_mesh m = mesh_of_about(d, 6000);
  auto M = indexed(m);
  Harmonic_one_forms H = compute_harmonic_one_forms(M.A(), 0);
  // the rectangle's and another candidate were compared
  const double chosen = chosen_lane_excess(M.A(), H, 2);
  EXPECT_LT(chosen, 1.6);
  for (int v : H.disk_corners[0]) {
    const internal::Vec3& p = M.A().position[v];
    double nearest = 1e300;
    for (auto [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {L, 0}, {L, W}, {0, W}})
      nearest = std::min(nearest, std::hypot(p.x() - x, p.y() - y));
    EXPECT_LT(nearest, 1.0) << "corner vertex at " << p.transpose();
  }
}

// A C-shaped field: a 60 x 60 square less a 40 x 30 notch from its right side. The
// rectangle map across the C (from its outer side to the notch) fans out from the
// notch's reflex corners. The domain's two ends, the arm tips, are a candidate: the
// leaves then run along the arms, and that map is the most even one.
TEST(HarmonicForms, DiskCornersOnTheEndsOfACShapedField) {
  Polygon_domain d;
  for (auto [x, y] : std::vector<std::pair<double, double>>{
           {0, 0}, {60, 0}, {60, 15}, {20, 15}, {20, 45}, {60, 45}, {60, 60}, {0, 60}})
    d.outer.push_back(Point_2(x, y));
  Surface_mesh m = mesh_of_about(d, 6000);
  auto M = indexed(m);
  Harmonic_one_forms H = compute_harmonic_one_forms(M.A(), 0);
  const double chosen = chosen_lane_excess(M.A(), H, 3);
  ASSERT_TRUE(std::isfinite(chosen));
  // the arms' tips are the fixed arcs: u is 0 on one, 1 on the other
  std::vector<std::pair<double, double>> tips{{60, 0}, {60, 15}, {60, 45}, {60, 60}};
  for (int v : H.disk_corners[0]) {
    const internal::Vec3& p = M.A().position[v];
    double nearest = 1e300;
    for (auto [x, y] : tips) nearest = std::min(nearest, std::hypot(p.x() - x, p.y() - y));
    EXPECT_LT(nearest, 1.0) << "corner vertex at " << p.transpose();
  }
  // and u runs along the C: it is 1/2 in the middle of the spine, not on a side
  double mid = 0, best = 1e300;
  for (int v = 0; v < M.A().num_vertices(); ++v) {
    const internal::Vec3& p = M.A().position[v];
    const double dist = std::hypot(p.x() - 10, p.y() - 30);
    if (dist < best) { best = dist; mid = H.potential[0][v]; }
  }
  EXPECT_NEAR(mid, 0.5, 0.05);
  // the candidates offered for planning besides it: within the tolerance, not it
  const int used = chosen_disk_corner_set(H);
  ASSERT_GE(used, 0);
  EXPECT_EQ(H.disk_corner_sets.size(), H.disk_corner_spreads.size());
  EXPECT_NEAR(H.disk_corner_spreads[used], chosen, 1e-9 * chosen);
  for (double tolerance : {0.0, 0.1, 10.0}) {
    std::size_t expected = 0;
    for (std::size_t k = 0; k < H.disk_corner_spreads.size(); ++k)
      expected += int(k) != used && H.disk_corner_spreads[k] <= chosen * (1 + tolerance);
    const std::vector<std::size_t> close = close_disk_corner_sets(H, tolerance);
    EXPECT_EQ(close.size(), expected) << "tolerance " << tolerance;
    for (std::size_t k : close) EXPECT_NE(int(k), used);
  }
}

TEST(HarmonicForms, SameOnPolyhedron) {
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  Polyhedron p;
  read_triangle_mesh(data("mech-holes-shark.off"), p);
  Surface_mesh s;
  read_triangle_mesh(data("mech-holes-shark.off"), s);
  auto Mp = indexed(p);
  auto Ms = indexed(s);
  Harmonic_one_forms Hp = compute_harmonic_one_forms(Mp.A(), 0), Hs = compute_harmonic_one_forms(Ms.A(), 0);
  ASSERT_EQ(Hp.size(), 3u);
  ASSERT_EQ(Hs.size(), 3u);
  // fluxes are intrinsic: the same up to the order of loops
  std::vector<double> fp(Hp.flux.data(), Hp.flux.data() + Hp.flux.size()),
      fs(Hs.flux.data(), Hs.flux.data() + Hs.flux.size());
  std::sort(fp.begin(), fp.end());
  std::sort(fs.begin(), fs.end());
  for (std::size_t i = 0; i < fp.size(); ++i) EXPECT_NEAR(fp[i], fs[i], 1e-8 * std::abs(fs.back()));
}

TEST(HarmonicForms, SphereIsRefused) {
  Surface_mesh m = mesh_file("sphere.off");
  auto M = indexed(m);
  EXPECT_THROW(compute_harmonic_one_forms(M.A(), 0), Error);
}

// Precompiled header shared by the test executables (parsing CGAL and Eigen once).
#include <gtest/gtest.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <complex>
#include <vector>
#include <string>

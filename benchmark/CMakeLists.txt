# Benchmarks: plain executables that print Markdown tables (see doc/benchmarks.md).
# Build in Release; benchmark/run_all.sh builds and runs all of them.

add_executable(bench_pipeline bench_pipeline.cpp)
target_link_libraries(bench_pipeline PRIVATE CGAL_QD::CGAL_QD cgal_qd_warnings)

add_executable(bench_coverage bench_coverage.cpp)
target_link_libraries(bench_coverage PRIVATE CGAL_QD::CGAL_QD cgal_qd_warnings)
add_executable(bench_measures bench_measures.cpp)
target_link_libraries(bench_measures PRIVATE CGAL_QD::CGAL_QD cgal_qd_warnings)
add_executable(bench_plan bench_plan.cpp)
target_link_libraries(bench_plan PRIVATE CGAL_QD::CGAL_QD cgal_qd_warnings)
if(TARGET CGAL_QD::CHOLMOD)
  add_executable(bench_solvers bench_solvers.cpp)
  target_link_libraries(bench_solvers PRIVATE CGAL_QD::CHOLMOD cgal_qd_warnings)
endif()

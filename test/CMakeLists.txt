find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per pipeline stage; they share one precompiled header so that the
# CGAL/Eigen templates are parsed once (2-core CI machines).
set(CGAL_QD_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(_cgal_qd_pch_owner "")

function(cgal_qd_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE CGAL_QD::CGAL_QD GTest::gtest GTest::gtest_main cgal_qd_warnings)
  target_compile_definitions(${name} PRIVATE
    CGAL_QD_TEST_DATA_DIR="${CGAL_QD_TEST_DATA_DIR}"
    CGAL_QD_EXAMPLES_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data"
    CGAL_QD_BINARY="$<TARGET_FILE:cgal_qd>")
  if(NOT _cgal_qd_pch_owner)
    target_precompile_headers(${name} PRIVATE pch.h)
    set(_cgal_qd_pch_owner ${name} PARENT_SCOPE)
  else()
    target_precompile_headers(${name} REUSE_FROM ${_cgal_qd_pch_owner})
  endif()
  add_dependencies(${name} cgal_qd)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

cgal_qd_add_test(test_input test_input.cpp test_polygon_input.cpp)
cgal_qd_add_test(test_decomposition test_forms.cpp test_decomposition.cpp)
cgal_qd_add_test(test_measures test_measures.cpp)
cgal_qd_add_test(test_path test_path.cpp)
cgal_qd_add_test(test_boustrophedon test_boustrophedon.cpp)

# The command-line program's behaviour on good and bad input (exit codes, messages).
add_test(NAME cli_bad_input COMMAND ${CMAKE_COMMAND}
  -DCGAL_QD=$<TARGET_FILE:cgal_qd> -DDATA=${CGAL_QD_TEST_DATA_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.cmake)

# `cgal_qd evaluate` on a hand-written path with analytic coverage and overlap;
# a bad radius exits 5.
add_test(NAME cli_evaluate COMMAND ${CMAKE_COMMAND}
  -DCGAL_QD=$<TARGET_FILE:cgal_qd> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_evaluate
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_evaluate.cmake)
set_tests_properties(cli_evaluate PROPERTIES TIMEOUT 300)
add_test(NAME cli_islands COMMAND ${CMAKE_COMMAND}
  -DCGAL_QD=$<TARGET_FILE:cgal_qd> -DFIELD=${CMAKE_CURRENT_SOURCE_DIR}/data/ee_field_103_obstacles.wkt
  -DSAMPLE2=${CMAKE_CURRENT_SOURCE_DIR}/data/sample_2.dat
  -DDONUT=${PROJECT_SOURCE_DIR}/examples/data/three_hole_donut.wkt
  -DANNULUS=${PROJECT_SOURCE_DIR}/examples/data/annulus.wkt
  -DFOUR=${PROJECT_SOURCE_DIR}/examples/data/four_hole_domain.wkt
  -DPGN=${CMAKE_CURRENT_SOURCE_DIR}/data/pgn_holes.dat
  -DTERRAIN=${PROJECT_SOURCE_DIR}/examples/data/terrain_three_lakes.off
  -DTORUS=${CMAKE_CURRENT_SOURCE_DIR}/data/torus.obj
  -DEIGHT=${CMAKE_CURRENT_SOURCE_DIR}/data/eight.off
  -DPILLOW=${PROJECT_SOURCE_DIR}/examples/data/pillow_four_holes.off
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_islands -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_islands.cmake)
set_tests_properties(cli_islands PROPERTIES TIMEOUT 300)

# Mesh inputs coarser than the tool are remeshed (issue 10, mesh from the tool).
add_test(NAME cli_remesh COMMAND ${CMAKE_COMMAND}
  -DCGAL_QD=$<TARGET_FILE:cgal_qd> -DDATA=${CGAL_QD_TEST_DATA_DIR}
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_remesh -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_remesh.cmake)
set_tests_properties(cli_remesh PROPERTIES TIMEOUT 300)

# `cgal_qd plan --method boustrophedon`: warnings, sweep angle, parts and passages in
# the report (issue 12).
add_test(NAME cli_boustrophedon COMMAND ${CMAKE_COMMAND}
  -DCGAL_QD=$<TARGET_FILE:cgal_qd> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_boustrophedon
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_boustrophedon.cmake)
set_tests_properties(cli_boustrophedon PROPERTIES TIMEOUT 600)

# Determinism (issue 13): two runs of `cgal_qd plan` on five small domains write
# byte-identical path, picture and report (less its timings).
add_test(NAME cli_determinism COMMAND ${CMAKE_COMMAND}
  -DCGAL_QD=$<TARGET_FILE:cgal_qd> -DDATA=${CGAL_QD_TEST_DATA_DIR} -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples/data
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_determinism -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_determinism.cmake)
set_tests_properties(cli_determinism PROPERTIES TIMEOUT 600)

# Stability (issue 10): nl_field_188 planned flat at 0, 0.01 and 0.1 degrees gives
# lengths within 2 % of each other.
add_test(NAME cli_stability COMMAND ${CMAKE_COMMAND}
  -DCGAL_QD=$<TARGET_FILE:cgal_qd> -DDATA=${CGAL_QD_TEST_DATA_DIR}
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_stability -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_stability.cmake)
set_tests_properties(cli_stability PROPERTIES TIMEOUT 600)

# A downstream project finds the installed package with find_package(CGAL_QD).
add_test(NAME install_and_consume COMMAND ${CMAKE_COMMAND}
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer
  -DGENERATOR=${CMAKE_GENERATOR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 600)

# The full robustness suite (issue 13): 200 seeded random domains, a table against
# theory. Not part of `all` nor of CTest (minutes); scripts/run-robustness builds and
# runs it. CTest runs a quick slice of the same generator in test_decomposition.
add_executable(robustness_suite EXCLUDE_FROM_ALL robustness/robustness_suite.cpp)
target_link_libraries(robustness_suite PRIVATE CGAL_QD::CGAL_QD cgal_qd_warnings)
target_compile_definitions(robustness_suite PRIVATE CGAL_QD_TEST_DATA_DIR="${CGAL_QD_TEST_DATA_DIR}")

# Small programs on the C++ API, to copy from (see README.md). Each is run by CTest
# on bundled data and writes its path and picture into the build directory.
set(CGAL_QD_EXAMPLES plan_field_with_obstacles plan_field_straight_lanes plan_terrain_with_lakes
                     plan_closed_surface_polyhedron)
foreach(example ${CGAL_QD_EXAMPLES})
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL_QD::CGAL_QD cgal_qd_warnings)
endforeach()
add_custom_target(examples DEPENDS ${CGAL_QD_EXAMPLES})
if(CGAL_QD_BUILD_TESTS)
  set(out ${CMAKE_CURRENT_BINARY_DIR})
  # the three-hole donut, with the example's defaults (no arguments)
  add_test(NAME example_field_with_obstacles_donut COMMAND plan_field_with_obstacles WORKING_DIRECTORY ${out})
  add_test(NAME example_field_with_obstacles
           COMMAND plan_field_with_obstacles ${CMAKE_CURRENT_SOURCE_DIR}/data/four_hole_domain.wkt 0.15
                   ${out}/four_hole_path.csv ${out}/four_hole_plan.svg)
  add_test(NAME example_field_straight_lanes
           COMMAND plan_field_straight_lanes ${PROJECT_SOURCE_DIR}/test/data/nl_field_188_obstacles.wkt 1.5
                   ${out}/nl_field_straight_path.csv ${out}/nl_field_straight_plan.svg)
  add_test(NAME example_terrain_with_lakes
           COMMAND plan_terrain_with_lakes ${CMAKE_CURRENT_SOURCE_DIR}/data/terrain_three_lakes.off 1.5
                   ${out}/terrain_path.csv ${out}/terrain_plan.svg)
  add_test(NAME example_closed_surface_polyhedron
           COMMAND plan_closed_surface_polyhedron ${PROJECT_SOURCE_DIR}/test/data/eight.off 0.03
                   ${out}/eight_path.obj ${out}/eight_plan.svg)
  set_tests_properties(example_field_with_obstacles_donut example_field_with_obstacles example_field_straight_lanes
                       example_terrain_with_lakes
                       example_closed_surface_polyhedron PROPERTIES TIMEOUT 600)
endif()

# Small programs on the C++ API, to copy from. Each is run by CTest on bundled data.
foreach(example plan_field_with_obstacles plan_closed_surface_polyhedron)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL_QD::CGAL_QD cgal_qd_warnings)
endforeach()
if(CGAL_QD_BUILD_TESTS)
  add_test(NAME example_field_with_obstacles
           COMMAND plan_field_with_obstacles ${CMAKE_CURRENT_SOURCE_DIR}/data/four_hole_domain.wkt 0.15
                   ${CMAKE_CURRENT_BINARY_DIR}/four_hole_path.csv)
  add_test(NAME example_closed_surface_polyhedron
           COMMAND plan_closed_surface_polyhedron ${PROJECT_SOURCE_DIR}/test/data/eight.off 0.03
                   ${CMAKE_CURRENT_BINARY_DIR}/eight_path.obj)
endif()

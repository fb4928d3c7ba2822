# A downstream project: finds the installed CGAL_QD and uses it.
cmake_minimum_required(VERSION 3.16)
project(cgal_qd_consumer CXX)
find_package(CGAL_QD REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE CGAL_QD::CGAL_QD)

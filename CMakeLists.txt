cmake_minimum_required(VERSION 3.16)
project(CGAL_QD VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(CGAL_QD_BUILD_TESTS "Build the test suite" ON)
option(CGAL_QD_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(CGAL_QD_BUILD_EXAMPLES "Build the examples" ON)

# CGAL 5 is header-only; do not let it force its own build type.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(PROJ REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(Threads REQUIRED)

include(GNUInstallDirs)

# ---------------------------------------------------------------- the library
add_library(CGAL_QD INTERFACE)
add_library(CGAL_QD::CGAL_QD ALIAS CGAL_QD)
target_include_directories(CGAL_QD INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(CGAL_QD INTERFACE cxx_std_17)
target_link_libraries(CGAL_QD INTERFACE CGAL::CGAL Eigen3::Eigen PROJ::proj nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(CGAL_QD INTERFACE CGAL_EIGEN3_ENABLED)

# Optional: CHOLMOD (SuiteSparse, Debian libsuitesparse-dev) for
# CGAL_QD/cholmod_solver.h. Link CGAL_QD::CHOLMOD to use it.
find_path(CGAL_QD_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CGAL_QD_CHOLMOD_LIBRARY cholmod)
if(CGAL_QD_CHOLMOD_INCLUDE_DIR AND CGAL_QD_CHOLMOD_LIBRARY)
  add_library(CGAL_QD_CHOLMOD INTERFACE)
  add_library(CGAL_QD::CHOLMOD ALIAS CGAL_QD_CHOLMOD)
  target_include_directories(CGAL_QD_CHOLMOD INTERFACE ${CGAL_QD_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(CGAL_QD_CHOLMOD INTERFACE CGAL_QD ${CGAL_QD_CHOLMOD_LIBRARY})
  message(STATUS "CHOLMOD found: ${CGAL_QD_CHOLMOD_LIBRARY} (CGAL_QD::CHOLMOD, bench_solvers)")
else()
  message(STATUS "CHOLMOD not found: CGAL_QD/cholmod_solver.h unavailable (apt-get install libsuitesparse-dev)")
endif()

# Warnings for our own targets only (not propagated to consumers).
add_library(cgal_qd_warnings INTERFACE)
target_compile_options(cgal_qd_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter)

# AddressSanitizer + UndefinedBehaviorSanitizer on our targets (scripts/run-sanitizers).
option(CGAL_QD_SANITIZE "Build our targets with -fsanitize=address,undefined" OFF)
if(CGAL_QD_SANITIZE)
  target_compile_options(cgal_qd_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined)
  target_link_options(cgal_qd_warnings INTERFACE -fsanitize=address,undefined)
endif()
# libFuzzer harnesses of the readers (test/fuzz/README.md); needs clang. Never
# part of the default build or of CI.
option(CGAL_QD_FUZZ "Build the libFuzzer harnesses under test/fuzz (clang only)" OFF)

# ---------------------------------------------------------------- the program
find_package(CLI11 REQUIRED CONFIG)
option(CGAL_QD_BUILD_PROGRAM "Build the cgal_qd command-line program" ON)
if(CGAL_QD_BUILD_PROGRAM)
add_executable(cgal_qd src/cgal_qd.cpp src/domain_input.cpp src/evaluate_command.cpp src/output_files.cpp
                       src/plan_auto_command.cpp src/plan_boustrophedon_command.cpp src/plan_command.cpp)
target_link_libraries(cgal_qd PRIVATE CGAL_QD::CGAL_QD CLI11::CLI11 nlohmann_json::nlohmann_json cgal_qd_warnings)
install(TARGETS cgal_qd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# ---------------------------------------------------------------- install + package config
install(DIRECTORY include/CGAL_QD DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS CGAL_QD EXPORT CGAL_QDTargets)
install(EXPORT CGAL_QDTargets NAMESPACE CGAL_QD:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_QD)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/CGAL_QDConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_QDConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_QD)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CGAL_QDConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CGAL_QDConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/CGAL_QDConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_QD)

if(CGAL_QD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(CGAL_QD_FUZZ)
  add_subdirectory(test/fuzz)
endif()
if(CGAL_QD_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/CMakeLists.txt)
  add_subdirectory(benchmark)
endif()
if(CGAL_QD_BUILD_EXAMPLES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()

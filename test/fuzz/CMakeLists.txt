# libFuzzer harnesses of the input readers. Configure a separate build with
#   CXX=clang++-14 cmake -S . -B build-fuzz -DCGAL_QD_FUZZ=ON -DCGAL_QD_BUILD_TESTS=OFF ...
# (scripts/run-fuzzers does it) and run e.g. build-fuzz/test/fuzz/fuzz_wkt test/fuzz/corpus/wkt.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CGAL_QD_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
endif()
foreach(reader mesh wkt geojson cgal_text)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_libraries(fuzz_${reader} PRIVATE CGAL_QD::CGAL_QD)
  target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -g)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

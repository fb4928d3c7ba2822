cmake_minimum_required(VERSION 3.16)
# Installs the library into a scratch prefix and builds a tiny out-of-tree
# project against it with find_package(CGAL_QD).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK}/build -G ${GENERATOR} -DCMAKE_INSTALL_PREFIX=${WORK}/prefix
    -DCGAL_QD_BUILD_TESTS=OFF -DCGAL_QD_BUILD_BENCHMARKS=OFF -DCGAL_QD_BUILD_EXAMPLES=OFF -DCGAL_QD_BUILD_PROGRAM=OFF)
run(${CMAKE_COMMAND} --install ${WORK}/build)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/test/consumer -B ${WORK}/consumer -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK}/consumer)
run(${WORK}/consumer/consumer ${SOURCE_DIR}/test/data/eight.off)

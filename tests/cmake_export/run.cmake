# Installs homotopath (core and io only) into a scratch prefix, then configures,
# builds and runs the consumer project against it.
file(REMOVE_RECURSE ${BUILD_DIR})
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}")
  endif()
endfunction()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BUILD_DIR}/lib -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${COMPILER} -DHOMOTOPATH_BUILD_TESTS=OFF -DHOMOTOPATH_BUILD_BENCH=OFF
    -DHOMOTOPATH_BUILD_CLI=OFF -DHOMOTOPATH_BUILD_ROS=OFF -DHOMOTOPATH_BUILD_PYTHON=OFF
    -DHOMOTOPATH_BUILD_DRIVE=OFF -DCMAKE_INSTALL_PREFIX=${BUILD_DIR}/prefix)
run(${CMAKE_COMMAND} --build ${BUILD_DIR}/lib -j2)
run(${CMAKE_COMMAND} --install ${BUILD_DIR}/lib)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/cmake_export -B ${BUILD_DIR}/consumer
    -DCMAKE_PREFIX_PATH=${BUILD_DIR}/prefix -DCMAKE_CXX_COMPILER=${COMPILER})
run(${CMAKE_COMMAND} --build ${BUILD_DIR}/consumer)
run(${BUILD_DIR}/consumer/consumer)
run(${BUILD_DIR}/consumer/core_consumer)
run(${BUILD_DIR}/consumer/maps_consumer)

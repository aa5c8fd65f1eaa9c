# libFuzzer needs clang: configure with CMAKE_CXX_COMPILER=clang++ and
# -DHOMOTOPATH_BUILD_FUZZ=ON (scripts/run-tests.sh does).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HOMOTOPATH_BUILD_FUZZ needs clang (libFuzzer)")
endif()
add_executable(fuzz_map_parser fuzz_map_parser.cpp)
target_link_options(fuzz_map_parser PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_map_parser PRIVATE homotopath::io)
add_executable(fuzz_grid_parser fuzz_grid_parser.cpp)
target_link_options(fuzz_grid_parser PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_grid_parser PRIVATE homotopath::io)

set(HOMOTOPATH_FUZZ_SECONDS 20 CACHE STRING "Length of the fuzz run registered in ctest")
if(HOMOTOPATH_BUILD_TESTS)
  add_test(NAME fuzz_map_parser_short
    COMMAND fuzz_map_parser -max_total_time=${HOMOTOPATH_FUZZ_SECONDS} -max_len=4096
            -dict=${CMAKE_CURRENT_SOURCE_DIR}/map.dict
            -timeout=5 -rss_limit_mb=2048 ${CMAKE_CURRENT_BINARY_DIR}/corpus-work
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
  set_tests_properties(fuzz_map_parser_short PROPERTIES LABELS fuzz)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus-work)
  # The grid readers: YAML metadata and PGM/PNG images (the first byte picks which).
  add_test(NAME fuzz_grid_parser_short
    COMMAND fuzz_grid_parser -max_total_time=${HOMOTOPATH_FUZZ_SECONDS} -max_len=4096
            -timeout=5 -rss_limit_mb=2048 ${CMAKE_CURRENT_BINARY_DIR}/grid-corpus-work
            ${CMAKE_CURRENT_SOURCE_DIR}/grid-corpus)
  set_tests_properties(fuzz_grid_parser_short PROPERTIES LABELS fuzz)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/grid-corpus-work)
endif()

# libFuzzer target for the maneuver-table reader (configure with -DGYROPANEL_BUILD_FUZZ=ON and
# CC=clang CXX=clang++). Only the reader's own sources are compiled in, instrumented: it
# depends on nothing else in the core, and the sanitizers then cover exactly the code fuzzed.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "table_reader_fuzz needs clang (libFuzzer); it is not built with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
add_executable(table_reader_fuzz
  table_reader_fuzz.cpp
  ${CMAKE_SOURCE_DIR}/src/model/csv.cpp
  ${CMAKE_SOURCE_DIR}/src/model/diagnostic.cpp
  ${CMAKE_SOURCE_DIR}/src/model/column_suggestions.cpp
  ${CMAKE_SOURCE_DIR}/src/model/edit_distance.cpp
  ${CMAKE_SOURCE_DIR}/src/model/table_number.cpp
  ${CMAKE_SOURCE_DIR}/src/model/table_reader.cpp
  ${CMAKE_SOURCE_DIR}/src/model/text_util.cpp)
target_include_directories(table_reader_fuzz PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_compile_options(table_reader_fuzz PRIVATE ${fuzz_flags} -g -fno-omit-frame-pointer)
target_link_options(table_reader_fuzz PRIVATE ${fuzz_flags})

# `cmake --build build-fuzz --target run_table_reader_fuzz` fuzzes for a minute; new inputs go
# to the build tree, the seed corpus in the source tree stays as committed.
set(FUZZ_SECONDS 60 CACHE STRING "How long run_table_reader_fuzz runs")
add_custom_target(run_table_reader_fuzz
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/corpus
  COMMAND table_reader_fuzz -max_total_time=${FUZZ_SECONDS} -max_len=4096
          -dict=${CMAKE_CURRENT_SOURCE_DIR}/table.dict
          ${CMAKE_CURRENT_BINARY_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus
  DEPENDS table_reader_fuzz
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  USES_TERMINAL)

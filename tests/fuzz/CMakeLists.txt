# libFuzzer target for the maneuver-table reader (configure with -DGYROPANEL_BUILD_FUZZ=ON and
# CC=clang CXX=clang++). Only the reader's own sources are compiled in, instrumented: it
# depends on nothing else in the core, and the sanitizers then cover exactly the code fuzzed.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "table_reader_fuzz needs clang (libFuzzer); it is not built with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
# The table reader and what it needs (its settings lines included).
set(table_reader_sources
  ${CMAKE_SOURCE_DIR}/src/model/csv.cpp
  ${CMAKE_SOURCE_DIR}/src/model/diagnostic.cpp
  ${CMAKE_SOURCE_DIR}/src/model/column_suggestions.cpp
  ${CMAKE_SOURCE_DIR}/src/model/edit_distance.cpp
  ${CMAKE_SOURCE_DIR}/src/model/table_number.cpp
  ${CMAKE_SOURCE_DIR}/src/model/table_reader.cpp
  ${CMAKE_SOURCE_DIR}/src/model/flight_settings.cpp
  ${CMAKE_SOURCE_DIR}/src/model/civil_time.cpp
  ${CMAKE_SOURCE_DIR}/src/model/real_environment.cpp
  # the settings' wind, turbulence and default field
  ${CMAKE_SOURCE_DIR}/src/model/wind.cpp
  ${CMAKE_SOURCE_DIR}/src/model/turbulence.cpp
  ${CMAKE_SOURCE_DIR}/src/model/magnetic_field.cpp
  # (the gust series over a trajectory shares turbulence.cpp with the level's name)
  ${CMAKE_SOURCE_DIR}/src/model/trajectory.cpp
  ${CMAKE_SOURCE_DIR}/src/model/kinematics.cpp
  ${CMAKE_SOURCE_DIR}/src/model/atmosphere.cpp
  ${CMAKE_SOURCE_DIR}/src/model/angles.cpp
  ${CMAKE_SOURCE_DIR}/src/model/segment.cpp
  ${CMAKE_SOURCE_DIR}/src/model/euler_closed_form.cpp
  ${CMAKE_SOURCE_DIR}/src/model/euler_summary.cpp
  ${CMAKE_SOURCE_DIR}/src/model/text_util.cpp
  ${CMAKE_SOURCE_DIR}/src/model/number_text.cpp
  # the `aircraft` setting names a bundled profile or reads one
  ${CMAKE_SOURCE_DIR}/src/model/aircraft_profile.cpp
  ${CMAKE_SOURCE_DIR}/src/model/toml_guard.cpp
  ${CMAKE_BINARY_DIR}/generated/embedded_files.cpp)
# aircraft_profile.cpp reads TOML in header-only mode, as in src/model.
set(table_reader_definitions TOML_HEADER_ONLY=1)
add_executable(table_reader_fuzz table_reader_fuzz.cpp ${table_reader_sources})
target_include_directories(table_reader_fuzz PRIVATE ${CMAKE_SOURCE_DIR}/include ${TOMLPP_INCLUDE_DIRS})
target_compile_definitions(table_reader_fuzz PRIVATE ${table_reader_definitions})
target_compile_options(table_reader_fuzz PRIVATE ${fuzz_flags} -g -fno-omit-frame-pointer)
target_link_options(table_reader_fuzz PRIVATE ${fuzz_flags})
target_link_libraries(table_reader_fuzz PRIVATE PkgConfig::GEOGRAPHICLIB)

# `cmake --build build-fuzz --target run_table_reader_fuzz` fuzzes for a minute; new inputs go
# to the build tree, the seed corpus in the source tree stays as committed. The run_* targets
# are not in Ninja's console pool, so one `cmake --build -j3 --target run_a run_b run_c` runs
# them side by side (.ci/run); Ninja prints each one's output when it ends.
set(FUZZ_SECONDS 60 CACHE STRING "How long run_table_reader_fuzz runs")
add_custom_target(run_table_reader_fuzz
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/corpus
  COMMAND table_reader_fuzz -max_total_time=${FUZZ_SECONDS} -timeout=10 -max_len=4096
          -dict=${CMAKE_CURRENT_SOURCE_DIR}/table.dict
          ${CMAKE_CURRENT_BINARY_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus
  DEPENDS table_reader_fuzz
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The track readers and the fit (`gyropanel import`), the same way: their sources compiled in,
# instrumented; expat and GeographicLib linked as they are.
add_executable(track_reader_fuzz
  track_reader_fuzz.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/track.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/xml_events.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/gpx_reader.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/kml_reader.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/igc_reader.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/acmi_reader.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/track_csv_reader.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/reader_diagnostics.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/track_fit.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/track_smoothing.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/fit_rows.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/fit_search.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/fit_breaks.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/fit_walk.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/fit_merge.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/fit_adjust.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/fit_window.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/fit_segment.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/fit_notes.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/fit_deviation.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/fit_cancel.cpp
  ${CMAKE_SOURCE_DIR}/src/interop/local_frame.cpp
  ${CMAKE_SOURCE_DIR}/src/model/table_writer.cpp
  ${table_reader_sources})
target_include_directories(track_reader_fuzz PRIVATE ${CMAKE_SOURCE_DIR}/include ${TOMLPP_INCLUDE_DIRS})
target_compile_definitions(track_reader_fuzz PRIVATE ${table_reader_definitions})
target_compile_options(track_reader_fuzz PRIVATE ${fuzz_flags} -g -fno-omit-frame-pointer)
target_link_options(track_reader_fuzz PRIVATE ${fuzz_flags})
target_link_libraries(track_reader_fuzz PRIVATE PkgConfig::EXPAT PkgConfig::GEOGRAPHICLIB)

# `cmake --build build-fuzz --target run_track_reader_fuzz` fuzzes for TRACK_FUZZ_SECONDS.
set(TRACK_FUZZ_SECONDS 20 CACHE STRING "How long run_track_reader_fuzz runs")
add_custom_target(run_track_reader_fuzz
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/track_corpus
  COMMAND track_reader_fuzz -max_total_time=${TRACK_FUZZ_SECONDS} -timeout=10 -max_len=4096
          -dict=${CMAKE_CURRENT_SOURCE_DIR}/track.dict
          ${CMAKE_CURRENT_BINARY_DIR}/track_corpus ${CMAKE_CURRENT_SOURCE_DIR}/track_corpus
  DEPENDS track_reader_fuzz
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The lesson and answers readers (src/lesson), instrumented; the model they call (the settings
# lines' reader, the instrument mode's name) linked from its library.
add_executable(lesson_reader_fuzz
  lesson_reader_fuzz.cpp
  ${CMAKE_SOURCE_DIR}/src/lesson/lesson_reader.cpp
  ${CMAKE_SOURCE_DIR}/src/lesson/lesson_instruments.cpp
  ${CMAKE_SOURCE_DIR}/src/lesson/json_reader.cpp
  ${CMAKE_SOURCE_DIR}/src/lesson/grading.cpp)
target_include_directories(lesson_reader_fuzz PRIVATE ${CMAKE_SOURCE_DIR}/include ${TOMLPP_INCLUDE_DIRS})
target_compile_definitions(lesson_reader_fuzz PRIVATE TOML_HEADER_ONLY=1)  # as src/lesson has it
target_compile_options(lesson_reader_fuzz PRIVATE ${fuzz_flags} -g -fno-omit-frame-pointer)
target_link_options(lesson_reader_fuzz PRIVATE ${fuzz_flags})
target_link_libraries(lesson_reader_fuzz PRIVATE gyropanel_model)

set(LESSON_FUZZ_SECONDS 20 CACHE STRING "How long run_lesson_reader_fuzz runs")
add_custom_target(run_lesson_reader_fuzz
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/lesson_corpus
  COMMAND lesson_reader_fuzz -max_total_time=${LESSON_FUZZ_SECONDS} -timeout=10 -max_len=4096
          ${CMAKE_CURRENT_BINARY_DIR}/lesson_corpus ${CMAKE_CURRENT_SOURCE_DIR}/lesson_corpus
  DEPENDS lesson_reader_fuzz
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

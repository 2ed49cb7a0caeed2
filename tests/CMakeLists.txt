find_package(GTest REQUIRED)
include(GoogleTest)

# The test programs and their shared header are compiled with the compiler's default code
# model: a header precompiled as position-independent (-fPIC, as the module's libraries are)
# is refused by -fPIE programs.
set(CMAKE_POSITION_INDEPENDENT_CODE OFF)

# GoogleTest's headers, precompiled once and shared by every test program.
add_library(gyropanel_test_pch OBJECT support/pch_anchor.cpp)
target_link_libraries(gyropanel_test_pch PRIVATE GTest::gtest GTest::gmock Threads::Threads)
target_precompile_headers(gyropanel_test_pch PRIVATE <gtest/gtest.h> <gmock/gmock.h>)
# SDL's flags define _REENTRANT; a header precompiled without it is refused by the programs that
# have it, so every test program and the header get it (a no-op for glibc).
target_compile_definitions(gyropanel_test_pch PRIVATE _REENTRANT)
# The test code itself is compiled at -O1 (a third faster to build than -O3); the code it tests
# keeps the build's own optimisation.
set(GYROPANEL_TEST_CODE_OPT -O1)
target_compile_options(gyropanel_test_pch PRIVATE ${GYROPANEL_TEST_CODE_OPT})

# One test program per layer; tests/<layer>/*_test.cpp mirror src/<layer>/, and the fixtures
# and probes they share are in tests/support/.
#   gyropanel_test_program(NAME LAYER [RUNS_EXE] LIBRARIES...)
# RUNS_EXE: the program starts build/gyropanel, so it is built after it; the others are not
# held back by the link of the whole program.
function(gyropanel_test_program name folder)
  cmake_parse_arguments(arg "RUNS_EXE" "" "" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${arg_UNPARSED_ARGUMENTS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GYROPANEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" _REENTRANT)
  if(arg_RUNS_EXE)
    target_compile_definitions(${name} PRIVATE GYROPANEL_EXE="$<TARGET_FILE:gyropanel>")
    add_dependencies(${name} gyropanel)
  endif()
  target_compile_options(${name} PRIVATE ${GYROPANEL_TEST_CODE_OPT})
  target_precompile_headers(${name} REUSE_FROM gyropanel_test_pch)
  gtest_discover_tests(${name} PROPERTIES LABELS ${folder} DISCOVERY_TIMEOUT 60)
endfunction()

gyropanel_test_program(model_tests model gyropanel_model)
gyropanel_test_program(document_tests document gyropanel_document)
gyropanel_test_program(session_tests session gyropanel_session)
gyropanel_test_program(interop_tests interop gyropanel_interop)
gyropanel_test_program(lesson_tests lesson gyropanel_lesson)
gyropanel_test_program(cli_tests cli RUNS_EXE gyropanel_cli)
if(GYROPANEL_BUILD_APP)
  gyropanel_test_program(gauges_tests gauges gyropanel_gauges)
  gyropanel_test_program(views_tests views gyropanel_views gyropanel_session Eigen3::Eigen)
  gyropanel_test_program(render_tests render RUNS_EXE gyropanel_render)
  gyropanel_test_program(window_tests window gyropanel_window)
  # A real XDND drag and drop on the window, under its own Xvfb (tests/live/drop_test.sh);
  # skipped where Xvfb, xdotool or python3-xlib is missing. Not run again under the
  # sanitizers: it tests the X protocol path, which the in-process window tests cover there.
  if(NOT GYROPANEL_SANITIZE)
    foreach(case "ACsvOpens|${CMAKE_SOURCE_DIR}/flights/flight2.csv|gyropanel - flight2.csv"
                 "APictureChangesNothing|${CMAKE_SOURCE_DIR}/docs/images/compass.png|gyropanel - flight1.csv (built-in)"
                 "AGpxIsImported|${CMAKE_SOURCE_DIR}/tests/data/tracks/gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx|gyropanel - gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.csv *")
      string(REPLACE "|" ";" parts "${case}")
      list(GET parts 0 name)
      list(GET parts 1 file)
      list(GET parts 2 title)
      add_test(NAME LiveDrop.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live/drop_test.sh $<TARGET_FILE:gyropanel> ${file} ${title})
      set_tests_properties(LiveDrop.${name} PROPERTIES LABELS live SKIP_RETURN_CODE 77 TIMEOUT 90)
    endforeach()
  endif()
endif()
# Every include line names its layer and follows the allowed arrows (docs/architecture.md).
add_test(NAME Layers.IncludesFollowTheArrows
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py ${CMAKE_SOURCE_DIR})
set_tests_properties(Layers.IncludesFollowTheArrows PROPERTIES LABELS layers)
# No function in src/, include/ or bench/ is over 80 lines (docs/architecture.md).
add_test(NAME Style.NoFunctionIsOverEightyLines
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/style/check_function_length.py ${CMAKE_SOURCE_DIR})
set_tests_properties(Style.NoFunctionIsOverEightyLines PROPERTIES LABELS style)

if(GYROPANEL_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

# Packaging (docs/packaging.md): the data lookup, the install tree, a moved prefix, the
# validators, the man page against --help and the completion (the .deb and lintian:
# packaging/make-deb.sh).
gyropanel_test_program(packaging_tests packaging gyropanel_model)
if(GYROPANEL_BUILD_APP AND NOT GYROPANEL_SANITIZE)
  set(pkg_tests ${CMAKE_CURRENT_SOURCE_DIR}/packaging)
  add_test(NAME Packaging.InstallTree COMMAND ${pkg_tests}/install_tree_test.sh ${CMAKE_BINARY_DIR}
                                              ${CMAKE_SOURCE_DIR} ${CMAKE_INSTALL_LIBDIR})
  add_test(NAME Packaging.MovedPrefix COMMAND ${pkg_tests}/moved_prefix_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_VERSION})
  add_test(NAME Packaging.Validators COMMAND ${pkg_tests}/validate_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_VERSION})
  add_test(NAME Packaging.ManPageListsEveryCommandAndOption
           COMMAND python3 ${pkg_tests}/check_manpage.py $<TARGET_FILE:gyropanel> ${CMAKE_BINARY_DIR}/gyropanel.1.gz)
  add_test(NAME Packaging.BashCompletion COMMAND ${pkg_tests}/completion_test.sh $<TARGET_FILE:gyropanel>
                                                 ${CMAKE_SOURCE_DIR}/packaging/gyropanel.bash-completion)
  set_tests_properties(Packaging.InstallTree Packaging.MovedPrefix Packaging.Validators
                       Packaging.ManPageListsEveryCommandAndOption Packaging.BashCompletion
                       PROPERTIES LABELS packaging SKIP_RETURN_CODE 77 TIMEOUT 120)
  # Each writes install_manifest.txt in the build folder: one at a time.
  set_tests_properties(Packaging.InstallTree Packaging.MovedPrefix Packaging.Validators
                       PROPERTIES RESOURCE_LOCK gyropanel_install_manifest)
endif()

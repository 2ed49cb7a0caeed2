find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per source folder; tests/<folder>/*_test.cpp mirror src/<folder>/.
function(gyropanel_test_program name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src/${folder})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GYROPANEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GYROPANEL_EXE="$<TARGET_FILE:gyropanel>")
  add_dependencies(${name} gyropanel)
  gtest_discover_tests(${name} PROPERTIES LABELS ${folder} DISCOVERY_TIMEOUT 60)
endfunction()

gyropanel_test_program(core_tests core gyropanel_core)
gyropanel_test_program(cli_tests cli gyropanel_cli)
if(GYROPANEL_BUILD_APP)
  gyropanel_test_program(gauges_tests gauges gyropanel_gauges)
  gyropanel_test_program(views_tests views gyropanel_views)
  gyropanel_test_program(app_tests app gyropanel_app)
  # A real XDND drag and drop on the window, under its own Xvfb (tests/live/drop_test.sh);
  # skipped where Xvfb, xdotool or python3-xlib is missing.
  foreach(case "ACsvOpens|${CMAKE_SOURCE_DIR}/flights/flight2.csv|gyropanel - flight2.csv"
               "APictureChangesNothing|${CMAKE_SOURCE_DIR}/docs/images/compass.png|gyropanel - flight1.csv (built-in)")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 file)
    list(GET parts 2 title)
    add_test(NAME LiveDrop.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live/drop_test.sh $<TARGET_FILE:gyropanel> ${file} ${title})
    set_tests_properties(LiveDrop.${name} PROPERTIES LABELS live SKIP_RETURN_CODE 77 TIMEOUT 90)
  endforeach()
endif()

if(GYROPANEL_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

add_executable(gyropanel main.cpp)
target_link_libraries(gyropanel PRIVATE gyropanel_cli)
if(GYROPANEL_BUILD_APP)
  target_link_libraries(gyropanel PRIVATE gyropanel_window gyropanel_render)
  target_compile_definitions(gyropanel PRIVATE GYROPANEL_HAVE_APP=1)
endif()
install(TARGETS gyropanel RUNTIME DESTINATION bin)
# build/gyropanel, where README.md says it is.
set_target_properties(gyropanel PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

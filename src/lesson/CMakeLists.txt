# lesson: lessons read from their TOML files, their answer keys computed from the instrument
# model, and answers graded. No SDL, no ImGui; toml++ in header-only mode, as the profile
# reader has it.
file(GLOB lesson_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gyropanel_lesson STATIC ${lesson_sources})
target_link_libraries(gyropanel_lesson PUBLIC gyropanel_model)
target_include_directories(gyropanel_lesson PRIVATE ${TOMLPP_INCLUDE_DIRS})
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/lesson_reader.cpp PROPERTIES
  COMPILE_DEFINITIONS "TOML_HEADER_ONLY=1" SKIP_UNITY_BUILD_INCLUSION ON)

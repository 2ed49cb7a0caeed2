# cli: the command line and the headless commands. CLI11 is private to this folder, and
# included by parser.cpp alone (it costs seconds per file to compile).
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gyropanel_cli STATIC ${cli_sources})
target_link_libraries(gyropanel_cli PUBLIC gyropanel_model gyropanel_interop gyropanel_lesson PRIVATE gyropanel_document CLI11::CLI11)
target_compile_definitions(gyropanel_cli PRIVATE GYROPANEL_VERSION="${PROJECT_VERSION}")

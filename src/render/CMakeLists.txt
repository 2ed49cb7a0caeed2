# render: the panel and the views painted offscreen through SDL's software renderer into PNG
# (and the face cache the window shares). No window.
find_path(STB_IMAGE_WRITE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gyropanel_render STATIC ${render_sources} ${GYROPANEL_SDLRENDERER_BACKEND})
target_include_directories(gyropanel_render PUBLIC ${IMGUI_BACKENDS_INCLUDE} PRIVATE ${STB_IMAGE_WRITE_DIR})
target_link_libraries(gyropanel_render PUBLIC gyropanel_gauges gyropanel_views gyropanel_session gyropanel_cli gyropanel_lesson
                                              PkgConfig::SDL2 PkgConfig::IMGUI)
target_compile_definitions(gyropanel_render PRIVATE GYROPANEL_DEJAVU_DIR="/usr/share/fonts/truetype/dejavu")

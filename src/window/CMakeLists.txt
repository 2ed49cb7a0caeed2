# window: the SDL window, the ImGui frame, menus, dialogs and events; the cockpit's state in
# named parts. The only layer that opens a window.
file(GLOB window_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gyropanel_window STATIC ${window_sources} ${GYROPANEL_SDL2_BACKEND})
target_link_libraries(gyropanel_window PUBLIC gyropanel_render gyropanel_session gyropanel_document
                                              PkgConfig::SDL2 PkgConfig::IMGUI)

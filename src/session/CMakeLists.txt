# session: the headless state of a running cockpit: the flight, the replay clock, background
# simulation and convergence jobs, the editor session, settings. No SDL, ImGui or Eigen, so
# tests drive it directly.
file(GLOB session_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gyropanel_session STATIC ${session_sources})
target_link_libraries(gyropanel_session PUBLIC gyropanel_lesson gyropanel_document gyropanel_model Threads::Threads)

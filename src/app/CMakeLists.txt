# The cockpit window and the headless render command, over SDL2's renderer and Dear ImGui.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET GLOBAL sdl2)
pkg_check_modules(IMGUI_VARS REQUIRED imgui)  # the variables; the target comes from src/gauges
find_path(STB_IMAGE_WRITE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_path(IMGUI_BACKENDS_INCLUDE imgui_impl_sdlrenderer.h PATHS /usr/include/imgui/backends REQUIRED)

# Debian's libimgui.a carries the SDL2 platform backend but not the SDL_Renderer one; compile
# whichever is missing from the system's copy of the examples (never vendored here).
set(IMGUI_BACKEND_SOURCES_DIR /usr/share/doc/libimgui-dev/examples/backends)
include(CheckCXXSourceCompiles)
include(CMakePushCheckState)
set(backend_sources "")
cmake_push_check_state(RESET)
set(CMAKE_REQUIRED_INCLUDES ${IMGUI_VARS_INCLUDE_DIRS} ${SDL2_INCLUDE_DIRS} ${IMGUI_BACKENDS_INCLUDE})
set(CMAKE_REQUIRED_LIBRARIES ${IMGUI_VARS_LINK_LIBRARIES} ${SDL2_LINK_LIBRARIES})
check_cxx_source_compiles("#include <imgui_impl_sdl.h>
int main() { return ImGui_ImplSDL2_InitForSDLRenderer(nullptr) ? 0 : 1; }" GYROPANEL_IMGUI_HAS_SDL2_BACKEND)
check_cxx_source_compiles("#include <imgui_impl_sdlrenderer.h>
int main() { return ImGui_ImplSDLRenderer_Init(nullptr) ? 0 : 1; }" GYROPANEL_IMGUI_HAS_SDLRENDERER_BACKEND)
cmake_pop_check_state()
foreach(pair "SDL2_BACKEND;imgui_impl_sdl.cpp" "SDLRENDERER_BACKEND;imgui_impl_sdlrenderer.cpp")
  list(GET pair 0 what)
  list(GET pair 1 file)
  if(NOT GYROPANEL_IMGUI_HAS_${what})
    if(NOT EXISTS ${IMGUI_BACKEND_SOURCES_DIR}/${file})
      message(FATAL_ERROR "libimgui lacks ${file} and ${IMGUI_BACKEND_SOURCES_DIR}/${file} is missing (install libimgui-dev)")
    endif()
    list(APPEND backend_sources ${IMGUI_BACKEND_SOURCES_DIR}/${file})
  endif()
endforeach()
if(backend_sources)
  set_source_files_properties(${backend_sources} PROPERTIES COMPILE_OPTIONS "-w")
endif()

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gyropanel_app STATIC ${app_sources} ${backend_sources})
target_include_directories(gyropanel_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${IMGUI_BACKENDS_INCLUDE}
                                         PRIVATE ${STB_IMAGE_WRITE_DIR})
target_link_libraries(gyropanel_app PUBLIC gyropanel_gauges gyropanel_views gyropanel_cli PkgConfig::SDL2 PkgConfig::IMGUI)
target_compile_definitions(gyropanel_app PRIVATE
  GYROPANEL_DEJAVU_DIR="/usr/share/fonts/truetype/dejavu"
  GYROPANEL_VERSION="${PROJECT_VERSION}")

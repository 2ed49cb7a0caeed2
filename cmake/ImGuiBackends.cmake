# SDL2 and Dear ImGui for the layers that draw (gauges, views, render, window), as project
# targets PkgConfig::SDL2 and PkgConfig::IMGUI.
#
# Debian's libimgui.a carries the SDL2 platform backend but not the SDL_Renderer one; whichever
# is missing is compiled from the system's copy of the examples (never vendored here):
#   GYROPANEL_SDLRENDERER_BACKEND  the SDL_Renderer backend's source, or empty (render uses it)
#   GYROPANEL_SDL2_BACKEND         the SDL2 platform backend's source, or empty (window uses it)
#   IMGUI_BACKENDS_INCLUDE         where the backends' headers are
find_package(PkgConfig REQUIRED)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET GLOBAL sdl2)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui)
find_path(IMGUI_BACKENDS_INCLUDE imgui_impl_sdlrenderer.h PATHS /usr/include/imgui/backends REQUIRED)

set(IMGUI_BACKEND_SOURCES_DIR /usr/share/doc/libimgui-dev/examples/backends)
include(CheckCXXSourceCompiles)
include(CMakePushCheckState)
cmake_push_check_state(RESET)
set(CMAKE_REQUIRED_INCLUDES ${IMGUI_INCLUDE_DIRS} ${SDL2_INCLUDE_DIRS} ${IMGUI_BACKENDS_INCLUDE})
set(CMAKE_REQUIRED_LIBRARIES ${IMGUI_LINK_LIBRARIES} ${SDL2_LINK_LIBRARIES})
check_cxx_source_compiles("#include <imgui_impl_sdl.h>
int main() { return ImGui_ImplSDL2_InitForSDLRenderer(nullptr) ? 0 : 1; }" GYROPANEL_IMGUI_HAS_SDL2_BACKEND)
check_cxx_source_compiles("#include <imgui_impl_sdlrenderer.h>
int main() { return ImGui_ImplSDLRenderer_Init(nullptr) ? 0 : 1; }" GYROPANEL_IMGUI_HAS_SDLRENDERER_BACKEND)
cmake_pop_check_state()

foreach(pair "SDL2_BACKEND;imgui_impl_sdl.cpp;GYROPANEL_SDL2_BACKEND"
             "SDLRENDERER_BACKEND;imgui_impl_sdlrenderer.cpp;GYROPANEL_SDLRENDERER_BACKEND")
  list(GET pair 0 what)
  list(GET pair 1 file)
  list(GET pair 2 var)
  set(${var} "")
  if(NOT GYROPANEL_IMGUI_HAS_${what})
    if(NOT EXISTS ${IMGUI_BACKEND_SOURCES_DIR}/${file})
      message(FATAL_ERROR "libimgui lacks ${file} and ${IMGUI_BACKEND_SOURCES_DIR}/${file} is missing (install libimgui-dev)")
    endif()
    set(${var} ${IMGUI_BACKEND_SOURCES_DIR}/${file})
    set_source_files_properties(${${var}} PROPERTIES COMPILE_OPTIONS "-w" SKIP_UNITY_BUILD_INCLUSION ON
                                SKIP_PRECOMPILE_HEADERS ON)
  endif()
endforeach()

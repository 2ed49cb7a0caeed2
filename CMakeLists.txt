cmake_minimum_required(VERSION 3.25)
project(gyropanel VERSION 0.1.0 DESCRIPTION "Flight replay on animated aircraft instruments" LANGUAGES CXX)

option(GYROPANEL_BUILD_APP "Build the SDL2 / Dear ImGui cockpit and the render command" ON)
option(GYROPANEL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GYROPANEL_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(GYROPANEL_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GYROPANEL_BUILD_FUZZ "Build the libFuzzer target for the table reader (needs clang)" OFF)
# The Euler kernel is compiled twice (AVX2 and baseline) and picked at load time by an ifunc;
# ThreadSanitizer's runtime is not up yet when that resolver runs, so TSan builds turn it off.
option(GYROPANEL_MULTIVERSION "Compile the Euler kernel for AVX2 as well, chosen at load time" ON)

# The date of this version's release, for the AppStream metainfo and the manual page.
set(GYROPANEL_RELEASE_DATE 2026-12-21)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(GYROPANEL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
pkg_check_modules(EXPAT REQUIRED IMPORTED_TARGET expat)  # the GPX and KML track readers (src/interop)
find_package(CLI11 CONFIG QUIET)
if(NOT CLI11_FOUND)
  # Debian's libcli11-dev is header-only; its CMake config may be absent on old versions.
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()

# Bundled flights, aircraft profiles (trainer = default.toml, glider, fast-trainer) and the World
# Magnetic Model's coefficients, compiled in so
# the program works from any directory.
include(cmake/EmbedFiles.cmake)
gyropanel_embed_files(
  OUTPUT ${CMAKE_BINARY_DIR}/generated/embedded_files.cpp
  FILES flights/flight1.csv flights/flight2.csv flights/flight3.csv
        flights/standard-rate-360.csv flights/climb-3000m.csv
        assets/aircraft/default.toml assets/aircraft/glider.toml assets/aircraft/fast-trainer.toml
        assets/magnetic/WMM2025.COF)

# The drawing layers go into a loadable module (src/main), so every library is position
# independent.
# -fno-semantic-interposition lets that code call its own functions directly, as position-
# dependent code does (without it the cached panel frame took 40 % longer).
if(GYROPANEL_BUILD_APP)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

# The layers, lowest first; docs/architecture.md draws the arrows between them.
add_subdirectory(src/model)
add_subdirectory(src/document)
add_subdirectory(src/interop)
add_subdirectory(src/lesson)
add_subdirectory(src/session)
add_subdirectory(src/cli)
if(GYROPANEL_BUILD_APP)
  include(cmake/ImGuiBackends.cmake)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  add_subdirectory(src/gauges)
  add_subdirectory(src/views)
  add_subdirectory(src/render)
  add_subdirectory(src/window)
endif()
# Each library's files compiled in batches (cmake/UnityBatches.cmake, docs/build.md).
include(cmake/UnityBatches.cmake)
foreach(layer model document interop lesson session cli gauges views render window)
  if(TARGET gyropanel_${layer})
    gyropanel_library_batches(gyropanel_${layer})
  endif()
endforeach()
add_subdirectory(src/main)
include(cmake/GyropanelInstall.cmake)
include(cmake/GyropanelPackage.cmake)

if(GYROPANEL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GYROPANEL_BUILD_BENCH)
  add_subdirectory(bench)
endif()

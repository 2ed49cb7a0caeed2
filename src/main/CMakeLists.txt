# main: the one gyropanel program. It links the headless layers only; the window and the
# renderer are a module (gyropanel-gui.so) it loads with dlopen when the cockpit or `render`
# is asked for, so the headless commands start without SDL and the libraries behind it.
add_executable(gyropanel main.cpp)
target_link_libraries(gyropanel PRIVATE gyropanel_cli ${CMAKE_DL_LIBS})
# The C++ runtime linked in: the headless commands then start without resolving its symbols
# (about 1 ms of a 5 ms start). The module keeps the shared one; only plain requests (no
# exceptions, no ownership) cross between the two (gui_module_abi.hpp).
if(NOT GYROPANEL_SANITIZE)
  target_link_options(gyropanel PRIVATE -static-libstdc++ -static-libgcc)
endif()
target_compile_definitions(gyropanel PRIVATE GYROPANEL_VERSION="${PROJECT_VERSION}")
# The installed module's folder, relative to the installed program's (docs/packaging.md).
set(GYROPANEL_INSTALL_MODULEDIR ${CMAKE_INSTALL_LIBDIR}/gyropanel)
file(RELATIVE_PATH module_reldir /P/${CMAKE_INSTALL_BINDIR} /P/${GYROPANEL_INSTALL_MODULEDIR})
if(GYROPANEL_BUILD_APP)
  add_library(gyropanel_gui MODULE gui_module.cpp)
  target_link_libraries(gyropanel_gui PRIVATE gyropanel_window gyropanel_render)
  target_compile_definitions(gyropanel_gui PRIVATE GYROPANEL_VERSION="${PROJECT_VERSION}")
  # Only the three entry points are exported; the layers linked in stay private to the module.
  target_link_options(gyropanel_gui PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
  set_target_properties(gyropanel_gui PROPERTIES PREFIX "" OUTPUT_NAME gyropanel-gui
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)
  add_dependencies(gyropanel gyropanel_gui)
  target_compile_definitions(gyropanel PRIVATE GYROPANEL_HAVE_APP=1 GYROPANEL_MODULE_RELDIR="${module_reldir}")
  install(TARGETS gyropanel_gui LIBRARY DESTINATION ${GYROPANEL_INSTALL_MODULEDIR})
endif()
install(TARGETS gyropanel RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# build/gyropanel, where README.md says it is.
set_target_properties(gyropanel PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

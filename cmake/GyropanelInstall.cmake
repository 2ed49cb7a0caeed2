# The install tree (docs/packaging.md): the program, its GUI module, the bundled data, the desktop
# entry, icons, AppStream metainfo, manual page, bash completion and the licence notes.
# Included from the top-level CMakeLists.txt after the targets exist.
set(GYROPANEL_APP_ID io.github.gyropanel.Gyropanel)
set(GYROPANEL_HOMEPAGE "https://github.com/gyropanel/gyropanel")
set(GYROPANEL_SCREENSHOT_URL "${GYROPANEL_HOMEPAGE}/raw/main/docs/images/panel-flight1-06m00.png")
set(pkg ${CMAKE_SOURCE_DIR}/packaging)
set(datadir ${CMAKE_INSTALL_DATADIR}/gyropanel)
set(docdir ${CMAKE_INSTALL_DATADIR}/doc/gyropanel)

# Directories 0755 whatever the umask (lintian: no group-writable directories).
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
    GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# The bundled data. Lessons name their flight as ../flights/X.csv, which this layout keeps.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/flights/ DESTINATION ${datadir}/flights FILES_MATCHING PATTERN "*.csv")
install(DIRECTORY ${CMAKE_SOURCE_DIR}/assets/aircraft/ DESTINATION ${datadir}/aircraft
        FILES_MATCHING PATTERN "*.toml")
install(DIRECTORY ${CMAKE_SOURCE_DIR}/lessons/ DESTINATION ${datadir}/lessons FILES_MATCHING PATTERN "*.toml")
# The magnetic model's coefficients and their source (compiled in too: model/magnetic_field.hpp).
install(DIRECTORY ${CMAKE_SOURCE_DIR}/assets/magnetic/ DESTINATION ${datadir}/magnetic)
# The build folder finds the same data beside build/gyropanel (model/data_paths.hpp).
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/gyropanel)
foreach(pair "flights|flights" "aircraft|assets/aircraft" "lessons|lessons" "magnetic|assets/magnetic")
  string(REPLACE "|" ";" parts "${pair}")
  list(GET parts 0 name)
  list(GET parts 1 source)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${source} ${CMAKE_BINARY_DIR}/share/gyropanel/${name} SYMBOLIC)
endforeach()

# Desktop integration.
install(FILES ${pkg}/${GYROPANEL_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${pkg}/${GYROPANEL_APP_ID}.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME ${GYROPANEL_APP_ID}.xml)
install(FILES ${pkg}/icons/${GYROPANEL_APP_ID}.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(size 16 32 48 64 128 256)
  install(FILES ${pkg}/icons/${size}x${size}/${GYROPANEL_APP_ID}.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
configure_file(${pkg}/${GYROPANEL_APP_ID}.metainfo.xml.in ${CMAKE_BINARY_DIR}/${GYROPANEL_APP_ID}.metainfo.xml @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/${GYROPANEL_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${pkg}/gyropanel.bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME gyropanel)

# The manual page, written from the program's own --help (packaging/make-manpage.py), gzipped
# as Debian wants it (man reads it so everywhere).
find_package(Python3 COMPONENTS Interpreter)
find_program(GZIP_EXECUTABLE gzip)
if(GYROPANEL_BUILD_APP AND Python3_FOUND AND GZIP_EXECUTABLE)
  set(man ${CMAKE_BINARY_DIR}/gyropanel.1)
  add_custom_command(
    OUTPUT ${man}.gz
    COMMAND ${Python3_EXECUTABLE} ${pkg}/make-manpage.py $<TARGET_FILE:gyropanel> ${man} ${PROJECT_VERSION}
            ${GYROPANEL_RELEASE_DATE}
    COMMAND ${GZIP_EXECUTABLE} -9nf ${man}
    DEPENDS gyropanel ${pkg}/make-manpage.py
    COMMENT "Writing the manual page gyropanel.1 from gyropanel --help")
  add_custom_target(gyropanel_manpage ALL DEPENDS ${man}.gz)
  install(FILES ${man}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

# The licence and the data's origins; the changelog gzipped, as Debian wants it.
install(FILES ${pkg}/copyright DESTINATION ${docdir})
if(GZIP_EXECUTABLE)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/changelog.gz
                     COMMAND ${GZIP_EXECUTABLE} -9nc ${pkg}/changelog > ${CMAKE_BINARY_DIR}/changelog.gz
                     DEPENDS ${pkg}/changelog)
  add_custom_target(gyropanel_changelog ALL DEPENDS ${CMAKE_BINARY_DIR}/changelog.gz)
  install(FILES ${CMAKE_BINARY_DIR}/changelog.gz DESTINATION ${docdir})
endif()

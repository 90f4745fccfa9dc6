# Installation layout and CPack: mensura_<version>_amd64.deb and a .tar.gz, with the desktop
# entry, AppStream metainfo, icons, man pages and Debian documentation files.

set(MENSURA_APP_ID org.mensura.Mensura)
set(MENSURA_DATE 2026-12-13)
set(gen "${CMAKE_CURRENT_BINARY_DIR}")

# Where the project is published. Empty (the default): the package and the AppStream data name
# no homepage and show no screenshot, rather than a placeholder address.
set(MENSURA_HOMEPAGE_URL "" CACHE STRING "The project's public homepage (https), or empty")
set(MENSURA_SCREENSHOT_URL "" CACHE STRING
    "Public https URL of docs/images/designer.png for AppStream <screenshots>, or empty")

# Desktop integration: the entry, AppStream metainfo, the MIME types of designs and models.
install(FILES ${MENSURA_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
set(MENSURA_METAINFO_IN "${CMAKE_CURRENT_SOURCE_DIR}/${MENSURA_APP_ID}.metainfo.xml")
set(MENSURA_METAINFO_OUT "${gen}/${MENSURA_APP_ID}.metainfo.xml")
include(Metainfo.cmake)
install(FILES "${gen}/${MENSURA_APP_ID}.metainfo.xml" DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${MENSURA_APP_ID}.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME ${MENSURA_APP_ID}.xml)

# Icons: the SVG is the source; PNG sizes are rendered from it at build time.
find_program(RSVG_CONVERT rsvg-convert REQUIRED)
install(FILES icons/mensura.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
        RENAME ${MENSURA_APP_ID}.svg)
set(icon_pngs)
foreach(size 16 32 48 64 128 256)
  set(png "${gen}/icons/${size}/${MENSURA_APP_ID}.png")
  add_custom_command(OUTPUT "${png}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${gen}/icons/${size}"
    COMMAND ${RSVG_CONVERT} -w ${size} -h ${size} -o "${png}" "${CMAKE_CURRENT_SOURCE_DIR}/icons/mensura.svg"
    DEPENDS icons/mensura.svg VERBATIM)
  list(APPEND icon_pngs "${png}")
  install(FILES "${png}" DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()

# Man pages, gzipped as Debian policy asks. mensura-cli's page is made from its --help texts.
configure_file(man/mensura.1.in "${gen}/man/mensura.1" @ONLY)
add_custom_command(OUTPUT "${gen}/man/mensura-cli.1"
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/man/mensura-cli-manpage.sh" $<TARGET_FILE:mensura-cli>
          ${PROJECT_VERSION} ${MENSURA_DATE} "${gen}/man/mensura-cli.1"
  DEPENDS mensura-cli man/mensura-cli-manpage.sh cli-help.sh VERBATIM)
set(man_gz)
foreach(page mensura mensura-cli)
  add_custom_command(OUTPUT "${gen}/man/${page}.1.gz"
    COMMAND gzip -9nc "${gen}/man/${page}.1" > "${gen}/man/${page}.1.gz"
    DEPENDS "${gen}/man/${page}.1")
  list(APPEND man_gz "${gen}/man/${page}.1.gz")
endforeach()
install(FILES ${man_gz} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# Bash completion of mensura-cli, made from its --help texts like its man page.
add_custom_command(OUTPUT "${gen}/completion/mensura-cli"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${gen}/completion"
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/mensura-cli-completion.sh" $<TARGET_FILE:mensura-cli>
          "${gen}/completion/mensura-cli"
  DEPENDS mensura-cli mensura-cli-completion.sh cli-help.sh VERBATIM)
install(FILES "${gen}/completion/mensura-cli"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)

# Debian documentation files: copyright and a gzipped changelog.
configure_file(changelog.in "${gen}/changelog" @ONLY)
add_custom_command(OUTPUT "${gen}/changelog.gz"
  COMMAND gzip -9nc "${gen}/changelog" > "${gen}/changelog.gz" DEPENDS "${gen}/changelog")
# Debian wants them in /usr/share/doc/<package> (CMAKE_INSTALL_DOCDIR would say "Mensura").
install(FILES copyright "${gen}/changelog.gz" DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/mensura)

add_custom_target(mensura_packaging_files ALL DEPENDS ${icon_pngs} ${man_gz} "${gen}/changelog.gz"
                  "${gen}/completion/mensura-cli")

# CPack.
set(CPACK_PACKAGE_NAME mensura)
set(CPACK_PACKAGE_VENDOR "The Mensura developers")
set(CPACK_PACKAGE_CONTACT "The Mensura developers <mensura@example.org>")
if(MENSURA_HOMEPAGE_URL)
  set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${MENSURA_HOMEPAGE_URL}")
endif()
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "realistic 3D human bodies from anthropometric measurements")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_GENERATOR DEB TGZ)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_FILE_NAME mensura_${PROJECT_VERSION}_amd64)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON) # Depends derived from the linked libraries
# The extended description only: CPack puts the summary above it, indents each line by one
# space and turns the empty line into " ." (a leading space here would make lines verbatim).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
"Mensura turns anthropometric measurements (stature, chest, waist, hip, limb
lengths, girths) into a realistic 3D human body that has exactly those
measurements, following Wuhrer and Shu's method: a statistical shape model
learnt from registered bodies, refined by optimisation.

The package contains the Qt designer (mensura), with measurement sliders,
colour maps and error overlays, and the command-line tool (mensura-cli) for
batch prediction, training and evaluation. A default population is built in.")
include(CPack)

# The files the package installs for the desktop and the shell, checked by their own tools.
find_program(MENSURA_DESKTOP_VALIDATE desktop-file-validate)
find_program(MENSURA_APPSTREAMCLI appstreamcli)
find_program(MENSURA_UPDATE_MIME update-mime-database)
if(MENSURA_DESKTOP_VALIDATE AND MENSURA_APPSTREAMCLI AND MENSURA_UPDATE_MIME)
  add_test(NAME DesktopFilesTest
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/desktop-files-test.sh" "${PROJECT_SOURCE_DIR}")
else()
  message(STATUS "desktop-file-utils, appstream or shared-mime-info missing: no DesktopFilesTest")
endif()
add_test(NAME BashCompletionTest
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/completion-test.sh"
                 "${PROJECT_BINARY_DIR}/packaging/completion/mensura-cli" $<TARGET_FILE:mensura-cli>)

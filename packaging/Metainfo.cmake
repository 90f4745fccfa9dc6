# Writes the AppStream metainfo from its template. Included by packaging/CMakeLists.txt, and run
# alone by the metainfo test (cmake -P) with other URLs.
#   in:  MENSURA_METAINFO_IN, MENSURA_METAINFO_OUT, PROJECT_VERSION,
#        MENSURA_HOMEPAGE_URL (empty: no <url>), MENSURA_SCREENSHOT_URL (empty: no <screenshots>)
# A store shows the screenshot from the web (AppStream wants an http(s) URL); a placeholder
# address would show a broken image, so none is written until the project has a public one.
set(MENSURA_METAINFO_URL "")
if(MENSURA_HOMEPAGE_URL)
  set(MENSURA_METAINFO_URL "\n  <url type=\"homepage\">${MENSURA_HOMEPAGE_URL}</url>")
endif()
set(MENSURA_METAINFO_SCREENSHOTS "")
if(MENSURA_SCREENSHOT_URL)
  string(CONCAT MENSURA_METAINFO_SCREENSHOTS
    "\n  <screenshots>\n    <screenshot type=\"default\">\n"
    "      <caption>Measurement sliders, the predicted body coloured by its distance to the mean "
    "body, and the error table</caption>\n"
    "      <image>${MENSURA_SCREENSHOT_URL}</image>\n    </screenshot>\n  </screenshots>")
endif()
configure_file("${MENSURA_METAINFO_IN}" "${MENSURA_METAINFO_OUT}" @ONLY)

wearlab_add_test_suite(view_tests
  SOURCES
    base64_test.cc
    trace_table_test.cc
    csv_table_test.cc
    viewer_scene_test.cc
    viewer_page_test.cc
    report_page_test.cc
  LIBS wearlab_view)

# the pages in a real browser (browser_test.mjs): headless chromium through the DevTools
# protocol; skipped (exit 77) without chromium, and without the viewer
if(WEARLAB_HAVE_VIEWER)
  find_program(WEARLAB_NODE node)
  find_program(WEARLAB_CHROMIUM NAMES chromium chromium-browser)
  if(NOT WEARLAB_CHROMIUM)
    set(WEARLAB_CHROMIUM /usr/bin/chromium)
  endif()
  add_test(NAME ViewerInBrowser.TrialAndReportPagesWork
    COMMAND ${WEARLAB_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs
      --wearlab $<TARGET_FILE:wearlab> --chromium ${WEARLAB_CHROMIUM}
      --tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/browser)
else()
  add_test(NAME ViewerInBrowser.TrialAndReportPagesWork
    COMMAND sh -c "echo 'SKIP: the viewer is off in this build (WEARLAB_VIEWER; needs npm)'; exit 77")
endif()
set_tests_properties(ViewerInBrowser.TrialAndReportPagesWork PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180
  ENVIRONMENT "WEARLAB_TEST=1")

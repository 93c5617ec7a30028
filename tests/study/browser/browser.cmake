# The rating page in a real browser: Debian chromium + npm playwright-core (installed into the
# build tree by the script), skipped (exit 77) with a message when either is missing.
add_test(NAME study.browser.TwoParticipantsSixClips
  COMMAND ${CMAKE_CURRENT_LIST_DIR}/run_browser_test.sh $<TARGET_FILE:iamatree>
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-tmp/study-browser)
set_tests_properties(study.browser.TwoParticipantsSixClips PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 300)

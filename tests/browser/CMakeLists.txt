# The browser test (issue 3): a real `triflock run`, its report.html opened in Debian's headless
# chromium by playwright-core. Skipped (exit 77) when /usr/bin/chromium is missing.
find_program(TRIFLOCK_NODE node)
if(NOT TRIFLOCK_NODE)
  message(STATUS "browser test: node not found, not registered")
  return()
endif()

# playwright-core from package-lock.json; npm ci runs when the lock changes
set(_browser_dir "${CMAKE_CURRENT_SOURCE_DIR}")
set(_browser_stamp "${_browser_dir}/node_modules/.package-lock.json")
find_program(TRIFLOCK_NPM npm)
if(TRIFLOCK_NPM)
  add_custom_command(
    OUTPUT "${_browser_stamp}"
    COMMAND "${TRIFLOCK_NPM}" ci --no-audit --no-fund
    COMMAND "${CMAKE_COMMAND}" -E touch "${_browser_stamp}"
    WORKING_DIRECTORY "${_browser_dir}"
    DEPENDS "${_browser_dir}/package.json" "${_browser_dir}/package-lock.json"
    COMMENT "Installing the browser test's npm packages (npm ci in tests/browser/)"
    VERBATIM)
  add_custom_target(triflock_browser_test_packages ALL DEPENDS "${_browser_stamp}")
endif()

add_test(NAME browser.report
  COMMAND "${TRIFLOCK_NODE}" "${_browser_dir}/report.test.mjs"
    --triflock "$<TARGET_FILE:triflock>"
    --scenario "${_browser_dir}/scenario.yaml"
    --work "${CMAKE_CURRENT_BINARY_DIR}/report")
add_test(NAME browser.report_large
  COMMAND "${TRIFLOCK_NODE}" "${_browser_dir}/report.test.mjs" --large
    --triflock "$<TARGET_FILE:triflock>"
    --scenario "${_browser_dir}/large.yaml"
    --work "${CMAKE_CURRENT_BINARY_DIR}/report_large")
set_tests_properties(browser.report browser.report_large PROPERTIES
  SKIP_RETURN_CODE 77
  TIMEOUT 300
  LABELS browser
  RESOURCE_LOCK chromium)

# compare.html (docs/compare.md): `triflock compare` over two tiny worlds, the page in chromium
add_test(NAME browser.compare
  COMMAND "${TRIFLOCK_NODE}" "${_browser_dir}/compare.test.mjs"
    --triflock "$<TARGET_FILE:triflock>"
    --work "${CMAKE_CURRENT_BINARY_DIR}/compare")
set_tests_properties(browser.compare PROPERTIES
  SKIP_RETURN_CODE 77
  TIMEOUT 300
  LABELS browser
  RESOURCE_LOCK chromium)

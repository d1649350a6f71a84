# The station in a real browser: sim_core, tire_service and the station started (ProcessSet),
# Debian's chromium headless driven by puppeteer-core (pinned in package-lock.json, installed by
# install.sh, which scripts/setup-debian.sh calls). Skipped with a message when node, chromium
# or the npm packages are missing. Screenshots: <build>/tests/station/browser/artefacts/.
add_test(NAME station.browser.npm_packages_installed COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install.sh)
set_tests_properties(station.browser.npm_packages_installed PROPERTIES FIXTURES_SETUP station_js LABELS station)
deckhand_add_test(station_browser_test
  SOURCES station_browser_test.cpp
  DEPS deckhand::launch
  LABELS station
  TIMEOUT 450
  SERIAL
)
target_include_directories(station_browser_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim_core/node)
target_compile_definitions(station_browser_test PRIVATE
  DECKHAND_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  STATION_JS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  STATION_ARTEFACTS_DIR="${CMAKE_CURRENT_BINARY_DIR}/artefacts"
  DECKHAND_CLI="$<TARGET_FILE:deckhand>")
add_dependencies(station_browser_test station sim_core tire_service deckhand)

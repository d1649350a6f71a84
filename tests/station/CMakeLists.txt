# The station: its pure bridge (JSON, command validation, arbiter, scoring) and, with the
# processes running, a real browser (browser/).
deckhand_add_test(station_bridge_test
  SOURCES bridge_test.cpp command_rate_test.cpp
  DEPS deckhand::station_bridge
  LABELS station
)
deckhand_add_test(station_web_server_test
  SOURCES web_server_test.cpp
  DEPS deckhand::station_server
  LABELS station
)
# The station node with the real processes (RsdCommand ownership).
add_subdirectory(node)
# The real-browser test (chromium + puppeteer-core; skipped with a message without them). A
# clean-clone CI run once failed it (a display thread catching up on missed ticks drew 114
# frames/s; a 3 s wait too short at load 10+): fixed, every wait is on a condition with 60 s.
# -DDECKHAND_BROWSER_TEST=OFF leaves it out.
option(DECKHAND_BROWSER_TEST "Station real-browser test (chromium + puppeteer-core) in the suite" ON)
if(DECKHAND_BROWSER_TEST)
  add_subdirectory(browser)
endif()

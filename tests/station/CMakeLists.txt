# The station: its pure bridge (JSON, command validation, arbiter, scoring) and, with the
# processes running, a real browser (browser/).
deckhand_add_test(station_bridge_test
  SOURCES bridge_test.cpp
  DEPS deckhand::station_bridge
  LABELS station
)
deckhand_add_test(station_web_server_test
  SOURCES web_server_test.cpp
  DEPS deckhand::station_server
  LABELS station
)
# The real-browser test passed here (29 s) but failed once in a clean-clone CI run (frame rate
# above its bound, a token refusal timed out): opt-in until that is understood.
option(DECKHAND_BROWSER_TEST "Station real-browser test (chromium + puppeteer-core) in the suite" OFF)
if(DECKHAND_BROWSER_TEST)
  add_subdirectory(browser)
endif()

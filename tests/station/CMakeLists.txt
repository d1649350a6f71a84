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
add_subdirectory(browser)

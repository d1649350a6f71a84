# The station node with the real processes: exclusive ownership of RsdCommand (the station
# replaces the controller while it holds control). DDS domains 87, 88 (of the station's 80..99).
find_package(Boost 1.74 REQUIRED)
deckhand_add_test(station_ownership_test
  SOURCES ownership_system_test.cpp
  DEPS deckhand::launch deckhand::dds deckhand::record Boost::boost nlohmann_json::nlohmann_json
  LABELS station dds system
  TIMEOUT 300
  SERIAL
)
target_compile_definitions(station_ownership_test PRIVATE
  DECKHAND_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  DECKHAND_CLI="$<TARGET_FILE:deckhand>"
  RSD_INJECTOR_EXE="$<TARGET_FILE:rsd_injector>")
add_dependencies(station_ownership_test station sim_core tire_service rsd_injector deckhand)

# Interoperability with other DDS implementations (interop/). The test starts the real
# processes (tire_service, sim_core and the Cyclone listener) on its own domain (150);
# it skips, saying why, when Cyclone DDS was not found at configure time.
if(TARGET cyclone_vehicle_listener)
  set(listener "$<TARGET_FILE:cyclone_vehicle_listener>")
else()
  set(listener "")
endif()
deckhand_add_test(cyclone_interop_test
  SOURCES cyclone_listener_test.cpp
  DEPS deckhand::child_process deckhand::dds deckhand::sim_io deckhand::numeric
  LABELS dds
  TIMEOUT 180
)
target_compile_definitions(cyclone_interop_test PRIVATE
  DECKHAND_CYCLONE_LISTENER="${listener}"
  DECKHAND_SIM_CORE="$<TARGET_FILE:sim_core>"
  DECKHAND_TIRE_SERVICE="$<TARGET_FILE:tire_service>"
  DECKHAND_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(cyclone_interop_test sim_core tire_service)
if(TARGET cyclone_vehicle_listener)
  add_dependencies(cyclone_interop_test cyclone_vehicle_listener)
endif()

# DDS transport tests. Domain ids 100..149 are theirs (one per test, see dds_test_support.hpp);
# ownership_test.cpp uses 84..86 and 89 (of the station's 80..99: RsdCommand ownership is the station's).
deckhand_add_test(dds_slot_tests
  SOURCES sample_slot_test.cpp
  DEPS deckhand::dds
  LABELS dds
)
find_program(FAST_DISCOVERY_SERVER fast-discovery-server REQUIRED)  # fastdds-tools
deckhand_add_test(dds_tests
  SOURCES
    pubsub_test.cpp
    ownership_test.cpp
    profiles_test.cpp
    raw_payload_test.cpp
    shm_files_test.cpp
    discovery_server_test.cpp
  DEPS deckhand::dds
  LABELS dds
  TIMEOUT 120
)
target_compile_definitions(dds_tests PRIVATE
  DECKHAND_DDS_PROFILES_FILE="${DECKHAND_DDS_PROFILES_FILE}"
  FAST_DISCOVERY_SERVER="${FAST_DISCOVERY_SERVER}")
# Separate binary: deckhand::allocation_counter replaces its global operator new / delete.
deckhand_add_test(dds_alloc_tests
  SOURCES no_allocation_test.cpp
  DEPS deckhand::dds deckhand::allocation_counter
  LABELS dds
)

# deckhand mcap export: a recorded lockstep run -> measurement -> deckhand compare (real
# processes, domains 50..79).
deckhand_add_test(record_export_test
  SOURCES export_compare_test.cpp
  DEPS deckhand::record deckhand::launch nlohmann_json::nlohmann_json
  LABELS recorder dds system
  TIMEOUT 120
  SERIAL
)
target_compile_definitions(record_export_test PRIVATE DECKHAND_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  DECKHAND_CLI="$<TARGET_FILE:deckhand>")
add_dependencies(record_export_test sim_core tire_service deckhand)

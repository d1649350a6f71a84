# recorder: MCAP files (mcap/, no DDS), recording live DDS topics (record/), replay (replay/).
add_subdirectory(mcap)
add_subdirectory(record)
add_subdirectory(export)
add_subdirectory(replay)

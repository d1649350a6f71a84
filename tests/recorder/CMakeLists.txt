add_subdirectory(mcap)
add_subdirectory(js)
add_subdirectory(record)
add_subdirectory(export)

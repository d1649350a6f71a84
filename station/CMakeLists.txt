# station/: the operator-training web station (issue 12, station/README.md).
add_subdirectory(bridge)
add_subdirectory(server)
add_subdirectory(node)

find_package(Threads REQUIRED)
# deckhand::allocation_counter: test support, an OBJECT library replacing the global
# operator new / delete of the test executable that links it (allocation_counter.hpp).
add_library(deckhand_allocation_counter OBJECT src/allocation_counter.cpp)
add_library(deckhand::allocation_counter ALIAS deckhand_allocation_counter)
target_include_directories(deckhand_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(deckhand_allocation_counter PRIVATE ${DECKHAND_WARNINGS})

deckhand_add_test(allocation_counter_test
  SOURCES allocation_counter_test.cpp
  DEPS deckhand::allocation_counter Threads::Threads
  LABELS realtime
)

# deckhand::child_process: test support, a program started by a test into its ProcessSet.
deckhand_add_library(child_process
  SOURCES src/child_process.cpp
  PUBLIC_DEPS deckhand::launch
)

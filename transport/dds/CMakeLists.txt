# deckhand::dds: the DDS transport (Fast DDS 2.9): Participant from the shared QoS profiles
# file, typed Writer/Reader, the lock-free SampleSlot hand-over to and from a frame thread
# (PublishThread, ReaderThread), CallbackReaderThread, raw CDR payloads, SHM hygiene, the
# DDS Security files of secure profiles.
find_package(Threads REQUIRED)
deckhand_add_library(dds
  SOURCES
    src/participant.cpp
    src/profiles.cpp
    src/raw_payload.cpp
    src/reader.cpp
    src/reader_loop.cpp
    src/sanitizer_fastdds.cpp
    src/security.cpp
    src/shm_files.cpp
    src/thread_options.cpp
    src/wakeup.cpp
    src/writer.cpp
  PUBLIC_DEPS deckhand::idl fastrtps fastcdr Threads::Threads
)
# The profiles file every process loads unless $DECKHAND_DDS_PROFILES says otherwise.
set(DECKHAND_DDS_PROFILES_FILE ${CMAKE_CURRENT_SOURCE_DIR}/deckhand_profiles.xml
    CACHE INTERNAL "Deckhand DDS QoS profiles file")
target_compile_definitions(deckhand_dds PRIVATE
  DECKHAND_DDS_DEFAULT_PROFILES="${DECKHAND_DDS_PROFILES_FILE}")

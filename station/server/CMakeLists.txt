# station/server: HTTP + WebSocket server of the station (Boost.Beast, Boost.Asio; header-only
# from Debian's libboost-dev).
find_package(Boost 1.74 REQUIRED)
deckhand_add_library(station_server
  SOURCES src/web_server.cpp
  PUBLIC_DEPS Threads::Threads
  PRIVATE_DEPS Boost::boost deckhand::station_bridge
)

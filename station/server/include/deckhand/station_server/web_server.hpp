// WebServer: the station's HTTP + WebSocket server (Boost.Beast over Boost.Asio, one I/O
// thread owned by this object).
//   GET /, /index.html, /app.js, /style.css, ...   static files of the web root (no "..",
//                                  no directory listing; Content-Security-Policy 'self' only:
//                                  the page loads nothing from elsewhere)
//   GET /ws[?token=T]              WebSocket upgrade: one session per browser
// Sessions get an id (1, 2, ...). Text frames from a browser go to Handlers::on_message on the
// I/O thread (which must not block: no DDS write there). broadcast() and send() may be called
// from any thread; each session has an outgoing queue: when a browser falls behind, the
// oldest queued droppable frame (state at the display rate) is dropped (counted), so a slow
// browser never stalls the station or the other browsers; replies and scores are never
// dropped (a browser 256 messages behind is disconnected). A session is "authorized" when no token is required or it
// presented the token in its /ws URL.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace deckhand::station_server {

struct WebServerOptions {
  std::string address = "127.0.0.1";
  std::uint16_t port = 8080;          // 0: any free port (see port())
  std::string web_root;               // folder with index.html
  std::string token;                  // empty: every session is authorized
  std::size_t max_queue = 8;          // droppable frames queued per session before dropping the oldest
};

struct WebServerHandlers {
  std::function<void(std::uint64_t session, bool authorized)> on_open;
  std::function<void(std::uint64_t session, bool authorized, const std::string& text)> on_message;
  std::function<void(std::uint64_t session)> on_close;
};

struct WebServerStats {
  std::uint64_t sessions_open = 0;
  std::uint64_t sessions_total = 0;
  std::uint64_t frames_sent = 0;
  std::uint64_t frames_dropped = 0;
  std::uint64_t bytes_sent = 0;
  std::uint64_t http_requests = 0;
};

class WebServer {
 public:
  // Binds and listens (throws std::runtime_error naming the address and port when it cannot),
  // then serves on its own thread until destroyed.
  WebServer(const WebServerOptions& options, WebServerHandlers handlers);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  std::uint16_t port() const;
  // To every open session / to one (no-op when it is gone). Thread-safe.
  void broadcast(std::string text, bool droppable = false);
  void send(std::uint64_t session, std::string text);
  WebServerStats stats() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace deckhand::station_server

#include "deckhand/station_server/web_server.hpp"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "deckhand/station/access.hpp"

namespace deckhand::station_server {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

namespace {

std::string mime_type(const std::filesystem::path& p) {
  const std::string e = p.extension().string();
  if (e == ".html") return "text/html; charset=utf-8";
  if (e == ".js" || e == ".mjs") return "text/javascript; charset=utf-8";
  if (e == ".css") return "text/css; charset=utf-8";
  if (e == ".svg") return "image/svg+xml";
  if (e == ".json") return "application/json";
  if (e == ".png") return "image/png";
  return "application/octet-stream";
}

}  // namespace

class WsSession;

// Owned by the WebServer alone. Pending handlers and sessions hold a plain pointer: they run
// only on the I/O thread, which the WebServer joins before it lets go of the Impl; then the
// io_context (declared before everything that uses it, so destroyed after it) destroys the
// handlers that never ran, and with them the sessions. (A shared_ptr to the Impl in them was
// a cycle through the stopped io_context: LeakSanitizer saw every WebServer leak.)
struct WebServer::Impl {
  WebServerOptions o;
  WebServerHandlers h;
  asio::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  std::thread thread;
  std::map<std::uint64_t, std::shared_ptr<WsSession>> sessions;  // I/O thread only
  std::uint64_t next_id = 1;
  mutable std::mutex stats_m;
  WebServerStats st;

  void accept();
  void add_stat(std::uint64_t WebServerStats::*field, std::uint64_t n = 1) {
    std::lock_guard<std::mutex> lk(stats_m);
    st.*field += n;
  }
};

// One browser's WebSocket.
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket&& s, WebServer::Impl* server, std::uint64_t id, bool authorized)
      : ws_(std::move(s)), server_(server), id_(id), authorized_(authorized) {}

  void run(http::request<http::string_body> req) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(64 * 1024);
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->open_ = true;
      self->server_->sessions[self->id_] = self;
      self->server_->add_stat(&WebServerStats::sessions_total);
      self->server_->add_stat(&WebServerStats::sessions_open);
      if (self->server_->h.on_open) self->server_->h.on_open(self->id_, self->authorized_);
      self->read();
    });
  }

  // I/O thread.
  // Droppable frames (state) make way for newer ones when the browser falls behind; the
  // others (replies, scores) are always delivered, up to kMaxQueued (then the session closes).
  void queue(std::shared_ptr<const std::string> text, bool droppable) {
    if (!open_) return;
    if (droppable) {
      std::size_t n = 0;
      for (const auto& q : queue_) n += q.droppable ? 1 : 0;
      if (n >= server_->o.max_queue) {
        // The oldest droppable frame not being written (index 0 is in flight while writing_).
        for (auto it = queue_.begin() + (writing_ ? 1 : 0); it != queue_.end(); ++it) {
          if (it->droppable) {
            queue_.erase(it);
            server_->add_stat(&WebServerStats::frames_dropped);
            break;
          }
        }
      }
    }
    if (queue_.size() >= kMaxQueued) {
      shutdown();
      return;
    }
    queue_.push_back({std::move(text), droppable});
    if (!writing_) write_next();
  }

  void close() {
    if (!open_) return;
    open_ = false;
    server_->sessions.erase(id_);
    {
      std::lock_guard<std::mutex> lk(server_->stats_m);
      --server_->st.sessions_open;
    }
    if (server_->h.on_close) server_->h.on_close(id_);
  }

  void shutdown() {
    beast::error_code ec;
    beast::get_lowest_layer(ws_).socket().close(ec);
  }

 private:
  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) {
        self->close();
        return;
      }
      std::string text = beast::buffers_to_string(self->buffer_.data());
      self->buffer_.consume(self->buffer_.size());
      if (self->ws_.got_text() && self->server_->h.on_message) {
        self->server_->h.on_message(self->id_, self->authorized_, text);
      }
      self->read();
    });
  }

  void write_next() {
    if (queue_.empty() || !open_) {
      writing_ = false;
      return;
    }
    writing_ = true;
    ws_.text(true);
    ws_.async_write(asio::buffer(*queue_.front().text), [self = shared_from_this()](beast::error_code ec, std::size_t n) {
      if (ec) {
        self->writing_ = false;
        self->close();
        return;
      }
      self->server_->add_stat(&WebServerStats::frames_sent);
      self->server_->add_stat(&WebServerStats::bytes_sent, n);
      self->queue_.pop_front();
      self->write_next();
    });
  }

  websocket::stream<beast::tcp_stream> ws_;
  WebServer::Impl* server_;  // outlives every session (see WebServer::Impl)
  std::uint64_t id_;
  bool authorized_;
  bool open_ = false;
  bool writing_ = false;
  beast::flat_buffer buffer_;
  struct Queued {
    std::shared_ptr<const std::string> text;
    bool droppable;
  };
  static constexpr std::size_t kMaxQueued = 256;
  std::deque<Queued> queue_;
};

// One HTTP connection (keep-alive) until it upgrades to a WebSocket or ends.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& s, WebServer::Impl* server)
      : stream_(std::move(s)), server_(server) {}
  void run() { read(); }

 private:
  void read() {
    req_ = {};
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, req_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return;
      self->handle();
    });
  }

  void handle() {
    server_->add_stat(&WebServerStats::http_requests);
    const std::string target(req_.target());
    const std::string path = target.substr(0, target.find('?'));
    if (websocket::is_upgrade(req_)) {
      if (path != "/ws") return reply(http::status::not_found, "text/plain", "no WebSocket at " + path + "\n");
      const std::string& token = server_->o.token;
      const bool authorized = token.empty() || station::tokens_equal(station::query_value(target, "token"), token);
      stream_.expires_never();
      auto ws = std::make_shared<WsSession>(stream_.release_socket(), server_, server_->next_id++, authorized);
      ws->run(std::move(req_));
      return;
    }
    if (req_.method() != http::verb::get && req_.method() != http::verb::head) {
      return reply(http::status::method_not_allowed, "text/plain", "GET only\n");
    }
    std::string rel = path == "/" ? "/index.html" : path;
    if (rel.find("..") != std::string::npos || rel.find('\\') != std::string::npos || rel.find("//") != std::string::npos) {
      return reply(http::status::bad_request, "text/plain", "bad path\n");
    }
    const std::filesystem::path file = std::filesystem::path(server_->o.web_root) / rel.substr(1);
    std::error_code fe;
    if (!std::filesystem::is_regular_file(file, fe)) {
      return reply(http::status::not_found, "text/plain", "not found: " + rel + "\n");
    }
    http::file_body::value_type body;
    beast::error_code ec;
    body.open(file.string().c_str(), beast::file_mode::scan, ec);
    if (ec) return reply(http::status::internal_server_error, "text/plain", "cannot read " + rel + "\n");
    auto res = std::make_shared<http::response<http::file_body>>(
        std::piecewise_construct, std::make_tuple(std::move(body)), std::make_tuple(http::status::ok, req_.version()));
    res->set(http::field::content_type, mime_type(file));
    res->set(http::field::cache_control, "no-cache");
    res->set("Content-Security-Policy",
             "default-src 'self'; connect-src 'self' ws: wss:; img-src 'self' data:; style-src 'self'");
    res->keep_alive(req_.keep_alive());
    res->prepare_payload();
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code wec, std::size_t) {
      if (!wec && res->keep_alive()) self->read();
    });
  }

  void reply(http::status status, const std::string& type, std::string text) {
    auto res = std::make_shared<http::response<http::string_body>>(status, req_.version());
    res->set(http::field::content_type, type);
    res->keep_alive(req_.keep_alive());
    res->body() = std::move(text);
    res->prepare_payload();
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code ec, std::size_t) {
      if (!ec && res->keep_alive()) self->read();
    });
  }

  beast::tcp_stream stream_;
  WebServer::Impl* server_;  // outlives every session (see WebServer::Impl)
  beast::flat_buffer buffer_;
  http::request<http::string_body> req_;
};

void WebServer::Impl::accept() {
  acceptor.async_accept(asio::make_strand(ioc), [self = this](beast::error_code ec, tcp::socket s) {
    if (ec == asio::error::operation_aborted) return;
    if (!ec) std::make_shared<HttpSession>(std::move(s), self)->run();
    self->accept();
  });
}

WebServer::WebServer(const WebServerOptions& options, WebServerHandlers handlers) : impl_(std::make_shared<Impl>()) {
  impl_->o = options;
  impl_->h = std::move(handlers);
  beast::error_code ec;
  const auto addr = asio::ip::make_address(options.address, ec);
  if (ec) throw std::runtime_error("station: '" + options.address + "' is not an IP address");
  const tcp::endpoint ep(addr, options.port);
  impl_->acceptor.open(ep.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(ep, ec);
  if (!ec) impl_->acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    throw std::runtime_error("station: cannot listen on " + options.address + ":" + std::to_string(options.port) +
                             ": " + ec.message());
  }
  impl_->accept();
  impl_->thread = std::thread([impl = impl_.get()] { impl->ioc.run(); });
}

WebServer::~WebServer() {
  asio::post(impl_->ioc, [impl = impl_.get()] {
    beast::error_code ec;
    impl->acceptor.close(ec);
    auto sessions = impl->sessions;
    for (auto& [id, s] : sessions) s->shutdown();
    impl->ioc.stop();
  });
  if (impl_->thread.joinable()) impl_->thread.join();
}

std::uint16_t WebServer::port() const { return impl_->acceptor.local_endpoint().port(); }

void WebServer::broadcast(std::string text, bool droppable) {
  auto shared = std::make_shared<const std::string>(std::move(text));
  asio::post(impl_->ioc, [impl = impl_.get(), shared, droppable] {
    auto sessions = impl->sessions;  // a queue() may close and erase
    for (auto& [id, s] : sessions) s->queue(shared, droppable);
  });
}

void WebServer::send(std::uint64_t session, std::string text) {
  auto shared = std::make_shared<const std::string>(std::move(text));
  asio::post(impl_->ioc, [impl = impl_.get(), session, shared] {
    const auto it = impl->sessions.find(session);
    if (it != impl->sessions.end()) it->second->queue(shared, false);
  });
}

WebServerStats WebServer::stats() const {
  std::lock_guard<std::mutex> lk(impl_->stats_m);
  return impl_->st;
}

}  // namespace deckhand::station_server

// station/server: the static files it serves and refuses, over a real loopback socket
// (no DDS). The WebSocket side is exercised by the browser test.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "deckhand/station_server/web_server.hpp"

namespace deckhand::station_server {
namespace {

// One HTTP/1.0 request over a fresh connection; the whole response.
std::string http_get(std::uint16_t port, const std::string& target) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return "connect failed";
  }
  const std::string req = "GET " + target + " HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n";
  if (::send(fd, req.data(), req.size(), 0) != static_cast<ssize_t>(req.size())) {
    ::close(fd);
    return "send failed";
  }
  std::string out;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return out;
}

class WebServerFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() / ("station_web_" + std::to_string(::getpid()));
    std::filesystem::create_directories(root_ / "web");
    std::ofstream(root_ / "web" / "index.html") << "<!DOCTYPE html><title>t</title>";
    std::ofstream(root_ / "web" / "app.js") << "'use strict';";
    std::ofstream(root_ / "secret.txt") << "outside the web root";
    WebServerOptions o;
    o.port = 0;
    o.web_root = (root_ / "web").string();
    server_ = std::make_unique<WebServer>(o, WebServerHandlers{});
  }
  void TearDown() override {
    server_.reset();
    std::filesystem::remove_all(root_);
  }
  std::filesystem::path root_;
  std::unique_ptr<WebServer> server_;
};

TEST_F(WebServerFiles, ServesThePageWithItsTypeAndASelfOnlyPolicy) {
  const std::string r = http_get(server_->port(), "/");
  EXPECT_EQ(r.rfind("HTTP/1.0 200", 0), 0u) << r;
  EXPECT_NE(r.find("text/html"), std::string::npos);
  EXPECT_NE(r.find("Content-Security-Policy: default-src 'self'"), std::string::npos) << r;
  EXPECT_NE(r.find("<title>t</title>"), std::string::npos);
  const std::string js = http_get(server_->port(), "/app.js");
  EXPECT_NE(js.find("text/javascript"), std::string::npos) << js;
}

TEST_F(WebServerFiles, RefusesPathsOutsideTheWebRootAndMissingFiles) {
  EXPECT_EQ(http_get(server_->port(), "/../secret.txt").rfind("HTTP/1.0 400", 0), 0u);
  EXPECT_EQ(http_get(server_->port(), "/%2e%2e/secret.txt").find("outside the web root"), std::string::npos);
  EXPECT_EQ(http_get(server_->port(), "//etc/passwd").rfind("HTTP/1.0 400", 0), 0u);
  EXPECT_EQ(http_get(server_->port(), "/nothing.js").rfind("HTTP/1.0 404", 0), 0u);
  EXPECT_EQ(http_get(server_->port(), "/ws").rfind("HTTP/1.0 404", 0), 0u);  // not an upgrade: no file
}

TEST(WebServer, RefusesAnAddressThatIsNotAnIpAddress) {
  WebServerOptions o;
  o.address = "not-an-address";
  o.port = 0;
  EXPECT_THROW(WebServer(o, WebServerHandlers{}), std::runtime_error);
}

}  // namespace
}  // namespace deckhand::station_server

// The recorder's participant profile (deckhand_recorder_local, transport/dds/deckhand_profiles.xml):
// its UDP sockets get a 4 MiB receive buffer, because Fast DDS sends each same-host sample over
// both SHM and UDP and a UDP socket that overflows while the SHM path lags loses samples
// (recorder/README.md, "Where samples were lost"). Checked on the process's own sockets, not by
// reading the XML; a deckhand_local participant alongside shows the kernel default, so the
// check can tell the two apart.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "../support/recording_support.hpp"
#include "deckhand/record/dds_capture.hpp"

namespace deckhand::record {
namespace {

using testing::RecorderSystemTest;

// Receive buffer sizes (SO_RCVBUF, bytes) of this process's IPv4 UDP sockets that listen on
// an RTPS port of `domain` (7400 + 250 domain + 0..249: discovery and user-data unicast; the
// send socket has an ephemeral port and no receive buffer setting), by descriptor.
std::map<int, int> udp_receive_buffers(std::uint32_t domain) {
  const unsigned first = 7400u + 250u * domain;
  std::map<int, int> out;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) {
    const int fd = std::atoi(e.path().filename().c_str());
    int type = 0;
    socklen_t len = sizeof(type);
    if (getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &len) != 0 || type != SOCK_DGRAM) continue;
    sockaddr_storage addr{};
    socklen_t alen = sizeof(addr);
    if (getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &alen) != 0 || addr.ss_family != AF_INET) continue;
    const unsigned port = ntohs(reinterpret_cast<const sockaddr_in*>(&addr)->sin_port);
    if (port < first || port >= first + 250u) continue;
    int rcvbuf = 0;
    len = sizeof(rcvbuf);
    if (getsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, &len) == 0) out[fd] = rcvbuf;
  }
  return out;
}

// Sockets in `after` that are not in `before`.
std::vector<int> new_buffers(const std::map<int, int>& before, const std::map<int, int>& after) {
  std::vector<int> out;
  for (const auto& [fd, size] : after) {
    if (!before.count(fd)) out.push_back(size);
  }
  return out;
}

long sysctl_value(const char* path) {
  std::ifstream in(path);
  long v = 0;
  in >> v;
  return v;
}

TEST_F(RecorderSystemTest, RecorderParticipantsUdpSocketsGetAFourMiBReceiveBuffer) {
  // Linux caps a request at net.core.rmem_max and reports twice the value it keeps.
  const long granted = 2 * std::min(4194304L, sysctl_value("/proc/sys/net/core/rmem_max"));
  if (granted <= sysctl_value("/proc/sys/net/core/rmem_default")) {
    GTEST_SKIP() << "net.core.rmem_default is already at least 2 x min(4 MiB, rmem_max): nothing to tell apart";
  }

  const auto before = udp_receive_buffers(domain_);
  dds::ParticipantOptions local = named("plain_local");
  local.domain_id = domain_;
  dds::Participant plain(local);
  const auto with_plain = udp_receive_buffers(domain_);
  const std::vector<int> plain_sizes = new_buffers(before, with_plain);
  ASSERT_FALSE(plain_sizes.empty());
  for (int s : plain_sizes) EXPECT_LT(s, granted) << "a deckhand_local socket already has the large buffer";

  CaptureOptions o;
  o.participant.domain_id = domain_;
  SampleQueue queue;
  DdsCapture capture(o, queue);
  const std::vector<int> recorder_sizes = new_buffers(with_plain, udp_receive_buffers(domain_));
  ASSERT_FALSE(recorder_sizes.empty());
  // Every socket the recorder's participant listens on (discovery and user data) has it.
  for (int s : recorder_sizes) EXPECT_GE(s, granted);
}

}  // namespace
}  // namespace deckhand::record

#include "aibo/urbi/urbi_client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wearlab::aibo {
namespace {

// A bare loopback listener standing in for the robot: the test writes its bytes by hand.
class RawPeer {
 public:
  explicit RawPeer(int backlog = 4) {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;
    EXPECT_EQ(::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    EXPECT_EQ(::listen(listen_fd_, backlog), 0);
    socklen_t length = sizeof addr;
    ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &length);
    port_ = ntohs(addr.sin_port);
  }
  ~RawPeer() {
    close_peer();
    ::close(listen_fd_);
  }
  int port() const { return port_; }
  // accepts one connection, waiting at most 2 s
  bool accept_one() {
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, 2000) != 1) return false;
    peer_fd_ = ::accept(listen_fd_, nullptr, nullptr);
    return peer_fd_ >= 0;
  }
  void write(const std::string& text) {
    ASSERT_EQ(::send(peer_fd_, text.data(), text.size(), MSG_NOSIGNAL),
              static_cast<ssize_t>(text.size()));
  }
  // reads what the client sent, waiting at most 2 s for the first byte
  std::string read_some() {
    pollfd p{peer_fd_, POLLIN, 0};
    if (::poll(&p, 1, 2000) != 1) return {};
    char buf[4096];
    const ssize_t n = ::recv(peer_fd_, buf, sizeof buf, 0);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  }
  void close_peer() {
    if (peer_fd_ >= 0) ::close(peer_fd_);
    peer_fd_ = -1;
  }

 private:
  int listen_fd_ = -1;
  int peer_fd_ = -1;
  int port_ = 0;
};

// A reply tagged as asked is returned; system messages and other tags before it are skipped.
TEST(UrbiClient, AwaitReplySkipsOtherTagsAndSystemMessages) {
  RawPeer peer;
  UrbiClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", peer.port(), 2.0).ok());
  ASSERT_TRUE(peer.accept_one());
  ASSERT_TRUE(client.send("f1: [accelZ.val];\n", 1.0).ok());
  EXPECT_EQ(peer.read_some(), "f1: [accelZ.val];\n");
  peer.write("[00000000:notag] *** hello\n[00000004:old] 1.0\n[00000008:f1] [9.810000]\n");
  UrbiReply reply;
  const LinkResult r = client.await_reply("f1", reply, 1.0);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(reply.timestamp_ms, 8);
  EXPECT_EQ(reply.text, "[9.810000]");
  ASSERT_EQ(client.skipped().size(), 2u);
  EXPECT_EQ(client.skipped()[1], "[00000004:old] 1.0");
}

// A peer that never answers makes the wait end with a timeout, not a hang.
TEST(UrbiClient, SilentPeerTimesOut) {
  RawPeer peer;
  UrbiClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", peer.port(), 2.0).ok());
  ASSERT_TRUE(peer.accept_one());
  peer.write("[00000000:f1] 1.0");  // no end of line: never a complete reply
  UrbiReply reply;
  const LinkResult r = client.await_reply("f1", reply, 0.05);
  EXPECT_EQ(r.status, LinkStatus::kTimeout);
  EXPECT_NE(r.message.find("'f1'"), std::string::npos) << r.message;
}

// Replies that keep coming with the wrong tag do not stretch the deadline.
TEST(UrbiClient, DeadlineCoversAllSkippedLines) {
  RawPeer peer;
  UrbiClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", peer.port(), 2.0).ok());
  ASSERT_TRUE(peer.accept_one());
  std::string flood;
  for (int k = 0; k < 100; ++k) flood += "[00000001:other] 1.0\n";
  peer.write(flood);
  UrbiReply reply;
  EXPECT_EQ(client.await_reply("f1", reply, 0.05).status, LinkStatus::kTimeout);
}

// A listener whose accept queue is full never completes the handshake: connect times out.
TEST(UrbiClient, ConnectTimesOutWhenNoHandshake) {
  RawPeer peer(0);
  std::vector<UrbiClient> fillers(4);
  for (auto& filler : fillers) filler.connect("127.0.0.1", peer.port(), 0.05);
  UrbiClient client;
  const LinkResult r = client.connect("127.0.0.1", peer.port(), 0.05);
  EXPECT_EQ(r.status, LinkStatus::kTimeout) << r.message;
  EXPECT_FALSE(client.connected());
}

// A peer that closes the connection is reported as closed.
TEST(UrbiClient, PeerCloseIsReported) {
  RawPeer peer;
  UrbiClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", peer.port(), 2.0).ok());
  ASSERT_TRUE(peer.accept_one());
  peer.close_peer();
  UrbiReply reply;
  EXPECT_EQ(client.await_reply("f1", reply, 1.0).status, LinkStatus::kClosed);
}

// Nothing listening: the connection is refused at once.
TEST(UrbiClient, RefusedConnectionIsClosedStatus) {
  int port = 0;
  {
    RawPeer gone;  // a port that was free a moment ago and is closed again
    port = gone.port();
  }
  UrbiClient client;
  const LinkResult r = client.connect("127.0.0.1", port, 1.0);
  EXPECT_EQ(r.status, LinkStatus::kClosed);
  EXPECT_FALSE(client.connected());
}

// A malformed line ends the wait with an error naming the line.
TEST(UrbiClient, GarbageLineIsMalformed) {
  RawPeer peer;
  UrbiClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", peer.port(), 2.0).ok());
  ASSERT_TRUE(peer.accept_one());
  peer.write("#$%garbage\n");
  UrbiReply reply;
  const LinkResult r = client.await_reply("f1", reply, 1.0);
  EXPECT_EQ(r.status, LinkStatus::kMalformed);
  EXPECT_NE(r.message.find("\"#$%garbage\""), std::string::npos) << r.message;
}

// An error reply from the robot ends the wait with the robot's message.
TEST(UrbiClient, RobotErrorIsReported) {
  RawPeer peer;
  UrbiClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", peer.port(), 2.0).ok());
  ASSERT_TRUE(peer.accept_one());
  peer.write("[00000010:f1] !!! unknown device legXX1\n");
  UrbiReply reply;
  const LinkResult r = client.await_reply("f1", reply, 1.0);
  EXPECT_EQ(r.status, LinkStatus::kRobotError);
  EXPECT_NE(r.message.find("unknown device legXX1"), std::string::npos) << r.message;
}

// An error on a tag the wait is not for (a background script's, on the robot) is skipped and
// kept, not fatal: the wait goes on to its own reply.
TEST(UrbiClient, ErrorOnAnotherTagIsSkipped) {
  RawPeer peer;
  UrbiClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", peer.port(), 2.0).ok());
  ASSERT_TRUE(peer.accept_one());
  peer.write("[00000010:custom] !!! undefined variable ledSpin\n[00000011:f1] 4.5\n");
  UrbiReply reply;
  const LinkResult r = client.await_reply("f1", reply, 1.0);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(reply.text, "4.5");
  ASSERT_EQ(client.skipped().size(), 1u);
  EXPECT_EQ(client.skipped()[0], "[00000010:custom] !!! undefined variable ledSpin");
}

// A line longer than the URBI buffer is refused instead of growing without bound.
TEST(UrbiClient, OverlongLineIsMalformed) {
  RawPeer peer;
  UrbiClient client;
  ASSERT_TRUE(client.connect("127.0.0.1", peer.port(), 2.0).ok());
  ASSERT_TRUE(peer.accept_one());
  const std::string chunk(16384, 'x');
  std::string line;
  LinkResult r;
  for (std::size_t sent = 0; sent <= 2 * kMaxUrbiLineBytes; sent += chunk.size()) {
    peer.write(chunk);
    r = client.read_line(line, 0.02);
    if (r.status != LinkStatus::kTimeout) break;
  }
  EXPECT_EQ(r.status, LinkStatus::kMalformed) << r.message;
}

// Host names are refused (their lookup could block without a timeout); bad ports too.
TEST(UrbiClient, RefusesNamesAndBadPorts) {
  UrbiClient client;
  EXPECT_EQ(client.connect("aibo.example", kUrbiPort, 1.0).status, LinkStatus::kFailed);
  EXPECT_EQ(client.connect("127.0.0.1", 0, 1.0).status, LinkStatus::kFailed);
  EXPECT_EQ(client.connect("127.0.0.1", 70000, 1.0).status, LinkStatus::kFailed);
  EXPECT_TRUE(is_numeric_host("192.168.0.125"));
  EXPECT_TRUE(is_numeric_host("::1"));
  EXPECT_TRUE(is_numeric_host("localhost"));
  EXPECT_FALSE(is_numeric_host("aibo.example"));
  EXPECT_FALSE(is_numeric_host("192.168.0"));
}

// Operations on a client that is not connected fail as closed, without waiting.
TEST(UrbiClient, UnconnectedClientReportsClosed) {
  UrbiClient client;
  std::string line;
  EXPECT_EQ(client.send("motors off;\n", 1.0).status, LinkStatus::kClosed);
  EXPECT_EQ(client.read_line(line, 1.0).status, LinkStatus::kClosed);
}

}  // namespace
}  // namespace wearlab::aibo

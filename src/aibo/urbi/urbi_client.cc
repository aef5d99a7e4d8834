#include "aibo/urbi/urbi_client.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <utility>

namespace wearlab::aibo {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kMaxSkipped = 64;

Clock::time_point deadline_after(double timeout_s) {
  const double bounded_s = std::clamp(std::isfinite(timeout_s) ? timeout_s : 0.0, 0.0, 86400.0);
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(bounded_s));
}

// milliseconds left until `deadline`, rounded up, never negative
int remaining_ms(Clock::time_point deadline) {
  const auto left = deadline - Clock::now();
  if (left <= Clock::duration::zero()) return 0;
  return static_cast<int>(std::chrono::ceil<std::chrono::milliseconds>(left).count());
}

std::string errno_text(int err) {
  return std::strerror(err);
}

// waits for `events` on `fd` until `deadline`; returns the revents, 0 on timeout, -1 on error
int wait_for(int fd, short events, Clock::time_point deadline) {
  while (true) {
    pollfd p{fd, events, 0};
    const int n = ::poll(&p, 1, remaining_ms(deadline));
    if (n > 0) return p.revents;
    if (n == 0) return 0;
    if (errno != EINTR) return -1;
    if (Clock::now() >= deadline) return 0;
  }
}

}  // namespace

std::string_view link_status_name(LinkStatus status) {
  switch (status) {
    case LinkStatus::kOk:
      return "ok";
    case LinkStatus::kTimeout:
      return "timeout";
    case LinkStatus::kClosed:
      return "closed";
    case LinkStatus::kMalformed:
      return "malformed";
    case LinkStatus::kRobotError:
      return "robot-error";
    case LinkStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

bool is_numeric_host(const std::string& host) {
  in6_addr address{};
  return host == "localhost" || ::inet_pton(AF_INET, host.c_str(), &address) == 1 ||
         ::inet_pton(AF_INET6, host.c_str(), &address) == 1;
}

UrbiClient::~UrbiClient() {
  close();
}

UrbiClient::UrbiClient(UrbiClient&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      buffer_(std::move(other.buffer_)),
      skipped_(std::move(other.skipped_)) {}

UrbiClient& UrbiClient::operator=(UrbiClient&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = std::exchange(other.fd_, -1);
    buffer_ = std::move(other.buffer_);
    skipped_ = std::move(other.skipped_);
  }
  return *this;
}

void UrbiClient::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  buffer_.clear();
}

LinkResult UrbiClient::connect(const std::string& host, int port, double timeout_s) {
  close();
  if (port < 1 || port > 65535) {
    return {LinkStatus::kFailed, "port " + std::to_string(port) + " is not in 1..65535"};
  }

  // numeric addresses only: a name lookup could wait without a timeout
  const std::string address = host == "localhost" ? "127.0.0.1" : host;
  sockaddr_storage storage{};
  socklen_t length = 0;
  auto* v4 = reinterpret_cast<sockaddr_in*>(&storage);
  auto* v6 = reinterpret_cast<sockaddr_in6*>(&storage);
  if (::inet_pton(AF_INET, address.c_str(), &v4->sin_addr) == 1) {
    v4->sin_family = AF_INET;
    v4->sin_port = htons(static_cast<std::uint16_t>(port));
    length = sizeof(sockaddr_in);
  } else if (::inet_pton(AF_INET6, address.c_str(), &v6->sin6_addr) == 1) {
    v6->sin6_family = AF_INET6;
    v6->sin6_port = htons(static_cast<std::uint16_t>(port));
    length = sizeof(sockaddr_in6);
  } else {
    return {LinkStatus::kFailed, "host '" + host +
                                     "' is not a numeric IPv4/IPv6 address or 'localhost' "
                                     "(give the robot's IP address)"};
  }

  // non-blocking connect, completed under poll()
  const int fd = ::socket(storage.ss_family, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return {LinkStatus::kFailed, "socket: " + errno_text(errno)};
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  const std::string where = host + ":" + std::to_string(port);
  const auto deadline = deadline_after(timeout_s);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&storage), length) != 0) {
    if (errno != EINPROGRESS) {
      const int err = errno;
      ::close(fd);
      return {LinkStatus::kClosed, "connect to " + where + ": " + errno_text(err)};
    }
    const int revents = wait_for(fd, POLLOUT, deadline);
    if (revents == 0) {
      ::close(fd);
      return {LinkStatus::kTimeout,
              "connect to " + where + ": no answer within " + std::to_string(timeout_s) + " s"};
    }
    int err = 0;
    socklen_t err_length = sizeof err;
    if (revents < 0 || ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &err_length) != 0 || err != 0) {
      ::close(fd);
      return {LinkStatus::kClosed,
              "connect to " + where + ": " + errno_text(err != 0 ? err : errno)};
    }
  }
  fd_ = fd;
  return {};
}

LinkResult UrbiClient::send(std::string_view text, double timeout_s) {
  if (fd_ < 0) return {LinkStatus::kClosed, "send: not connected"};
  const auto deadline = deadline_after(timeout_s);
  std::size_t sent = 0;
  while (sent < text.size()) {
    const ssize_t n = ::send(fd_, text.data() + sent, text.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      const int revents = wait_for(fd_, POLLOUT, deadline);
      if (revents == 0) {
        return {LinkStatus::kTimeout,
                "send: the robot took no data for " + std::to_string(timeout_s) + " s"};
      }
      if (revents < 0) return {LinkStatus::kFailed, "send: poll: " + errno_text(errno)};
      continue;
    }
    return {LinkStatus::kClosed, "send: " + errno_text(errno)};
  }
  return {};
}

LinkResult UrbiClient::read_line(std::string& line, double timeout_s) {
  const auto deadline = deadline_after(timeout_s);
  while (true) {
    // a whole line already buffered
    if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
      if (nl > kMaxUrbiLineBytes) {
        return {LinkStatus::kMalformed, "read: a line of " + std::to_string(nl) +
                                            " bytes is longer than the limit of " +
                                            std::to_string(kMaxUrbiLineBytes)};
      }
      line.assign(buffer_, 0, nl);
      buffer_.erase(0, nl + 1);
      return {};
    }
    if (buffer_.size() > kMaxUrbiLineBytes) {
      return {LinkStatus::kMalformed, "read: more than " + std::to_string(kMaxUrbiLineBytes) +
                                          " bytes without an end of line"};
    }
    if (fd_ < 0) return {LinkStatus::kClosed, "read: not connected"};

    // wait for more bytes
    const int revents = wait_for(fd_, POLLIN, deadline);
    if (revents == 0) {
      return {LinkStatus::kTimeout,
              "read: no complete line within " + std::to_string(timeout_s) + " s"};
    }
    if (revents < 0) return {LinkStatus::kFailed, "read: poll: " + errno_text(errno)};
    char chunk[4096];
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n > 0) {
      buffer_.append(chunk, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) return {LinkStatus::kClosed, "read: the robot closed the connection"};
    if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) continue;
    return {LinkStatus::kClosed, "read: " + errno_text(errno)};
  }
}

LinkResult UrbiClient::await_reply(std::string_view tag, UrbiReply& reply, double timeout_s) {
  const auto deadline = deadline_after(timeout_s);
  while (true) {
    std::string line;
    const double left_s = std::chrono::duration<double>(deadline - Clock::now()).count();
    LinkResult r = read_line(line, std::max(left_s, 0.0));
    if (r.status == LinkStatus::kTimeout) {
      return {LinkStatus::kTimeout, "no reply tagged '" + std::string(tag) + "' within " +
                                        std::to_string(timeout_s) + " s"};
    }
    if (!r.ok()) return r;
    std::string error;
    auto parsed = parse_urbi_reply(line, &error);
    if (!parsed) return {LinkStatus::kMalformed, error};
    if (parsed->kind == UrbiReplyKind::kError && parsed->tag == tag) {
      reply = *parsed;
      return {LinkStatus::kRobotError,
              "the robot reported an error (tag '" + parsed->tag + "'): " + parsed->text};
    }
    if (parsed->kind == UrbiReplyKind::kValue && parsed->tag == tag) {
      reply = std::move(*parsed);
      return {};
    }
    if (skipped_.size() < kMaxSkipped) skipped_.push_back(line);
  }
}

}  // namespace wearlab::aibo

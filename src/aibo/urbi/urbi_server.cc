#include "aibo/urbi/urbi_server.h"

#include <arpa/inet.h>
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
#include <deque>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "aibo/urbi/urbi_client.h"

namespace wearlab::aibo {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kCmPerM = 100.0;
constexpr int kPollSliceMs = 20;
constexpr std::size_t kMaxQueuedBytes = 4u << 20;  // a client that stops reading is dropped
constexpr long kMaxCatchUpFrames = 25;             // wall clock: frames per loop, so stop is seen
constexpr const char* kGarbageLine = "\x15\x03~~ line noise ~~[0000";

int index_of(std::string_view name, const auto& names) {
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] == name) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace

struct UrbiServer::Connection {
  int fd = -1;
  std::string input;  // bytes received, not yet a whole line
  struct Pending {
    Clock::time_point due;
    std::string text;
  };
  std::deque<Pending> pending;  // replies held by the delay fault
  std::string output;           // released bytes not yet written
  long frames = 0;              // joint frames received on this connection
  bool closing = false;
};

UrbiServer::UrbiServer(UrbiRobotBackend& robot, const UrbiServerOptions& options)
    : robot_(robot), options_(options) {
  if (options.port < 0 || options.port > 65535) {
    throw std::invalid_argument("loopback robot: port " + std::to_string(options.port) +
                                " is not in 0..65535");
  }
  if (!(options.frame_s > 0.0)) {
    throw std::invalid_argument("loopback robot: frame_s must be > 0");
  }
  if (!(options.faults.reply_delay_s >= 0.0) || !std::isfinite(options.faults.reply_delay_s)) {
    throw std::invalid_argument("loopback robot: reply delay must be a finite time >= 0 s");
  }

  // numeric address only
  sockaddr_storage storage{};
  socklen_t length = 0;
  auto* v4 = reinterpret_cast<sockaddr_in*>(&storage);
  auto* v6 = reinterpret_cast<sockaddr_in6*>(&storage);
  const auto port = htons(static_cast<std::uint16_t>(options.port));
  if (::inet_pton(AF_INET, options.bind_address.c_str(), &v4->sin_addr) == 1) {
    v4->sin_family = AF_INET;
    v4->sin_port = port;
    length = sizeof(sockaddr_in);
  } else if (::inet_pton(AF_INET6, options.bind_address.c_str(), &v6->sin6_addr) == 1) {
    v6->sin6_family = AF_INET6;
    v6->sin6_port = port;
    length = sizeof(sockaddr_in6);
  } else {
    throw std::invalid_argument("loopback robot: bind address '" + options.bind_address +
                                "' is not a numeric IPv4/IPv6 address");
  }

  listen_fd_ = ::socket(storage.ss_family, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  const std::string where = options.bind_address + ":" + std::to_string(options.port);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&storage), length) != 0 ||
      ::listen(listen_fd_, 16) != 0) {
    const int err = errno;
    ::close(listen_fd_);
    listen_fd_ = -1;
    throw std::runtime_error("loopback robot: cannot listen on " + where + ": " +
                             std::strerror(err));
  }
  socklen_t bound_length = sizeof storage;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&storage), &bound_length);
  port_ = ntohs(storage.ss_family == AF_INET ? v4->sin_port : v6->sin6_port);
}

UrbiServer::~UrbiServer() {
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

UrbiServerStats UrbiServer::stats() const {
  std::lock_guard<std::mutex> lock(stats_mutex_);
  return stats_;
}

std::int64_t UrbiServer::timestamp_ms() const {
  return std::llround(static_cast<double>(robot_frames_) * options_.frame_s * 1000.0);
}

void UrbiServer::queue_reply(Connection& c, const std::string& text, long frames_before) {
  const auto& faults = options_.faults;
  const double delay_s = frames_before >= faults.delay_after_frames ? faults.reply_delay_s : 0.0;
  c.pending.push_back({Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(delay_s)),
                       text});
}

std::string UrbiServer::evaluate_read(const UrbiStatement& st, std::string* error) const {
  const SensorReadings s = robot_.sensors();
  std::vector<double> values;
  for (const UrbiRef& ref : st.reads) {
    const bool val = ref.attribute == "val";
    if (const int j = index_of(ref.device, wear::kServoNames); j >= 0) {
      if (val) {
        values.push_back(s.joint_rad[j] * kDegPerRad);
        continue;
      }
      if (ref.attribute == options_.pwm_attribute) {
        values.push_back(s.pwm_duty[j]);
        continue;
      }
    } else if (const int a = index_of(ref.device, kUrbiAccelerometers); a >= 0 && val) {
      values.push_back(s.accel_m_s2[a]);
      continue;
    } else if (const int p = index_of(ref.device, kPawNames); p >= 0 && val) {
      values.push_back(s.paw_switch[p] ? 1.0 : 0.0);
      continue;
    } else if (const int d = index_of(ref.device, kUrbiDistanceSensors); d >= 0 && val) {
      const double m[3] = {s.ir_chest_m, s.ir_head_near_m, s.ir_head_far_m};
      values.push_back(m[d] * kCmPerM);
      continue;
    } else if (ref.device == "battery" && val) {
      values.push_back(options_.battery_level);
      continue;
    } else if (ref.device == kUrbiVisionObject &&
               (ref.attribute == "visible" || ref.attribute == "x")) {
      // the camera sees the box ahead within half its field of view
      const bool visible =
          s.box_bearing_rad && std::abs(*s.box_bearing_rad) <= 0.5 * kErs7CameraXFovRad;
      if (ref.attribute == "visible") {
        values.push_back(visible ? 1.0 : 0.0);
      } else {
        values.push_back(visible ? -*s.box_bearing_rad / kErs7CameraXFovRad : 0.0);
      }
      continue;
    }
    *error = "unknown device attribute " + ref.device + "." + ref.attribute;
    return {};
  }
  return st.read_list ? format_urbi_list(values) : format_urbi_number(values.front());
}

void UrbiServer::handle_line(Connection& c, const std::string& line) {
  std::lock_guard<std::mutex> lock(stats_mutex_);
  ++stats_.lines;
  const long frames_before = c.frames;
  std::string error;
  const auto statements = parse_urbi_commands(line, &error);
  if (!statements) {
    ++stats_.error_replies;
    queue_reply(c, format_urbi_reply(timestamp_ms(), "notag", UrbiReplyKind::kError, error),
                frames_before);
    return;
  }

  // the drop fault: a frame past the limit closes the connection unprocessed
  const auto& faults = options_.faults;
  const bool has_frame = std::any_of(statements->begin(), statements->end(), [](const auto& st) {
    return st.kind == UrbiStatementKind::kAssign;
  });
  if (has_frame && faults.drop_after_frames >= 0 && c.frames >= faults.drop_after_frames) {
    c.closing = true;
    ++stats_.dropped;
    return;
  }
  const bool garbage =
      faults.garbage_after_frames >= 0 && frames_before >= faults.garbage_after_frames;

  std::string replies;
  for (const UrbiStatement& st : *statements) run_statement(c, st, replies);
  stats_.robot_time_s = static_cast<double>(robot_frames_) * options_.frame_s;
  if (garbage) {
    ++stats_.garbage_lines;
    queue_reply(c, std::string(kGarbageLine) + "\n", frames_before);
  } else if (!replies.empty()) {
    queue_reply(c, replies, frames_before);
  }
}

// (the stats mutex held)
void UrbiServer::run_statement(Connection& c, const UrbiStatement& st, std::string& replies) {
  const std::string tag = st.tag.empty() ? "notag" : st.tag;
  switch (st.kind) {
    case UrbiStatementKind::kMotors:
      set_motors(st.motors_on, "command");
      ++(st.motors_on ? stats_.motors_on_commands : stats_.motors_off_commands);
      break;
    case UrbiStatementKind::kStopAll:
      break;
    case UrbiStatementKind::kHeartbeat:
      heartbeats_[st.heartbeat] = Clock::now();
      break;
    case UrbiStatementKind::kWatchdog:
      std::erase_if(watchdogs_, [&](const Watchdog& w) { return w.tag == tag; });
      if (!heartbeats_.count(st.heartbeat)) heartbeats_[st.heartbeat] = Clock::now();
      watchdogs_.push_back({tag, st.heartbeat, st.watchdog_ms, false});
      break;
    case UrbiStatementKind::kStopTag:
      std::erase_if(watchdogs_, [&](const Watchdog& w) { return w.tag == st.stop_tag; });
      break;
    case UrbiStatementKind::kAssign:
      assign_joints(c, st, tag, replies);
      break;
    case UrbiStatementKind::kRead: {
      std::string error;
      const std::string payload = evaluate_read(st, &error);
      if (!error.empty()) {
        ++stats_.error_replies;
        replies += format_urbi_reply(timestamp_ms(), tag, UrbiReplyKind::kError, error);
      } else {
        replies += format_urbi_reply(timestamp_ms(), tag, UrbiReplyKind::kValue, payload);
      }
      break;
    }
  }
}

// a joint frame: every target applied, or none with an error reply; in lock-step the robot
// advances one frame (the stats mutex held)
void UrbiServer::assign_joints(Connection& c, const UrbiStatement& st, const std::string& tag,
                               std::string& replies) {
  std::vector<std::pair<int, double>> targets;
  for (const auto& [ref, value] : st.assigns) {
    const int j = index_of(ref.device, wear::kServoNames);
    if (j < 0 || ref.attribute != "val") {
      ++stats_.error_replies;
      replies += format_urbi_reply(timestamp_ms(), tag, UrbiReplyKind::kError,
                                   "cannot assign " + ref.device + "." + ref.attribute +
                                       " (only leg joints legLF1..legRH3 .val)");
      return;
    }
    targets.emplace_back(j, value / kDegPerRad);
  }
  for (const auto& [j, target_rad] : targets) robot_.set_joint_target(j, target_rad);
  ++c.frames;
  ++stats_.frames;
  if (options_.clock == UrbiClockMode::kLockStep) {
    robot_.advance(options_.frame_s);
    ++robot_frames_;
  }
}

// (the stats mutex held)
void UrbiServer::set_motors(bool on, const char* reason) {
  robot_.set_motors(on);
  const bool changed = stats_.motors_on != on;
  stats_.motors_on = on;
  if (changed && options_.on_motor_event) {
    options_.on_motor_event(std::string(on ? "motors on (" : "motors off (") + reason + ")");
  }
}

void UrbiServer::run_watchdogs() {
  std::lock_guard<std::mutex> lock(stats_mutex_);
  const auto now = Clock::now();
  for (Watchdog& w : watchdogs_) {
    const double age_ms =
        std::chrono::duration<double, std::milli>(now - heartbeats_[w.heartbeat]).count();
    const bool expired = age_ms > w.timeout_ms;
    if (expired && !w.fired && stats_.motors_on) {
      set_motors(false, "watchdog");
      ++stats_.watchdog_stops;
    }
    w.fired = expired;
  }
}

// the wall clock: advance the robot in whole frames (at most kMaxCatchUpFrames per pass)
void UrbiServer::advance_wall_clock(Clock::time_point start, Clock::duration frame) {
  const long due = static_cast<long>((Clock::now() - start) / frame);
  for (long k = 0; k < kMaxCatchUpFrames && robot_frames_ < due; ++k) {
    robot_.advance(options_.frame_s);
    ++robot_frames_;
  }
  std::lock_guard<std::mutex> lock(stats_mutex_);
  stats_.robot_time_s = static_cast<double>(robot_frames_) * options_.frame_s;
}

// releases held replies that are due; returns when the loop must next wake
UrbiServer::Clock::time_point UrbiServer::release_due_replies(Connections& connections,
                                                              Clock::time_point start,
                                                              Clock::duration frame) {
  const auto now = Clock::now();
  auto wake = now + std::chrono::milliseconds(kPollSliceMs);
  if (options_.clock == UrbiClockMode::kWallClock) {
    wake = std::min(wake, start + (robot_frames_ + 1) * frame);
  }
  for (auto& c : connections) {
    while (!c->pending.empty() && c->pending.front().due <= now) {
      c->output += c->pending.front().text;
      c->pending.pop_front();
    }
    if (!c->pending.empty()) wake = std::min(wake, c->pending.front().due);
  }
  return wake;
}

// new connections, each greeted with a system message
void UrbiServer::accept_connections(Connections& connections) {
  while (true) {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) break;
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    auto c = std::make_unique<Connection>();
    c->fd = fd;
    queue_reply(*c,
                format_urbi_reply(timestamp_ms(), "notag", UrbiReplyKind::kSystem,
                                  "wearlab loopback ERS-7 (URBI subset, simulated)"),
                0);
    {
      std::lock_guard<std::mutex> lock(stats_mutex_);
      ++stats_.connections;
    }
    connections.push_back(std::move(c));
  }
}

// reads what has arrived and runs every whole line
void UrbiServer::receive_lines(Connection& c) {
  char chunk[4096];
  while (!c.closing) {
    const ssize_t n = ::recv(c.fd, chunk, sizeof chunk, 0);
    if (n > 0) {
      c.input.append(chunk, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK)) c.closing = true;
    break;
  }
  std::size_t nl;
  while (!c.closing && (nl = c.input.find('\n')) != std::string::npos) {
    const std::string line = c.input.substr(0, nl);
    c.input.erase(0, nl + 1);
    handle_line(c, line);
  }
  if (c.input.size() > kMaxUrbiLineBytes) c.closing = true;
}

// writes what is released, as far as the socket takes it
void UrbiServer::send_output(Connection& c) {
  while (!c.closing && !c.output.empty()) {
    const ssize_t n = ::send(c.fd, c.output.data(), c.output.size(), MSG_NOSIGNAL);
    if (n > 0) {
      c.output.erase(0, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) break;
    c.closing = true;
  }
  if (c.output.size() > kMaxQueuedBytes) c.closing = true;
}

void UrbiServer::serve(const std::atomic<bool>& stop) {
  Connections connections;
  const auto start = Clock::now();
  const auto frame =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.frame_s));

  while (!stop.load()) {
    if (options_.clock == UrbiClockMode::kWallClock) advance_wall_clock(start, frame);
    run_watchdogs();
    const Clock::time_point wake = release_due_replies(connections, start, frame);

    // wait for the sockets
    std::vector<pollfd> fds;
    fds.push_back({listen_fd_, POLLIN, 0});
    for (const auto& c : connections) {
      fds.push_back({c->fd, static_cast<short>(POLLIN | (c->output.empty() ? 0 : POLLOUT)), 0});
    }
    const auto wait_ms = std::chrono::ceil<std::chrono::milliseconds>(wake - Clock::now());
    const int timeout_ms =
        static_cast<int>(std::clamp<long long>(wait_ms.count(), 0, kPollSliceMs));
    if (::poll(fds.data(), fds.size(), timeout_ms) < 0 && errno != EINTR) break;

    if (fds[0].revents & POLLIN) accept_connections(connections);
    for (std::size_t k = 0; k < connections.size(); ++k) {
      Connection& c = *connections[k];
      const short revents = fds.size() > k + 1 ? fds[k + 1].revents : 0;
      if (revents & (POLLIN | POLLHUP | POLLERR)) receive_lines(c);
      send_output(c);
    }

    // forget closed connections
    for (auto& c : connections) {
      if (c->closing) {
        ::close(c->fd);
        c->fd = -1;
      }
    }
    std::erase_if(connections, [](const auto& c) { return c->fd < 0; });
  }
  for (auto& c : connections) ::close(c->fd);
}

}  // namespace wearlab::aibo

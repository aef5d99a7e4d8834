// The driver against a recorded URBI session (tests/data/urbi/*.transcript), replayed by a
// small server written here: the bytes the driver parses come from the transcript, not from
// wearlab's own reply formatter.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <numbers>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "aibo/urbi/robot_driver.h"

namespace wearlab::aibo {
namespace {

// One step of a transcript: lines sent at a connect, lines answering the driver's next line,
// or closing the connection.
struct TranscriptStep {
  enum Kind { kConnect, kReply, kClose } kind = kReply;
  std::vector<std::string> lines;  // "<ms> <rest>", rest may hold {tag}
};

std::vector<TranscriptStep> read_transcript(const std::filesystem::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<TranscriptStep> steps;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (line == "connect" || line == "reply" || line == "close") {
      TranscriptStep step;
      step.kind = line == "connect" ? TranscriptStep::kConnect
                  : line == "reply" ? TranscriptStep::kReply
                                    : TranscriptStep::kClose;
      steps.push_back(step);
    } else {
      EXPECT_FALSE(steps.empty()) << line;
      steps.back().lines.push_back(line);
    }
  }
  return steps;
}

// Plays a transcript to whoever connects on 127.0.0.1 and records the lines it receives.
class TranscriptServer {
 public:
  explicit TranscriptServer(std::vector<TranscriptStep> steps) : steps_(std::move(steps)) {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    EXPECT_EQ(::listen(listen_fd_, 4), 0);
    socklen_t length = sizeof addr;
    ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &length);
    port_ = ntohs(addr.sin_port);
    thread_ = std::thread([this] { serve(); });
  }
  ~TranscriptServer() {
    stop_ = true;
    thread_.join();
    ::close(listen_fd_);
  }
  int port() const { return port_; }
  std::vector<std::string> received() {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_;
  }

 private:
  // "<ms> <rest>" as a reply line: "[<ms>:<rest with {tag}>]\r\n"
  static std::string render(const std::string& line, const std::string& tag) {
    const auto space = line.find(' ');
    std::string rest = line.substr(space + 1);
    if (const auto at = rest.find("{tag}"); at != std::string::npos) rest.replace(at, 5, tag);
    return "[" + line.substr(0, space) + ":" + rest + "\r\n";
  }
  static void send_all(int fd, const std::string& text) {
    ::send(fd, text.data(), text.size(), MSG_NOSIGNAL);
  }
  // the tag of the last read in a command line (`tag: [`)
  static std::string read_tag(const std::string& line) {
    static const std::regex kRead(R"(([A-Za-z_][A-Za-z0-9_]*): \[)");
    std::string tag = "notag";
    for (auto it = std::sregex_iterator(line.begin(), line.end(), kRead);
         it != std::sregex_iterator(); ++it) {
      tag = (*it)[1];
    }
    return tag;
  }

  void serve() {
    std::size_t next = 0;
    while (!stop_ && next < steps_.size()) {
      pollfd p{listen_fd_, POLLIN, 0};
      if (::poll(&p, 1, 20) != 1) continue;
      const int fd = ::accept(listen_fd_, nullptr, nullptr);
      if (fd < 0) continue;
      std::string input;
      bool open = true;
      while (open && !stop_ && next < steps_.size()) {
        const TranscriptStep& step = steps_[next];
        if (step.kind == TranscriptStep::kConnect) {
          for (const auto& l : step.lines) send_all(fd, render(l, "notag"));
          ++next;
          continue;
        }
        if (step.kind == TranscriptStep::kClose) {
          ++next;
          break;
        }
        // a reply: wait for the driver's next line
        const auto nl = input.find('\n');
        if (nl == std::string::npos) {
          pollfd q{fd, POLLIN, 0};
          if (::poll(&q, 1, 20) != 1) continue;
          char chunk[4096];
          const ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
          if (n <= 0) open = false;
          if (n > 0) input.append(chunk, static_cast<std::size_t>(n));
          continue;
        }
        const std::string line = input.substr(0, nl);
        input.erase(0, nl + 1);
        {
          std::lock_guard<std::mutex> lock(mutex_);
          received_.push_back(line);
        }
        for (const auto& l : step.lines) send_all(fd, render(l, read_tag(line)));
        ++next;
      }
      ::close(fd);
    }
  }

  std::vector<TranscriptStep> steps_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<std::string> received_;
  std::thread thread_;
};

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// The driver walks into a recorded session: it loads the watchdog, reads the posture and the
// battery in the robot's own number format, ignores a background script's error, records the
// readings as the transcript has them (degrees and cm converted by hand below), and when the
// robot closes the connection it aborts, reconnects and sends `; motors off;`.
TEST(UrbiTranscript, DriverReadsRecordedSessionAndStopsSafely) {
  const auto steps = read_transcript(std::filesystem::path(WEARLAB_DATA_DIR) / "tests" / "data" /
                                     "urbi" / "ers7_trial_start.transcript");
  ASSERT_EQ(steps.size(), 9u);
  TranscriptServer server(steps);
  RobotTrialOptions o;
  o.host = "127.0.0.1";
  o.port = server.port();
  o.pace_s = 0.0;
  std::atomic<bool> stop{false};
  const RobotTrialResult r = run_robot_trial(gait_preset("thesis-gen002"), o, stop);

  EXPECT_EQ(r.status, TrialStatus::kAborted);
  EXPECT_EQ(r.abort_reason.rfind("closed", 0), 0u) << r.abort_reason;
  EXPECT_EQ(r.battery_start, 0.87);
  EXPECT_EQ(r.battery_end, 0.86);
  ASSERT_EQ(r.ignored_robot_errors.size(), 1u);
  EXPECT_EQ(r.ignored_robot_errors[0], "[481248:custom] !!! undefined variable ledBlink");
  EXPECT_TRUE(r.stop_acknowledged);

  // the posture and two frames, on the robot's clock from 481216 ms
  ASSERT_EQ(r.telemetry.frames.size(), 3u);
  const TelemetryFrame& posture = r.telemetry.frames[0];
  EXPECT_NEAR(posture.joint_rad[2], 95.25 * kRadPerDeg, 1e-12);
  EXPECT_NEAR(posture.joint_rad[6], -40.0 * kRadPerDeg, 1e-12);
  EXPECT_EQ(posture.accel_m_s2, (std::array<double, 3>{0.2, -0.35, 9.71}));
  EXPECT_NEAR(posture.ir_chest_m, 0.345, 1e-12);
  EXPECT_NEAR(posture.ir_far_m, 1.5, 1e-12);
  EXPECT_NEAR(r.telemetry.frames[1].time_s, 0.040, 1e-12);
  EXPECT_NEAR(r.telemetry.frames[2].time_s, 0.048, 1e-12);
  EXPECT_NEAR(r.telemetry.frames[2].joint_rad[0], 12.3 * kRadPerDeg, 1e-12);
  EXPECT_EQ(r.frames, 3);  // the third was sent; the robot closed instead of answering it

  // what the driver sent: the watchdog with the posture read, the battery, two frames (the
  // first with motors on), then on a new connection the resynchronised stop and the battery
  const std::vector<std::string> sent = server.received();
  ASSERT_EQ(sent.size(), 6u);  // the third frame's line met the closed connection
  EXPECT_EQ(sent[0].rfind("wearlabBeat = time(); wearlabDog: at (time() - wearlabBeat > "
                          "1000.000000) motors off; f0: [legLF1.val, ",
                          0),
            0u)
      << sent[0];
  EXPECT_NE(sent[0].find("distance.val, ball.visible, ball.x];"), std::string::npos) << sent[0];
  EXPECT_EQ(sent[0].find("PWM"), std::string::npos) << sent[0];
  EXPECT_EQ(sent[1], "bat1: [battery.val];");
  EXPECT_EQ(sent[2].rfind("wearlabBeat = time(); motors on; legLF1.val = ", 0), 0u) << sent[2];
  EXPECT_EQ(sent[3].rfind("wearlabBeat = time(); legLF1.val = ", 0), 0u) << sent[3];
  EXPECT_EQ(sent[4].rfind("; motors off; stop", 0), 0u) << sent[4];
  EXPECT_EQ(sent[5].rfind("bat", 0), 0u) << sent[5];
}

}  // namespace
}  // namespace wearlab::aibo

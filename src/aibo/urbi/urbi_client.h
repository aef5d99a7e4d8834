#pragma once
/// A TCP client for the URBI server of an ERS-7 (or the loopback robot), on POSIX sockets.
/// Every wait is bounded: connecting, writing and reading each take a timeout and are done
/// with non-blocking sockets and poll(). Trouble on the link (timeout, closed connection,
/// malformed line, an error reported by the robot) is returned as a status, never thrown:
/// during a trial it is data, and the caller decides how to stop safely.
///
/// Example:
///   UrbiClient client;
///   if (client.connect("192.168.0.125", kUrbiPort, 3.0).ok() &&
///       client.send("ping: [accelZ.val];\n", 0.5).ok()) {
///     UrbiReply reply;
///     client.await_reply("ping", reply, 0.5);
///   }

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "aibo/urbi/urbi_protocol.h"

namespace wearlab::aibo {

/// The outcome of one operation on the link.
enum class LinkStatus {
  kOk,          ///< done
  kTimeout,     ///< the deadline passed first
  kClosed,      ///< the peer closed or reset the connection (or it was never open)
  kMalformed,   ///< a line that is not valid URBI (or longer than kMaxUrbiLineBytes)
  kRobotError,  ///< the robot answered with an error message (`!!! ...`)
  kFailed,      ///< the operation could not be started (bad address, socket error)
};

/// Name of a status, for messages and logs ("ok", "timeout", "closed", ...).
std::string_view link_status_name(LinkStatus status);

/// A status and, unless it is kOk, a message saying what happened.
struct LinkResult {
  LinkStatus status = LinkStatus::kOk;
  std::string message;
  /// True for kOk.
  bool ok() const { return status == LinkStatus::kOk; }
};

/// Longest reply line accepted (liburbi's URBI_BUFLEN, aibo-ers7.md §4.1) [bytes].
inline constexpr std::size_t kMaxUrbiLineBytes = 128000;

/// True for a host UrbiClient::connect accepts: a numeric IPv4 or IPv6 address, or `localhost`.
bool is_numeric_host(const std::string& host);

/// One connection to a URBI server. Move-only; the destructor closes the socket.
class UrbiClient {
 public:
  /// A client that is not connected.
  UrbiClient() = default;
  /// Closes the connection.
  ~UrbiClient();
  /// Takes over `other`'s connection and buffered bytes.
  UrbiClient(UrbiClient&& other) noexcept;
  /// Closes this connection and takes over `other`'s.
  UrbiClient& operator=(UrbiClient&& other) noexcept;
  UrbiClient(const UrbiClient&) = delete;
  UrbiClient& operator=(const UrbiClient&) = delete;

  /// Connects to `host` (a numeric IPv4 or IPv6 address, or `localhost`: name lookup has no
  /// timeout, so names are refused with kFailed) on `port`, within `timeout_s` [s].
  LinkResult connect(const std::string& host, int port, double timeout_s);

  /// Sends all of `text` within `timeout_s` [s].
  LinkResult send(std::string_view text, double timeout_s);

  /// Reads the next line (without its `\n`) within `timeout_s` [s]. Lines already received
  /// are returned without waiting.
  LinkResult read_line(std::string& line, double timeout_s);

  /// Reads lines until a value reply tagged `tag` arrives, all within `timeout_s` [s].
  /// System messages, values and errors with other tags are skipped (kept in `skipped()`: an
  /// error from a background script on the robot is not this wait's business); an error
  /// reply tagged `tag` ends the wait with kRobotError, a malformed line with kMalformed.
  LinkResult await_reply(std::string_view tag, UrbiReply& reply, double timeout_s);

  /// Lines skipped by await_reply since the last clear_skipped(), oldest first (at most 64).
  const std::vector<std::string>& skipped() const { return skipped_; }
  /// Forgets the skipped lines.
  void clear_skipped() { skipped_.clear(); }

  /// True while a connection is open (it may still have been closed by the peer).
  bool connected() const { return fd_ >= 0; }
  /// Closes the connection (idempotent).
  void close();

 private:
  int fd_ = -1;
  std::string buffer_;  // received bytes not yet returned as lines
  std::vector<std::string> skipped_;
};

}  // namespace wearlab::aibo

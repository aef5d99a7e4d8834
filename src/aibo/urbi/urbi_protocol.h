#pragma once
/// The subset of URBI (the URBI server for AIBO, TCP port 54000) that wearlab speaks to an
/// ERS-7, on both sides of the link: commands formatted by the driver and parsed by the
/// loopback robot, and replies formatted by the loopback robot and parsed by the driver
/// (../shared/references/aibo-ers7.md §4.1).
///
/// Commands are text statements, each ended by `;`, sent one line at a time:
///   motors on;  motors off;  stopall;  ;        (an empty statement: resynchronises)
///   wearlabBeat = time();                          the driver's heartbeat
///   wearlabDog: at (time() - wearlabBeat > 1000) motors off;   the watchdog
///   stop wearlabDog;
///   legLF1.val = 12.5 & legLF2.val = -3 & ...;      joint targets [deg], applied together
///   f42: [legLF1.val, legLF1.PWM, accelX.val];      a tagged read (a list of devices)
/// Every reply is one line `[<timestamp>:<tag>] <payload>`: the timestamp is the robot's clock
/// in ms, the tag is the statement's tag (`notag` when it had none); a payload starting with
/// `*** ` is a system message, one starting with `!!! ` an error, anything else a value (a
/// number, or a list `[a,b,...]`).
///
/// Parsing is strict and never throws: a malformed line yields no value and an error message
/// that quotes the line and names the column where it went wrong. Data from the link is data
/// of the run; whoever reads it decides what a malformed line means (the driver aborts).

#include <array>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aibo/walk/leg_kinematics.h"
#include "wear/servo_layout.h"

namespace wearlab::aibo {

/// The standard port of the URBI server (liburbi `URBI_PORT`, aibo-ers7.md §4.1).
inline constexpr int kUrbiPort = 54000;

// The leg joints' URBI device names are the servo names, wear::kServoNames (URBI order); the
// paw switches' are the paw names, kPawNames (aibo/walk/leg_kinematics.h, leg order).

/// URBI device names of the accelerometer axes x, y, z (a1, a2, a3; [m/s²]).
inline constexpr std::array<std::string_view, 3> kUrbiAccelerometers = {"accelX", "accelY",
                                                                        "accelZ"};

/// URBI device names of the IR distance sensors [cm]: chest, head near, head far
/// (aibo-ers7.md §4.1; the cm unit is UNCONFIRMED there and checked against the ranges of §2).
inline constexpr std::array<std::string_view, 3> kUrbiDistanceSensors = {
    "distanceChest", "distanceNear", "distance"};

/// The URBI object of the robot's colour-blob recognition, read for the bearing of the box
/// ahead (the thesis's "vision-based colour recognition guides the walking pathway", §3.3.1):
/// `ball.visible` (0 or 1) and `ball.x`, the blob's horizontal place in the image in
/// [-0.5, 0.5], + = right of the centre. The object is URBI for AIBO's ball tracker; that it
/// is tuned to the boxes' colours, and the sign of `x`, are ASSUMPTIONS (docs/real-robot.md).
inline constexpr std::string_view kUrbiVisionObject = "ball";

/// Horizontal field of view of the ERS-7 camera [rad] (56.9°, aibo-ers7.md §2 [SONY-MI7 3.2.1]).
inline constexpr double kErs7CameraXFovRad = 56.9 * std::numbers::pi / 180.0;

/// What a reply line carries.
enum class UrbiReplyKind {
  kValue,   ///< a value: number or list
  kSystem,  ///< a system message (`*** text`)
  kError,   ///< an error message (`!!! text`)
};

/// One parsed reply line `[<timestamp>:<tag>] <payload>`.
struct UrbiReply {
  std::int64_t timestamp_ms = 0;  ///< the robot's clock [ms]
  std::string tag;                ///< the tag of the statement that produced it
  UrbiReplyKind kind = UrbiReplyKind::kValue;
  std::string text;  ///< the payload, without `*** ` / `!!! ` for messages
};

/// What one command statement does.
enum class UrbiStatementKind {
  kMotors,     ///< `motors on` / `motors off`
  kStopAll,    ///< `stopall`
  kAssign,     ///< `dev.attr = number & dev.attr = number ...`
  kRead,       ///< `dev.attr` or `[dev.attr, dev.attr, ...]`
  kHeartbeat,  ///< `name = time()`: the driver's heartbeat (the robot's clock into a variable)
  kWatchdog,   ///< `at (time() - name > ms) motors off`: motors off once the heartbeat is
               ///< older than ms
  kStopTag,    ///< `stop tag`: ends the tagged statement (e.g. the watchdog)
};

/// One `device.attribute` reference, e.g. `legLF1` `val`.
struct UrbiRef {
  std::string device;     ///< e.g. "legLF1"
  std::string attribute;  ///< e.g. "val", "PWM"
};

/// One parsed command statement.
struct UrbiStatement {
  UrbiStatementKind kind = UrbiStatementKind::kRead;
  std::string tag;                                  ///< the statement's tag; empty if untagged
  bool motors_on = false;                           ///< kMotors: on (true) or off
  std::vector<std::pair<UrbiRef, double>> assigns;  ///< kAssign: targets, in the line's units
  std::vector<UrbiRef> reads;                       ///< kRead: the devices read
  bool read_list = false;                           ///< kRead: written as a list `[...]`
  std::string heartbeat;                            ///< kHeartbeat, kWatchdog: the variable
  double watchdog_ms = 0.0;                         ///< kWatchdog: the heartbeat's age limit [ms]
  std::string stop_tag;                             ///< kStopTag: the tag stopped
};

// ---- formatting commands (driver side) -------------------------------------------------

/// `motors on;` or `motors off;`.
std::string format_urbi_motors(bool on);

/// The driver's heartbeat `<name> = time();` (name an identifier).
std::string format_urbi_heartbeat(std::string_view name);

/// The watchdog `<tag>: at (time() - <heartbeat> > <ms>) motors off;`: URBI's `at` runs its
/// action once each time its condition turns true, so the robot powers its motors down when
/// the heartbeat is `timeout_s` [s] old. The script's syntax is written from URBI 1.x's `at`
/// and `time()` and is UNCONFIRMED on a real ERS-7 (docs/real-robot.md).
std::string format_urbi_watchdog(std::string_view tag, std::string_view heartbeat,
                                 double timeout_s);

/// `legLF1.val = <deg> & ... & legRH3.val = <deg>;` for the 12 leg targets, given in URBI
/// joint order [rad] and sent in degrees (URBI's joint unit, aibo-ers7.md §4.1).
std::string format_urbi_joint_targets(const wear::PerServo<double>& targets_rad);

/// `<tag>: [<ref>, <ref>, ...];`; `tag` must be an identifier and `refs` non-empty
/// (std::invalid_argument otherwise: a programming error, not link data).
std::string format_urbi_read(std::string_view tag, const std::vector<UrbiRef>& refs);

// ---- formatting replies (robot side) ---------------------------------------------------

/// A number as URBI prints it: fixed notation, 6 decimals, locale-independent.
std::string format_urbi_number(double value);

/// A list `[a,b,c]` of numbers in format_urbi_number's notation.
std::string format_urbi_list(const std::vector<double>& values);

/// `[<timestamp, 8 digits>:<tag>] <payload>\n`, with `*** ` / `!!! ` before the payload of a
/// system / error message.
std::string format_urbi_reply(std::int64_t timestamp_ms, std::string_view tag, UrbiReplyKind kind,
                              std::string_view payload);

// ---- parsing ---------------------------------------------------------------------------

/// Parses one reply line (a trailing `\r` is accepted). On a malformed line returns nothing
/// and, if `error` is given, stores a message quoting the line and naming the column.
std::optional<UrbiReply> parse_urbi_reply(std::string_view line, std::string* error = nullptr);

/// Parses a value payload that must be one finite number.
std::optional<double> parse_urbi_number(std::string_view text, std::string* error = nullptr);

/// Parses a value payload that must be a list `[a,b,...]` of finite numbers (spaces allowed
/// after commas; `[]` is the empty list).
std::optional<std::vector<double>> parse_urbi_number_list(std::string_view text,
                                                          std::string* error = nullptr);

/// Parses one command line into its statements, each ended by `;` (an empty or blank line
/// gives none). Syntax only: whether a device exists is for the robot to say.
std::optional<std::vector<UrbiStatement>> parse_urbi_commands(std::string_view line,
                                                              std::string* error = nullptr);

/// The line quoted for an error message: at most 80 characters, non-printable bytes escaped.
std::string quote_urbi_line(std::string_view line);

}  // namespace wearlab::aibo

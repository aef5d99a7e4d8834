#pragma once
/// The robot a trial runs on, as the protocol sees it: it takes one 8 ms joint frame of
/// targets at a time and answers with what its sensors read after that frame. The protocol
/// (trial_protocol.h) owns the walk engine and every decision; a robot only moves and senses.
/// Two implementations: the simulated ERS-7 (sim/simulated_trial_robot.h: Bullet world, servo
/// bank, simulated chest infrared ray) and a real or loopback ERS-7 over URBI
/// (urbi/robot_driver.h).

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "wear/servo_layout.h"

namespace wearlab::aibo {

/// Leg joint angles in URBI order legLF1..3, legRF1..3, legLH1..3, legRH1..3 [rad].
using LegJoints = wear::PerServo<double>;

/// What the ERS-7's sensors report at one instant (aibo-ers7.md §2).
struct SensorReadings {
  double time_s = 0.0;                 ///< the robot's clock [s]
  LegJoints joint_rad{};               ///< measured leg joint angles, URBI order [rad]
  wear::PerServo<double> pwm_duty{};   ///< servo duty in [-1, 1] (torque / available torque)
  std::array<double, 3> accel_m_s2{};  ///< body accelerometer, body frame, specific force [m/s²]
  std::array<bool, 4> paw_switch{};    ///< paw contact switches LF, RF, LH, RH
  double ir_chest_m = 0.9;             ///< chest IR distance ahead, clipped 0.1–0.9 [m]
  double ir_head_near_m = 0.5;         ///< head near IR, clipped 0.05–0.5 [m]
  double ir_head_far_m = 1.5;          ///< head far IR, clipped 0.2–1.5 [m]
  bool fallen = false;                 ///< the robot knows it lies on the ground (simulation)
  /// Bearing of the box ahead from the body's heading, + = to the left [rad], for a robot that
  /// sees the boxes (the thesis's colour recognition, §3.3.1); empty when it cannot.
  std::optional<double> box_bearing_rad;
};

/// What the protocol is doing in a frame (for the robot's own records). A trace CSV writes the
/// number (its `phase` column), so the numbers are fixed.
enum class TrialPhase { kStand = 0, kWalk = 1, kSettle = 2, kTurn = 3 };

/// Name of a phase: "stand", "walk", "settle" or "turn" (the Python module's trace `phase`).
constexpr std::string_view trial_phase_name(TrialPhase phase) {
  constexpr std::string_view kNames[] = {"stand", "walk", "settle", "turn"};
  return kNames[static_cast<int>(phase)];
}

/// One joint frame sent to the robot.
struct FrameCommand {
  LegJoints targets{};  ///< joint targets for this frame [rad]
  TrialPhase phase = TrialPhase::kStand;
  std::array<bool, 4> in_stance{};  ///< the walk's intended stance per paw (walk and turn)
};

/// Why a robot could not go on: the reason, and what it means for stopping the robot.
struct RobotFault {
  std::string reason;
  bool connection_lost = false;  ///< the link to the robot is gone (reconnect to stop it)
  bool numerical = false;        ///< the simulation produced NaN or runaway motion
};

/// The robot interface of the trial protocol.
class TrialRobot {
 public:
  virtual ~TrialRobot() = default;
  /// Reads the posture before anything moves; on failure returns empty and sets `fault`.
  virtual std::optional<SensorReadings> start(RobotFault& fault) = 0;
  /// Powers the motors (with the first frame), applies `command` for one joint frame and
  /// returns the readings after it; on failure returns empty and sets `fault`.
  virtual std::optional<SensorReadings> apply_frame(const FrameCommand& command,
                                                    RobotFault& fault) = 0;
  /// Turns the motors off (`connection_lost`: the link was lost and must be reopened first).
  virtual void stop(bool connection_lost) = 0;
};

}  // namespace wearlab::aibo

#include "aibo/protocol/trial_protocol.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wearlab::aibo {
namespace {

constexpr double kFrameS = 0.008;

// A scripted robot on the course: it walks at a constant speed in walk frames, stands still
// otherwise, faces about when its turn is over, and reads its chest distance to the box
// ahead from the course geometry. It may fault or tip over at a given frame. A robot that
// sees the boxes reports the bearing of the box ahead (0 on the straight); one that yaws at a
// scripted rate in its turn frames reports, while turning, the bearing of the box it turns to
// face, when that box is within its camera's half field of view.
class ScriptedRobot final : public TrialRobot {
 public:
  std::optional<SensorReadings> start(RobotFault&) override { return readings(); }
  std::optional<SensorReadings> apply_frame(const FrameCommand& c, RobotFault& fault) override {
    ++frames_;
    if (frames_ == fault_at_frame) {
      fault = {"scripted fault", false, numerical_fault};
      return std::nullopt;
    }
    if (c.phase == TrialPhase::kWalk) x_m_ += heading_ * speed_m_s * kFrameS;
    if (c.phase == TrialPhase::kTurn) yaw_rad_ += yaw_per_turn_frame_rad;
    if (c.phase == TrialPhase::kSettle && last_phase_ == TrialPhase::kTurn) {
      heading_ = -heading_;
      turned_rad.push_back(yaw_rad_);
      yaw_rad_ = 0.0;
    }
    last_phase_ = c.phase;
    return readings();
  }
  void stop(bool) override { ++stops; }

  double speed_m_s = 0.25;
  bool sees_boxes = false;
  double yaw_per_turn_frame_rad = 0.0;  // the robot's own yaw in each turn frame [rad]
  std::vector<double> turned_rad;       // what it yawed in each turn [rad]
  long fault_at_frame = -1;
  bool numerical_fault = false;  // the fault is the simulation's own (NaN, runaway motion)
  long tip_at_frame = -1;
  int stops = 0;
  Course course;

 private:
  SensorReadings readings() const {
    SensorReadings r;
    r.time_s = frames_ * kFrameS;
    const bool tipped = tip_at_frame >= 0 && frames_ >= tip_at_frame;
    r.accel_m_s2 =
        tipped ? std::array<double, 3>{9.81, 0.0, 0.0} : std::array<double, 3>{0.0, 0.0, 9.81};
    const double chest_x = x_m_ + heading_ * course.chest_ir_forward_m;
    const double face_x =
        heading_ > 0 ? course.box_gap_m - course.start_gap_m : -course.start_gap_m;
    r.ir_chest_m = std::clamp(heading_ * (face_x - chest_x), 0.1, 0.9);
    if (sees_boxes && last_phase_ != TrialPhase::kTurn) r.box_bearing_rad = 0.0;
    const double to_box_rad = std::numbers::pi - yaw_rad_;  // the box behind, turned toward
    if (sees_boxes && last_phase_ == TrialPhase::kTurn && std::abs(to_box_rad) <= kHalfFovRad) {
      r.box_bearing_rad = to_box_rad;
    }
    return r;
  }
  static constexpr double kHalfFovRad = 0.4966;  // ERS-7 camera, 56.9° across (aibo-ers7.md §2)
  long frames_ = 0;
  double x_m_ = 0.0;
  double yaw_rad_ = 0.0;
  double heading_ = 1.0;
  TrialPhase last_phase_ = TrialPhase::kStand;
};

// a scripted robot that yaws `yaw_per_turn_frame_rad` in each turn frame, seeing the boxes or not
ScriptedRobot turning_robot(double yaw_per_turn_frame_rad, bool sees_boxes) {
  ScriptedRobot robot;
  robot.yaw_per_turn_frame_rad = yaw_per_turn_frame_rad;
  robot.sees_boxes = sees_boxes;
  return robot;
}

std::vector<std::string> event_names(const ProtocolResult& r) {
  std::vector<std::string> names;
  for (const auto& e : r.events) names.push_back(e.what);
  return names;
}

// A robot walking 0.25 m/s is timed to the box and scored by the course's lap distances, lap 2
// lengthened by what the robot coasted past the stop reading (read standing before the turn):
// each lap's time is its distance at 0.25 m/s, the speed 25 cm/s, the steps in order.
TEST(TrialProtocol, TimesLapsToBoxAndScoresGeometryDistances) {
  ScriptedRobot robot;
  const TrialProtocol protocol;
  const ProtocolResult r = run_protocol(protocol, gait_preset("thesis-gen002"), robot);
  ASSERT_EQ(r.end, TrialEndReason::kCompleted) << r.reason;
  ASSERT_EQ(r.lap_times_s.size(), 2u);
  EXPECT_DOUBLE_EQ(r.lap_distances_m[0], lap_distance_m(protocol.course, 1));
  ASSERT_EQ(r.standing_chest_m.size(), 1u);
  EXPECT_LT(r.standing_chest_m[0], protocol.course.stop_distance_m);
  EXPECT_DOUBLE_EQ(r.lap_distances_m[1],
                   lap_distance_m(protocol.course, 2) + 0.25 - r.standing_chest_m[0]);
  EXPECT_NEAR(r.lap_times_s[0], lap_distance_m(protocol.course, 1) / 0.25, kFrameS);
  EXPECT_NEAR(r.lap_times_s[1], r.lap_distances_m[1] / 0.25, 1.5 * kFrameS);
  EXPECT_NEAR(*r.speed_cm_s, 25.0, 0.2);
  // 25 cm/s after more than the minimum time: both laps plausible
  EXPECT_EQ(r.lap_flags, (std::vector<std::string>{"", ""}));
  EXPECT_EQ(event_names(r), (std::vector<std::string>{"stand", "lap 1", "box", "settle", "turn",
                                                      "settle", "lap 2", "box", "settle", "done"}));
  // the stand phase ends at the first reading 1.5 s in: frame 188 (1.504 s)
  EXPECT_NEAR(r.events[1].time_s, 1.504, 1e-9);
  EXPECT_EQ(robot.stops, 0);  // a completed run leaves the motors to the caller
}

// A robot fault ends the run with the robot's reason, and the robot is stopped.
TEST(TrialProtocol, RobotFaultEndsRunAndStopsRobot) {
  ScriptedRobot robot;
  robot.fault_at_frame = 400;
  const ProtocolResult r = run_protocol(TrialProtocol{}, gait_preset("thesis-gen002"), robot);
  EXPECT_EQ(r.end, TrialEndReason::kRobotFault);
  EXPECT_EQ(r.reason, "scripted fault");
  EXPECT_EQ(r.end_lap, 1);
  EXPECT_EQ(r.frames, 399);
  EXPECT_EQ(robot.stops, 1);
  EXPECT_FALSE(r.speed_cm_s);
}

// An accelerometer turned 90° from standing for fall_hold_s is a fall in the lap.
TEST(TrialProtocol, HeldTiltIsAFall) {
  ScriptedRobot robot;
  robot.tip_at_frame = 375;  // 3.0 s
  const ProtocolResult r = run_protocol(TrialProtocol{}, gait_preset("thesis-gen002"), robot);
  EXPECT_EQ(r.end, TrialEndReason::kFell);
  EXPECT_NE(r.reason.find("fell in lap 1"), std::string::npos) << r.reason;
  EXPECT_NEAR(r.robot_time_s, 3.256, 1e-9);  // the first frame 0.25 s after 3.0 s
  EXPECT_EQ(robot.stops, 1);
}

// A robot that never reaches the box ends at the lap's time limit.
TEST(TrialProtocol, LapWithoutBoxTimesOut) {
  ScriptedRobot robot;
  robot.speed_m_s = 0.0;
  TrialProtocol protocol;
  protocol.lap_time_limit_s = 2.0;
  const ProtocolResult r = run_protocol(protocol, gait_preset("thesis-gen002"), robot);
  EXPECT_EQ(r.end, TrialEndReason::kTimeout);
  EXPECT_EQ(r.reason, "lap 1: no box within 2 s");
}

// A robot that has seen the boxes turns closed loop: whether it yaws at 0.6 or 1.5 times the
// commanded rate, its turn ends with the box centred within the aim tolerance, the yaw between
// pi - 0.05 and that plus one frame's yaw. A robot that sees no box turns by dead reckoning:
// its turn takes as many frames whatever it really yaws, and at 0.6 times the commanded rate
// it is left short of pi.
TEST(TrialProtocol, SeeingRobotTurnsUntilAimedBlindRobotByDeadReckoning) {
  const TrialProtocol protocol;
  const GaitGenes genes = gait_preset("thesis-gen002");
  // the commanded yaw per frame at full amplitude: 0.2 rad per cycle at 2.451 cycles per s
  const double commanded_rad = protocol.turn_rad_per_cycle * genes[Gene::kStepsPerSecond] * kFrameS;
  const auto turn_frames = [](const ProtocolResult& r) {
    double from_s = 0.0;
    for (const ProtocolEvent& e : r.events) {
      if (e.what == "turn") from_s = e.time_s;
      if (e.what == "settle" && from_s > 0.0) return std::lround((e.time_s - from_s) / kFrameS);
    }
    return -1L;
  };
  for (double scale : {0.6, 1.5}) {
    ScriptedRobot seeing = turning_robot(scale * commanded_rad, true);
    const ProtocolResult r = run_protocol(protocol, genes, seeing);
    ASSERT_EQ(r.end, TrialEndReason::kCompleted) << r.reason;
    ASSERT_EQ(seeing.turned_rad.size(), 1u);
    const double aimed_from_rad = std::numbers::pi - protocol.turn_aim_tolerance_rad;
    EXPECT_GE(seeing.turned_rad[0], aimed_from_rad) << "scale " << scale;
    EXPECT_LE(seeing.turned_rad[0], aimed_from_rad + seeing.yaw_per_turn_frame_rad + 1e-12)
        << "scale " << scale;
  }
  ScriptedRobot slow = turning_robot(0.6 * commanded_rad, false);
  ScriptedRobot fast = turning_robot(1.5 * commanded_rad, false);
  const ProtocolResult slow_r = run_protocol(protocol, genes, slow);
  const ProtocolResult fast_r = run_protocol(protocol, genes, fast);
  ASSERT_EQ(slow_r.end, TrialEndReason::kCompleted) << slow_r.reason;
  EXPECT_EQ(turn_frames(slow_r), turn_frames(fast_r));
  EXPECT_GT(turn_frames(slow_r), 0);
  ASSERT_EQ(slow.turned_rad.size(), 1u);
  EXPECT_LT(slow.turned_rad[0], 0.65 * std::numbers::pi);
}

// A protocol without vision ignores the bearings a seeing robot reads: the robot slowed to 0.6
// times the commanded yaw turns by dead reckoning, for as many frames as a blind robot, and is
// left short of pi as that one is; with vision the same robot turns on until aimed.
TEST(TrialProtocol, ProtocolWithoutVisionWalksASeeingRobotAsABlindOne) {
  TrialProtocol without_vision;
  without_vision.vision = false;
  const GaitGenes genes = gait_preset("thesis-gen002");
  const double commanded_rad =
      without_vision.turn_rad_per_cycle * genes[Gene::kStepsPerSecond] * kFrameS;
  ScriptedRobot seeing = turning_robot(0.6 * commanded_rad, true);
  ScriptedRobot blind = turning_robot(0.6 * commanded_rad, false);
  const ProtocolResult seeing_r = run_protocol(without_vision, genes, seeing);
  const ProtocolResult blind_r = run_protocol(without_vision, genes, blind);
  ASSERT_EQ(seeing_r.end, TrialEndReason::kCompleted) << seeing_r.reason;
  EXPECT_EQ(seeing_r.frames, blind_r.frames);
  ASSERT_EQ(seeing.turned_rad.size(), 1u);
  EXPECT_EQ(seeing.turned_rad[0], blind.turned_rad.at(0));
  EXPECT_LT(seeing.turned_rad[0], 0.65 * std::numbers::pi);
  ScriptedRobot aimed = turning_robot(0.6 * commanded_rad, true);
  ASSERT_EQ(run_protocol(TrialProtocol{}, genes, aimed).end, TrialEndReason::kCompleted);
  EXPECT_GE(aimed.turned_rad.at(0), std::numbers::pi - TrialProtocol{}.turn_aim_tolerance_rad);
}

// A seeing robot whose turn never centres the box ends at the turn's time limit, as the real
// robot does, instead of setting off aimed past it.
TEST(TrialProtocol, SeeingRobotThatCannotAimTimesOutInItsTurn) {
  ScriptedRobot robot = turning_robot(1e-4, true);  // 2.5 rad in the 20 s limit
  const ProtocolResult r = run_protocol(TrialProtocol{}, gait_preset("thesis-gen002"), robot);
  EXPECT_EQ(r.end, TrialEndReason::kTimeout);
  EXPECT_EQ(r.reason, "turn before lap 2: not done within 20 s");
  EXPECT_EQ(r.lap_times_s.size(), 1u);
}

// Settings that cannot make a trial are refused before the robot moves.
TEST(TrialProtocol, RejectsBadSettings) {
  ScriptedRobot robot;
  TrialProtocol p;
  p.laps = 0;
  EXPECT_THROW(run_protocol(p, gait_preset("default"), robot), std::invalid_argument);
  p = {};
  p.stand_s = 0.5;  // shorter than its blend
  EXPECT_THROW(run_protocol(p, gait_preset("default"), robot), std::invalid_argument);
  p = {};
  p.course.box_gap_m = 0.5;
  EXPECT_THROW(run_protocol(p, gait_preset("default"), robot), std::invalid_argument);
}

// A numerical fault of the robot (the simulation's NaN or runaway motion) ends the run as a
// blow-up, not as a robot fault, and the robot is stopped.
TEST(TrialProtocol, NumericalFaultEndsRunAsBlowUp) {
  ScriptedRobot robot;
  robot.fault_at_frame = 400;
  robot.numerical_fault = true;
  const ProtocolResult r = run_protocol(TrialProtocol{}, gait_preset("thesis-gen002"), robot);
  EXPECT_EQ(r.end, TrialEndReason::kBlewUp);
  EXPECT_EQ(r.reason, "scripted fault");
  EXPECT_EQ(r.frames, 399);
  EXPECT_EQ(robot.stops, 1);
}

// Every end reason's name parses back to it; an unknown name is refused naming it and the
// known ones.
TEST(TrialProtocol, EndReasonNamesRoundTripAndUnknownNamesAreRefused) {
  for (TrialEndReason reason :
       {TrialEndReason::kCompleted, TrialEndReason::kFell, TrialEndReason::kTimeout,
        TrialEndReason::kBlewUp, TrialEndReason::kRobotFault, TrialEndReason::kInterrupted,
        TrialEndReason::kBadReading}) {
    EXPECT_EQ(parse_trial_end_reason(trial_end_reason_name(reason)), reason)
        << trial_end_reason_name(reason);
  }
  EXPECT_EQ(trial_end_reason_name(TrialEndReason::kBlewUp), "blew-up");
  try {
    parse_trial_end_reason("tripped");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'tripped'"), std::string::npos) << what;
    EXPECT_NE(what.find("completed, fell, timeout, blew-up"), std::string::npos) << what;
  }
}

}  // namespace

}  // namespace wearlab::aibo

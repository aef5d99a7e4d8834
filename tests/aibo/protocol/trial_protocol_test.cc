#include "aibo/protocol/trial_protocol.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wearlab::aibo {
namespace {

constexpr double kFrameS = 0.008;

// A scripted robot on the course: it walks at a constant speed in walk frames, stands still
// otherwise, faces about when its turn is over, and reads its chest distance to the box
// ahead from the course geometry. It may fault or tip over at a given frame.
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
    if (c.phase == TrialPhase::kSettle && last_phase_ == TrialPhase::kTurn) heading_ = -heading_;
    last_phase_ = c.phase;
    return readings();
  }
  void stop(bool) override { ++stops; }

  double speed_m_s = 0.25;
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
    return r;
  }
  long frames_ = 0;
  double x_m_ = 0.0;
  double heading_ = 1.0;
  TrialPhase last_phase_ = TrialPhase::kStand;
};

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

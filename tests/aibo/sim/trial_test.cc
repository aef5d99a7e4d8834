#include "aibo/sim/trial.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "aibo/validation/lap_log.h"
#include "io/csv.h"

#include "sim_test_support.h"

namespace wearlab::aibo {
namespace {

const SimulatedRobotModel& robot() {
  return testing::shipped_robot();
}

GaitGenes genes_of(const LapLogRow& row) {
  GeneVector values;
  for (int g = 0; g < kGeneCount; ++g) values[g] = row.genes[g];
  return GaitGenes(values);
}

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// a short course (one lap of 1.0 - 0.2 - 0.25 - 0.109 = 0.441 m) for tests that do not need
// the full trial
TrialProtocol short_protocol() {
  TrialProtocol p;
  p.laps = 1;
  p.course.box_gap_m = 1.0;
  return p;
}

// Every gait of the thesis's lap log walks both laps of the course without falling, at a speed
// in the 20-50 cm/s sanity band, forward: the lateral drift stays under 5 % of the distance
// walked, and the body walks at least the laps' distances.
TEST(Trial, ThesisLogGaitsWalkBothLapsForwardWithinTheSanityBand) {
  const LapLog log =
      read_lap_log(std::filesystem::path(WEARLAB_DATA_DIR) / "data" / "thesis" / "thesis_laps.csv");
  ASSERT_EQ(log.rows.size(), 4u);
  for (const LapLogRow& row : log.rows) {
    wear::ServoBank bank(robot().servo_table());
    const TrialResult r =
        run_trial(robot(), genes_of(row), TrialProtocol{}, TrialConditions{}, bank);
    EXPECT_EQ(trial_end_reason_name(r.end_reason), "completed") << row.trial_id;
    EXPECT_FALSE(r.fell()) << row.trial_id;
    EXPECT_EQ(r.laps_completed, 2) << row.trial_id;
    EXPECT_GT(r.speed_cm_s, 20.0) << row.trial_id;
    EXPECT_LT(r.speed_cm_s, 50.0) << row.trial_id;
    ASSERT_EQ(r.lap_distances_m.size(), 2u) << row.trial_id;
    EXPECT_GT(r.distance_m, r.lap_distances_m[0] + r.lap_distances_m[1] - 0.01) << row.trial_id;
    EXPECT_LT(r.lateral_drift_m, 0.05 * r.distance_m) << row.trial_id;
    EXPECT_EQ(r.unreachable_targets, 0) << row.trial_id;
  }
}

// Two runs of the same trial (fresh banks, same genes and conditions) write byte-identical
// traces.
TEST(Trial, SameTrialTwiceGivesIdenticalTraceBytes) {
  const std::filesystem::path dir = std::filesystem::path(WEARLAB_TEST_TMP);
  std::filesystem::create_directories(dir);
  TrialConditions conditions;
  conditions.start_yaw_rad = 0.01;
  conditions.friction_scale = 0.97;
  std::string bytes[2];
  for (int run = 0; run < 2; ++run) {
    wear::ServoBank bank(robot().servo_table());
    std::vector<TraceFrame> trace;
    run_trial(robot(), gait_preset("thesis-gen002"), short_protocol(), conditions, bank,
              WearFeedback::kOn, &trace);
    ASSERT_GT(trace.size(), 100u);
    const std::filesystem::path path = dir / ("trial_determinism_" + std::to_string(run) + ".csv");
    write_trace_csv(path, trace);
    bytes[run] = file_bytes(path);
  }
  ASSERT_FALSE(bytes[0].empty());
  EXPECT_TRUE(bytes[0] == bytes[1]);
}

// Every row of a trace CSV has one field per header column, and the header names the paw,
// centre-of-mass and phase columns that analyses read by name; the phase field is the phase's
// number (0 stand, 1 walk, 2 settle, 3 turn).
TEST(Trial, TraceCsvRowsMatchTheirHeader) {
  const std::filesystem::path path = std::filesystem::path(WEARLAB_TEST_TMP) / "trace_columns.csv";
  std::filesystem::create_directories(path.parent_path());
  wear::ServoBank bank(robot().servo_table());
  std::vector<TraceFrame> trace;
  run_trial(robot(), gait_preset("thesis-gen002"), short_protocol(), TrialConditions{}, bank,
            WearFeedback::kOn, &trace);
  write_trace_csv(path, trace);
  const std::vector<io::CsvRecord> records =
      io::read_csv_file(path, io::LineBreaksInFields::kRefused);
  ASSERT_FALSE(records.empty());
  const std::vector<std::string>& header = records.front().fields;
  for (const char* name :
       {"paw_LF_stance", "paw_RH_x_m", "paw_LH_force_n", "paw_RF_slip_m", "com_z_m", "phase"}) {
    EXPECT_NE(std::find(header.begin(), header.end(), name), header.end()) << name;
  }
  EXPECT_EQ(header.back(), "phase");
  std::size_t rows = 0;
  for (std::size_t r = 1; r < records.size(); ++r) {
    ++rows;
    const std::vector<std::string>& fields = records[r].fields;
    ASSERT_EQ(fields.size(), header.size()) << "row " << rows;
    const std::string& phase = fields.back();
    EXPECT_TRUE(phase == "0" || phase == "1" || phase == "2" || phase == "3") << phase;
  }
  EXPECT_EQ(rows, trace.size());
}

// The trace's life used per servo never decreases from frame to frame and ends at the life
// used the trial reports for that servo.
TEST(Trial, TraceLifeUsedGrowsToTheServosLifeUsed) {
  wear::ServoBank bank(robot().servo_table());
  std::vector<TraceFrame> trace;
  const TrialResult r = run_trial(robot(), gait_preset("thesis-gen002"), short_protocol(),
                                  TrialConditions{}, bank, WearFeedback::kOn, &trace);
  ASSERT_GT(trace.size(), 100u);
  ASSERT_EQ(r.servos.size(), 12u);
  for (int s = 0; s < wear::kServoCount; ++s) {
    for (std::size_t k = 1; k < trace.size(); ++k) {
      ASSERT_GE(trace[k].life_used[s], trace[k - 1].life_used[s])
          << "servo " << s << " frame " << k;
    }
    EXPECT_GT(trace.back().life_used[s], 0.0) << "servo " << s;
    EXPECT_DOUBLE_EQ(trace.back().life_used[s], r.servos[s].life_used) << "servo " << s;
  }
}

// The trace's per-servo torque-limited shares average to the trial's clipped share, and its
// commanded height, less the body's, averages over the walking frames to the walk sag.
TEST(Trial, TraceLimitedSharesAndCommandedHeightAgreeWithThePlausibility) {
  wear::ServoBank bank(robot().servo_table());
  std::vector<TraceFrame> trace;
  const TrialResult r = run_trial(robot(), gait_preset("thesis-gen002"), short_protocol(),
                                  TrialConditions{}, bank, WearFeedback::kOn, &trace);
  ASSERT_GT(trace.size(), 100u);
  double limited = 0.0;
  double sag_m = 0.0;
  int walking = 0;
  for (const TraceFrame& f : trace) {
    for (double share : f.torque_limited_share) limited += share;
    EXPECT_NEAR(f.commanded_height_m, 0.5 * (0.09805 + 0.118087), 1e-12);  // (g01 + g02) / 2
    EXPECT_NEAR(std::sin(f.commanded_pitch_rad), (0.118087 - 0.09805) / 0.130, 1e-12);
    if (f.phase != TrialPhase::kWalk && f.phase != TrialPhase::kTurn) continue;
    sag_m += f.commanded_height_m - f.base_pose[2];
    ++walking;
  }
  EXPECT_GT(r.torque_limited_share, 0.0);
  EXPECT_NEAR(limited / double(trace.size() * wear::kServoCount), r.torque_limited_share, 1e-12);
  ASSERT_GT(walking, 0);
  EXPECT_NEAR(1000.0 * sag_m / walking, r.plausibility.walk_sag_mm, 1e-9);
}

// The lap ends when the simulated chest ray reads the box at the stop distance: the body has
// then walked the course's lap distance (plus the 3 confirming frames and the stop blend, a
// few centimetres at walking speed), and the lap's distance is the geometry's.
TEST(Trial, ChestRayEndsTheLapAtTheCourseDistance) {
  const TrialProtocol protocol = short_protocol();
  wear::ServoBank bank(robot().servo_table());
  std::vector<TraceFrame> trace;
  const TrialResult r = run_trial(robot(), gait_preset("thesis-gen002"), protocol,
                                  TrialConditions{}, bank, WearFeedback::kOn, &trace);
  ASSERT_EQ(trial_end_reason_name(r.end_reason), "completed");
  ASSERT_EQ(r.lap_distances_m.size(), 1u);
  EXPECT_DOUBLE_EQ(r.lap_distances_m[0], lap_distance_m(protocol.course, 1));
  const double walked_x = trace.back().base_pose[0] - trace.front().base_pose[0];
  EXPECT_GT(walked_x, r.lap_distances_m[0] - 0.01);
  EXPECT_LT(walked_x, r.lap_distances_m[0] + 0.06);
  EXPECT_NEAR(r.speed_cm_s, 100.0 * r.lap_distances_m[0] / r.lap_times_s[0], 1e-9);
}

// a gait whose turn on the spot slips to under half its commanded yaw (one the default study
// walked: 0.2 rad per cycle at 2.18 Hz commands 0.44 rad/s)
GeneVector slipping_turn_gait() {
  GeneVector values;
  values << 99.478574, 121.481578, 15.309921, 6.390896, 11.154505, 3.153634, 54.218167, 27.957842,
      2.179272, 14.364574, 0.0, 8.517207, 24.937159, 112.950006, 115.620915, 107.436409, 113.966360,
      4.415186, 1.598577, 2.319242;
  return values;
}

// the body's heading in a trace frame, from the world's x axis [rad]
double yaw_rad(const TraceFrame& f) {
  const Eigen::Quaterniond q(f.base_pose[6], f.base_pose[3], f.base_pose[4], f.base_pose[5]);
  const Eigen::Vector3d heading = q * Eigen::Vector3d::UnitX();
  return std::atan2(heading.y(), heading.x());
}

// the body's yaw turned through the trace's turn frames [rad] and their duration [s]
struct TurnTaken {
  double turned_rad = 0.0;
  double turn_s = 0.0;
};

TurnTaken turn_taken(const std::vector<TraceFrame>& trace) {
  TurnTaken turn;
  for (std::size_t k = 1; k < trace.size(); ++k) {
    if (trace[k].phase != TrialPhase::kTurn) continue;
    turn.turned_rad +=
        std::remainder(yaw_rad(trace[k]) - yaw_rad(trace[k - 1]), 2.0 * std::numbers::pi);
    turn.turn_s += trace[k].time_s - trace[k - 1].time_s;
  }
  return turn;
}

// The slipping gait still turns until it faces the far box, as the real robot's driver does:
// the turn lasts more than twice its dead reckoning, the body turns within 0.2 rad of pi, and
// the second lap walks straight to the box.
TEST(Trial, ASlippingTurnStillEndsFacingTheFarBox) {
  const GeneVector values = slipping_turn_gait();
  TrialProtocol protocol = short_protocol();
  protocol.laps = 2;
  wear::ServoBank bank(robot().servo_table());
  std::vector<TraceFrame> trace;
  const TrialResult r = run_trial(robot(), GaitGenes(values), protocol, TrialConditions{}, bank,
                                  WearFeedback::kOn, &trace);
  ASSERT_EQ(trial_end_reason_name(r.end_reason), "completed");
  const TurnTaken turn = turn_taken(trace);
  const double reckoned_s = std::numbers::pi / (protocol.turn_rad_per_cycle * values[8]);
  EXPECT_GT(turn.turn_s, 2.0 * reckoned_s);
  EXPECT_NEAR(turn.turned_rad, std::numbers::pi, 0.2);
  EXPECT_LT(std::abs(r.lateral_drift_m), 0.1);
}

// The same slipping gait walked without vision (the driver's --no-vision, and a replay of a
// row logged so) turns by dead reckoning: its turn ends when the commanded yaw reaches pi,
// pi / (turn rate × cadence) plus half the start ramp (the smoothstep's mean is one half, so
// the ramped yaw lags the full rate's by half the ramp), and leaves the body short of pi, turned
// by what the slipping paws achieved.
TEST(Trial, WithoutVisionASlippingTurnEndsShortByDeadReckoning) {
  const GeneVector values = slipping_turn_gait();
  TrialProtocol protocol = short_protocol();
  protocol.laps = 2;
  protocol.vision = false;
  wear::ServoBank bank(robot().servo_table());
  std::vector<TraceFrame> trace;
  run_trial(robot(), GaitGenes(values), protocol, TrialConditions{}, bank, WearFeedback::kOn,
            &trace);
  const TurnTaken turn = turn_taken(trace);
  const double reckoned_s = std::numbers::pi / (protocol.turn_rad_per_cycle * values[8]);
  EXPECT_NEAR(turn.turn_s, reckoned_s + 0.5 * protocol.walk.start_ramp_s, 0.02);
  EXPECT_LT(turn.turned_rad, 0.6 * std::numbers::pi);
}

// the heading [rad] and position [m] of the body at the end of a blind one-lap trial on a
// long course, in the frame of its start turned by `start_yaw_rad`
Eigen::Vector3d blind_walk_end(double start_yaw_rad) {
  TrialProtocol protocol;
  protocol.laps = 1;
  protocol.course.box_gap_m = 30.0;
  protocol.lap_time_limit_s = 20.0;
  protocol.vision = false;
  TrialConditions conditions;
  conditions.start_yaw_rad = start_yaw_rad;
  wear::ServoBank bank(robot().servo_table());
  std::vector<TraceFrame> trace;
  run_trial(robot(), gait_preset("thesis-gen002"), protocol, conditions, bank, WearFeedback::kOn,
            &trace);
  const TraceFrame& f = trace.back();
  const Eigen::Vector2d at =
      Eigen::Rotation2Dd(-start_yaw_rad) * Eigen::Vector2d(f.base_pose[0], f.base_pose[1]);
  return {std::remainder(yaw_rad(f) - start_yaw_rad, 2.0 * std::numbers::pi), at.x(), at.y()};
}

// The simulated robot walks the same whichever way it faces the world's axes: a blind walk of
// 20 s started facing 0, 30° or -45° ends with the same heading change and at the same place in
// its start's frame (to 0.1 mrad and 0.1 mm; measured: to rounding). With Bullet's friction
// rows along the world's axes it did not: in 40 s the walk started at 0 turned 47° right, the
// one at 30° 12° left, each toward a diagonal of the axes.
TEST(Trial, AStartTurnedByAnyAngleWalksTheSamePath) {
  const Eigen::Vector3d straight = blind_walk_end(0.0);
  for (double start_yaw_rad : {std::numbers::pi / 6, -std::numbers::pi / 4}) {
    const Eigen::Vector3d turned = blind_walk_end(start_yaw_rad);
    EXPECT_NEAR(turned.x(), straight.x(), 1e-4) << start_yaw_rad;
    EXPECT_NEAR((turned.tail<2>() - straight.tail<2>()).norm(), 0.0, 1e-4) << start_yaw_rad;
  }
}

// The per-frame plausibility records agree with the trial's own account of clipped servo
// commands, and the realtime factor is measured.
TEST(Trial, PlausibilityAgreesWithTheTrialsAccount) {
  wear::ServoBank bank(robot().servo_table());
  const TrialResult r =
      run_trial(robot(), gait_preset("thesis-gen002"), short_protocol(), TrialConditions{}, bank);
  EXPECT_DOUBLE_EQ(r.plausibility.torque_limited_fraction, r.torque_limited_share);
  EXPECT_GT(r.plausibility.joint_speed_max_rad_s, 0.0);
  EXPECT_GT(r.plausibility.cost_of_transport, 0.0);
  EXPECT_GT(r.plausibility.stance_contact_fraction_min, 0.0);
  EXPECT_LE(r.plausibility.stance_contact_fraction_min, 1.0);
  EXPECT_GT(r.realtime_factor, 0.0);
}

// A robot that trots on the spot is stopped by the lap time limit, with no lap and speed 0.
TEST(Trial, LapTimeLimitEndsATrialThatDoesNotAdvance) {
  GeneVector values = gait_preset("thesis-gen002").values();
  values[gene_index(Gene::kMaximumForwardSpeed)] = 0.0;  // trotting on the spot
  TrialProtocol protocol = short_protocol();
  protocol.lap_time_limit_s = 2.0;
  wear::ServoBank bank(robot().servo_table());
  const TrialResult r = run_trial(robot(), GaitGenes(values), protocol, TrialConditions{}, bank);
  EXPECT_TRUE(r.timed_out());
  EXPECT_EQ(trial_end_reason_name(r.end_reason), "timeout");
  EXPECT_EQ(r.laps_completed, 0);
  EXPECT_EQ(r.speed_cm_s, 0.0);
}

// The coupling runs both ways: a bank whose windings start hot (123 °C, inside the servo
// table's 112.5-125 °C derating band) leaves the servos little torque, the trial
// reports the lower holding torque and more clipped commands and walks slower (or falls);
// and a fresh bank is heated and charged with energy by the walk.
TEST(Trial, HotServosLimitTheWalkAndTheWalkHeatsTheServos) {
  const GaitGenes genes = gait_preset("thesis-gen047");
  wear::ServoBank fresh(robot().servo_table());
  const double ambient_k = fresh.servo(0).winding_k;
  const TrialResult cool = run_trial(robot(), genes, short_protocol(), TrialConditions{}, fresh);
  for (int s = 0; s < wear::kServoCount; ++s) {
    EXPECT_GT(fresh.servo(s).winding_k, ambient_k) << s;
    EXPECT_GT(fresh.servo(s).electrical_energy_j, 0.0) << s;
  }
  EXPECT_GT(cool.energy_j, 0.0);

  wear::ServoBankState state = wear::ServoBank(robot().servo_table()).snapshot();
  for (wear::ServoState& s : state.servos) {
    s.winding_k = 273.15 + 123.0;
    s.housing_k = 273.15 + 110.0;
  }
  wear::ServoBank hot_bank(robot().servo_table(), state);
  const TrialResult hot = run_trial(robot(), genes, short_protocol(), TrialConditions{}, hot_bank);
  EXPECT_LT(hot.available_torque_min_nm, 0.5 * cool.available_torque_min_nm);
  EXPECT_GT(hot.torque_limited_share, cool.torque_limited_share);
  EXPECT_TRUE(hot.fell() || hot.timed_out() || hot.speed_cm_s < cool.speed_cm_s);
}

// A healthy trial raises no physics warning, and its result carries the world's (empty) record.
TEST(Trial, HealthyTrialRaisesNoWorldWarning) {
  wear::ServoBank bank(robot().servo_table());
  const TrialResult r =
      run_trial(robot(), gait_preset("thesis-gen002"), short_protocol(), TrialConditions{}, bank);
  EXPECT_EQ(r.world_warnings.total(), 0);
  EXPECT_FALSE(r.blew_up());
}

// A start offset that is not finite is bad input, refused before the first step with the
// world's message, rather than a trial of NaNs.
TEST(Trial, NonFiniteStartIsRefusedBeforeAnyStep) {
  TrialConditions conditions;
  conditions.start_offset_m = std::numeric_limits<double>::quiet_NaN();
  wear::ServoBank bank(robot().servo_table());
  try {
    run_trial(robot(), gait_preset("thesis-gen002"), short_protocol(), conditions, bank);
    FAIL() << "a NaN start offset was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
}

// A fall is a result, not an exception: a robot started on its side (80° roll) is reported as
// fallen before any lap, with no speed.
TEST(Trial, TippedStartIsReportedAsAFall) {
  TrialConditions conditions;
  conditions.start_roll_rad = 80.0 * std::numbers::pi / 180.0;
  wear::ServoBank bank(robot().servo_table());
  TrialResult r;
  ASSERT_NO_THROW(
      r = run_trial(robot(), gait_preset("thesis-gen002"), TrialProtocol{}, conditions, bank));
  EXPECT_TRUE(r.fell());
  EXPECT_FALSE(r.blew_up());
  EXPECT_EQ(trial_end_reason_name(r.end_reason), "fell");
  EXPECT_EQ(r.fell_in_lap, 0);
  EXPECT_EQ(r.laps_completed, 0);
  EXPECT_EQ(r.speed_cm_s, 0.0);
  // the fall runs on for a second after it is detected, so its impacts reach the servos'
  // damage accounts as walking's loads do (gear wear integrates every load; the tooth-fatigue
  // count only cycles above the endurance strength, which a fall need not reach)
  EXPECT_GE(r.sim_time_s, 1.0);
  EXPECT_LT(r.sim_time_s, 2.0);
  double wear = 0.0;
  double peak_nm = 0.0;
  for (const ServoTrialSummary& s : r.servos) {
    wear = std::max(wear, s.life_gear_wear);
    peak_nm = std::max(peak_nm, s.peak_torque_nm);
    EXPECT_GE(s.life_gear_fatigue, 0.0) << s.joint;
  }
  EXPECT_GT(wear, 0.0);
  EXPECT_GT(peak_nm, 0.0);
}

// mean |joint angle − target| over a trace [rad]
double tracking_error_rad(const std::vector<TraceFrame>& trace) {
  double sum = 0.0;
  for (const TraceFrame& f : trace) {
    for (int s = 0; s < wear::kServoCount; ++s) sum += std::abs(f.joint_rad[s] - f.target_rad[s]);
  }
  return sum / (12.0 * static_cast<double>(trace.size()));
}

// Wear feeds back into the walk: a robot at the end of its gear wear life (backlash three
// times new, friction twice) tracks its joint targets measurably worse than a new one, by more
// than the spread between two new robots under different seeded trial conditions.
TEST(Trial, WornGearsWalkMeasurablyDifferently) {
  const GaitGenes genes = gait_preset("thesis-gen002");
  const auto walk = [&](double gear_wear, std::uint64_t seed) {
    wear::ServoBankState state = wear::ServoBank(robot().servo_table()).snapshot();
    for (wear::ServoState& s : state.servos) s.damage.gear_wear = gear_wear;
    wear::ServoBank bank(robot().servo_table(), state);
    deal::Rng rng(seed);
    const TrialConditions conditions = draw_conditions(TrialNoise{}, 1, rng);
    std::vector<TraceFrame> trace;
    run_trial(robot(), genes, short_protocol(), conditions, bank, WearFeedback::kOn, &trace);
    return tracking_error_rad(trace);
  };
  const double new_a = walk(0.0, 1);
  const double new_b = walk(0.0, 2);
  const double worn = walk(1.0, 1);
  const double noise = std::abs(new_a - new_b);
  EXPECT_GT(worn - new_a, 3.0 * noise) << "new " << new_a << " / " << new_b << ", worn " << worn;
  EXPECT_GT(worn, 1.1 * new_a);
}

// The trace carries the plausibility's slip frame by frame: summing each paw's traced slip over
// its intended stances of walk and turn frames, from each stance's second frame, gives
// slip_per_stance_mm_max; and the trace names the protocol's phases in their order (the trial
// ends when the last settle has brought the robot to its stand).
TEST(Trial, TracedSlipSumsToThePlausibilitySlip) {
  wear::ServoBank bank(robot().servo_table());
  std::vector<TraceFrame> trace;
  TrialProtocol protocol = short_protocol();
  protocol.laps = 2;
  const TrialResult r = run_trial(robot(), gait_preset("thesis-gen047"), protocol,
                                  TrialConditions{}, bank, WearFeedback::kOn, &trace);
  double largest_m = 0.0;
  for (int leg = 0; leg < kLegCount; ++leg) {
    double stance_m = 0.0;
    bool in_stance = false;
    for (const TraceFrame& f : trace) {
      const bool walking = f.phase == TrialPhase::kWalk || f.phase == TrialPhase::kTurn;
      if (!(walking && f.paw_stance[leg])) {
        in_stance = false;
        continue;
      }
      if (!in_stance) stance_m = 0.0;
      if (in_stance) stance_m += f.paw_slip_m[leg];
      in_stance = true;
      largest_m = std::max(largest_m, stance_m);
    }
  }
  EXPECT_GT(largest_m, 0.0);
  EXPECT_NEAR(1000.0 * largest_m, r.plausibility.slip_per_stance_mm_max, 1e-9);
  std::vector<TrialPhase> phases;
  for (const TraceFrame& f : trace) {
    if (phases.empty() || phases.back() != f.phase) phases.push_back(f.phase);
  }
  const std::vector<TrialPhase> expected = {
      TrialPhase::kStand,  TrialPhase::kWalk, TrialPhase::kSettle, TrialPhase::kTurn,
      TrialPhase::kSettle, TrialPhase::kWalk, TrialPhase::kSettle};
  EXPECT_EQ(phases, expected);
}

// About a fixed horizontal line on the flat ground only gravity and the ground's normal forces
// have a moment (friction acts in the ground's plane), so frame by frame the robot's angular
// momentum about the line, from the trace's centre of mass, its velocity and the momentum about
// it, changes by gravity's angular impulse plus the paws' and other links' normal impulses at
// their pressure centres (Euler's law; bench/tip_budget.py rests on it)
TEST(Trial, AngularMomentumAboutAGroundLineChangesByTheExternalMoments) {
  wear::ServoBank bank(robot().servo_table());
  std::vector<TraceFrame> trace;
  run_trial(robot(), gait_preset("thesis-gen095"), short_protocol(), TrialConditions{}, bank,
            WearFeedback::kOn, &trace);
  const double mass_kg = robot().robot().total_mass_kg();
  const Eigen::Vector3d gravity(0.0, 0.0, -9.81);
  const Eigen::Vector3d p(0.3, 0.02, 0.0);  // a point of the line, on the ground [m]
  const Eigen::Vector3d u = Eigen::Vector3d(1.0, 0.9, 0.0).normalized();
  const auto vec = [](const std::array<double, 3>& a) { return Eigen::Vector3d(a[0], a[1], a[2]); };
  const auto momentum = [&](const TraceFrame& f) {
    return u.dot(vec(f.angular_momentum_kg_m2_s) +
                 mass_kg * (vec(f.com_m) - p).cross(vec(f.com_velocity_m_s)));
  };
  const auto gravity_moment = [&](const TraceFrame& f) {
    return u.dot((vec(f.com_m) - p).cross(mass_kg * gravity));
  };
  double change_sq = 0.0;
  double residual_sq = 0.0;
  double ground_sq = 0.0;
  for (std::size_t k = 1; k < trace.size(); ++k) {
    const TraceFrame& a = trace[k - 1];
    const TraceFrame& b = trace[k];
    if (a.time_s < 1.0) continue;  // standing still at first: every term near zero
    double ground = 0.0;
    for (int slot = 0; slot <= kLegCount; ++slot) {
      const auto& c = b.ground_pressure_centre_m[slot];
      const Eigen::Vector3d impulse(0.0, 0.0, b.ground_impulse_n_s[slot]);
      ground += u.dot((Eigen::Vector3d(c[0], c[1], 0.0) - p).cross(impulse));
    }
    const double gravity_part =
        0.5 * (b.time_s - a.time_s) * (gravity_moment(a) + gravity_moment(b));
    const double change = momentum(b) - momentum(a);
    change_sq += change * change;
    ground_sq += ground * ground;
    residual_sq += std::pow(change - gravity_part - ground, 2);
  }
  ASSERT_GT(change_sq, 0.0);
  EXPECT_GT(ground_sq, 0.25 * change_sq);  // the ground's moments are a large part of it
  EXPECT_LT(std::sqrt(residual_sq / change_sq), 0.03);  // measured 0.009
}

// On flat ground gravity and the normal forces are vertical, so frame by frame the ground's
// friction impulses on the paws and the other links are the robot's whole change of horizontal
// momentum (Newton's second law; bench/grip_budget.py rests on it)
TEST(Trial, FrictionImpulsesAreTheChangeOfHorizontalMomentum) {
  wear::ServoBank bank(robot().servo_table());
  std::vector<TraceFrame> trace;
  run_trial(robot(), gait_preset("thesis-gen002"), short_protocol(), TrialConditions{}, bank,
            WearFeedback::kOn, &trace);
  const double mass_kg = robot().robot().total_mass_kg();
  double change_sq = 0.0;
  double residual_sq = 0.0;
  for (std::size_t k = 1; k < trace.size(); ++k) {
    const TraceFrame& a = trace[k - 1];
    const TraceFrame& b = trace[k];
    for (int axis = 0; axis < 2; ++axis) {
      double friction_n_s = 0.0;
      for (int slot = 0; slot <= kLegCount; ++slot)
        friction_n_s += b.ground_friction_n_s[slot][axis];
      const double change = mass_kg * (b.com_velocity_m_s[static_cast<std::size_t>(axis)] -
                                       a.com_velocity_m_s[static_cast<std::size_t>(axis)]);
      change_sq += change * change;
      residual_sq += std::pow(change - friction_n_s, 2);
    }
  }
  ASSERT_GT(change_sq, 0.0);
  EXPECT_LT(std::sqrt(residual_sq / change_sq), 0.01);  // measured 0.0025
}

// The friction sweep, explained (docs/simulated-robot.md, "Grip against drag"): the hind paws
// drag through much of their swing, and a dragged paw slides under Coulomb friction, mu times
// its normal force, against the walk. More grip therefore brakes the robot harder: from
// mu 0.4 to 1.0 the dragged hind paws' backward impulse grows by more than the stance paws'
// forward push can follow, and thesis-gen002 walks slower.
TEST(Trial, MoreGripBrakesTheDraggedHindPawsAndSlowsTheWalk) {
  struct Sweep {
    double speed_cm_s = 0.0;
    double hind_swing_n_s = 0.0;  // forward friction impulse on dragged hind swing paws
    double coulomb_error = 0.0;   // largest | |f| / N - mu | over sliding swing frames
  };
  const double nominal_mu = robot().world_settings(1.0).ground_friction;
  const auto walk = [&](double friction_scale) {
    TrialConditions conditions;
    conditions.friction_scale = friction_scale;
    wear::ServoBank bank(robot().servo_table());
    std::vector<TraceFrame> trace;
    const TrialResult r = run_trial(robot(), gait_preset("thesis-gen002"), short_protocol(),
                                    conditions, bank, WearFeedback::kOn, &trace);
    Sweep s;
    s.speed_cm_s = r.true_speed_cm_s;
    const double mu = nominal_mu * friction_scale;
    for (const TraceFrame& f : trace) {
      if (f.phase != TrialPhase::kWalk) continue;
      const Eigen::Quaterniond o(f.base_pose[6], f.base_pose[3], f.base_pose[4], f.base_pose[5]);
      const Eigen::Vector2d heading = (o * Eigen::Vector3d::UnitX()).head<2>().normalized();
      for (int leg = 0; leg < kLegCount; ++leg) {
        if (f.paw_stance[leg] || !f.paw_contact[leg]) continue;
        const Eigen::Vector2d friction(f.ground_friction_n_s[leg][0],
                                       f.ground_friction_n_s[leg][1]);
        if (leg >= 2) s.hind_swing_n_s += friction.dot(heading);
        const double normal = f.ground_impulse_n_s[leg];
        if (f.paw_slip_m[leg] > 1e-3 && normal > 4e-3) {
          s.coulomb_error = std::max(s.coulomb_error, std::abs(friction.norm() / normal - mu));
        }
      }
    }
    return s;
  };
  const Sweep slippery = walk(0.5);
  const Sweep grippy = walk(1.25);
  EXPECT_LT(slippery.coulomb_error, 0.01);  // measured 0.003
  EXPECT_LT(grippy.coulomb_error, 0.01);
  EXPECT_LT(slippery.hind_swing_n_s, 0.0);  // measured -0.90 and -3.21 N s
  EXPECT_LT(grippy.hind_swing_n_s, 1.5 * slippery.hind_swing_n_s);
  EXPECT_LT(grippy.speed_cm_s, slippery.speed_cm_s);  // measured 26.0 and 24.7 cm/s
}

// A trot stands on one diagonal, and the diagonal sweeps fore and aft under the centre of mass
// through each stance by about the stroke, so gravity tips the body about it toward the hind
// swing paw early in every stance (docs/simulated-robot.md, "Why its hind paws drag"). The
// tipping grows with the stroke: thesis-gen095 with its own 13.2 cm per cycle rolls more than
// 4 degrees and drags its hind paws through most of their swing; the same gait with a 3 cm
// stroke rolls under 2 degrees and carries them clear in most swing frames.
TEST(Trial, DiagonalTippingGrowsWithTheStroke) {
  const auto walk = [&](double stroke_cm) {
    GeneVector values = gait_preset("thesis-gen095").values();
    values[gene_index(Gene::kMaximumForwardSpeed)] = stroke_cm;
    TrialProtocol protocol = short_protocol();
    protocol.lap_time_limit_s = 8.0;
    wear::ServoBank bank(robot().servo_table());
    std::vector<TraceFrame> trace;
    const TrialResult r = run_trial(robot(), GaitGenes(values), protocol, TrialConditions{}, bank,
                                    WearFeedback::kOn, &trace);
    // |roll| through the steady walk: from 5 cm past the start to 35 cm (of the 44 cm lap)
    std::vector<double> roll_deg;
    for (const TraceFrame& f : trace) {
      if (f.base_pose[0] < 0.05 || f.base_pose[0] > 0.35) continue;
      const Eigen::Quaterniond o(f.base_pose[6], f.base_pose[3], f.base_pose[4], f.base_pose[5]);
      const Eigen::Vector3d up = o.toRotationMatrix().col(2);
      roll_deg.push_back(std::abs(std::atan2(up.y(), up.z())) * 180.0 / std::numbers::pi);
    }
    std::sort(roll_deg.begin(), roll_deg.end());
    const double roll_p95_deg = roll_deg.at(roll_deg.size() * 95 / 100);
    return std::pair(roll_p95_deg, r.plausibility.swing_contact_fraction_max);
  };
  const auto [long_roll_deg, long_swing] = walk(13.164);
  const auto [short_roll_deg, short_swing] = walk(3.0);
  EXPECT_GT(long_roll_deg, 4.0);
  EXPECT_GT(long_swing, 0.5);
  EXPECT_LT(short_roll_deg, 2.0);
  EXPECT_LT(short_swing, 0.3);
}

// Protocols that cannot be walked are rejected with the field's name.
TEST(Trial, InvalidProtocolIsRejected) {
  TrialProtocol p;
  p.laps = 0;
  wear::ServoBank bank(robot().servo_table());
  try {
    run_trial(robot(), gait_preset("default"), p, TrialConditions{}, bank);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("laps"), std::string::npos);
  }
  p = TrialProtocol{};
  p.course.box_gap_m = -1.0;
  EXPECT_THROW(run_trial(robot(), gait_preset("default"), p, TrialConditions{}, bank),
               std::invalid_argument);
}

// Trial conditions drawn from the same seed are equal, and their spreads are the noise's.
TEST(Trial, DrawnConditionsAreSeededAndBounded) {
  deal::Rng a(7);
  deal::Rng b(7);
  const TrialConditions x = draw_conditions(TrialNoise{}, 2, a);
  const TrialConditions y = draw_conditions(TrialNoise{}, 2, b);
  EXPECT_EQ(x.start_yaw_rad, y.start_yaw_rad);
  EXPECT_EQ(x.friction_scale, y.friction_scale);
  ASSERT_EQ(x.lap_time_noise_s.size(), 2u);
  EXPECT_EQ(x.lap_time_noise_s[1], y.lap_time_noise_s[1]);
  TrialNoise wide;
  wide.friction_sd_fraction = 10.0;
  for (int k = 0; k < 50; ++k) {
    const TrialConditions c = draw_conditions(wide, 2, a);
    EXPECT_GE(c.friction_scale, 0.5);
    EXPECT_LE(c.friction_scale, 1.5);
  }
}

// The servo law: the PD command is clipped to the motor's drive limit (and says so), and the
// gear friction opposes the motion, in full above kFrictionSpeedRadS and in proportion below.
TEST(Trial, CommandServoClipsToTheMotorAndSubtractsFriction) {
  physics::PdServo pd(30.0, 0.05, 5.0, 10.0);
  wear::TorqueLimits limits;
  limits.drive_nm = 1.0;
  limits.brake_nm = 2.0;
  // moving forward at 2 rad/s, far behind the target: drive limit, full friction
  ServoCommand c = command_servo(pd, limits, 1.0, 0.04, 1.0, 0.0, 0.0, 2.0);
  EXPECT_TRUE(c.limited);
  EXPECT_DOUBLE_EQ(c.motor_nm, 1.0);
  EXPECT_DOUBLE_EQ(c.joint_nm, 1.0 - 0.04);
  // moving forward, target behind: braking allowed up to the brake limit
  c = command_servo(pd, limits, 1.0, 0.04, -1.0, 0.0, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(c.motor_nm, -2.0);
  // slow, small error: unclipped PD, friction in proportion to speed
  c = command_servo(pd, limits, 1.0, 0.04, 0.01, 0.0, 0.0, 0.25);
  EXPECT_FALSE(c.limited);
  EXPECT_NEAR(c.motor_nm, 30.0 * 0.01 - 0.05 * 0.25, 1e-12);
  EXPECT_NEAR(c.joint_nm, c.motor_nm - 0.04 * 0.25 / kFrictionSpeedRadS, 1e-12);
  // a torque scale multiplies both limits
  c = command_servo(pd, limits, 0.5, 0.0, 1.0, 0.0, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(c.motor_nm, 0.5);
}

// A joint frame of 8 ms is 8 steps of 1 ms; a frame that is not a whole number of steps is
// refused, the message starting with the caller's name.
TEST(Trial, PhysicsStepsPerFrameAreWholeOrRefused) {
  EXPECT_EQ(physics_steps_per_frame(0.008, 0.001, "trial"), 8);
  EXPECT_EQ(physics_steps_per_frame(0.008, 0.008, "trial"), 1);
  try {
    physics_steps_per_frame(0.008, 0.003, "live simulation");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("live simulation: ", 0), 0u) << e.what();
  }
  EXPECT_THROW(physics_steps_per_frame(0.0005, 0.001, "trial"), std::invalid_argument);
}

// The gear friction is Coulomb above kFrictionSpeedRadS, proportional to speed below; the duty
// is the motor torque over the available torque, clipped to [-1, 1], 0 without torque.
TEST(Trial, GearFrictionAndDutyFollowTheirLaws) {
  EXPECT_DOUBLE_EQ(gear_friction_nm(0.04, 3.0 * kFrictionSpeedRadS), 0.04);
  EXPECT_DOUBLE_EQ(gear_friction_nm(0.04, -3.0 * kFrictionSpeedRadS), -0.04);
  EXPECT_NEAR(gear_friction_nm(0.04, 0.25 * kFrictionSpeedRadS), 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(servo_duty(0.5, 2.0), 0.25);
  EXPECT_DOUBLE_EQ(servo_duty(-3.0, 2.0), -1.0);
  EXPECT_DOUBLE_EQ(servo_duty(0.5, 0.0), 0.0);
}

}  // namespace
}  // namespace wearlab::aibo

#include "aibo/walk/walk_engine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wearlab::aibo {
namespace {

const std::vector<std::string> kThesisGaits = {"thesis-gen002", "thesis-gen047", "thesis-gen050",
                                               "thesis-gen095"};

int index_of(Leg leg) {
  return static_cast<int>(leg);
}

// body frame -> world (ground-aligned) frame: a nose-down pitch about body y
Eigen::Vector3d to_world(const WalkParameters& p, const Eigen::Vector3d& body_m) {
  const double c = std::cos(p.body_pitch_rad);
  const double s = std::sin(p.body_pitch_rad);
  return {c * body_m.x() + s * body_m.z(), body_m.y(),
          p.body_height_m - s * body_m.x() + c * body_m.z()};
}

double max_joint_step_rad(const JointTargets& a, const JointTargets& b) {
  double step = 0.0;
  const auto qa = a.as_array();
  const auto qb = b.as_array();
  for (std::size_t j = 0; j < qa.size(); ++j) step = std::max(step, std::abs(qa[j] - qb[j]));
  return step;
}

// Diagonal pairs move together and the two pairs are half a cycle apart.
TEST(WalkEngine, TrotPairsAreHalfACycleApart) {
  const WalkEngine engine(gait_preset("thesis-gen002"));
  for (double phase = 0.0; phase < 1.0; phase += 0.0625) {
    const double lf = engine.leg_phase(Leg::kLeftFront, phase);
    EXPECT_DOUBLE_EQ(engine.leg_phase(Leg::kRightHind, phase), lf);
    EXPECT_DOUBLE_EQ(engine.leg_phase(Leg::kLeftHind, phase),
                     engine.leg_phase(Leg::kRightFront, phase));
    const double gap = lf - engine.leg_phase(Leg::kRightFront, phase);
    EXPECT_NEAR(gap - std::floor(gap), 0.5, 1e-12);
  }
  WalkState state = engine.initial_state();
  for (int k = 0; k < 200; ++k) {
    const WalkFrame frame = engine.advance(state, 0.0);
    EXPECT_EQ(frame.in_stance[index_of(Leg::kLeftFront)],
              frame.in_stance[index_of(Leg::kRightHind)]);
    EXPECT_EQ(frame.in_stance[index_of(Leg::kRightFront)],
              frame.in_stance[index_of(Leg::kLeftHind)]);
    // with half the cycle in stance, exactly one pair is down (frames never hit a switch
    // exactly: 0.008 s * 2.451 Hz per frame)
    EXPECT_NE(frame.in_stance[index_of(Leg::kLeftFront)],
              frame.in_stance[index_of(Leg::kRightFront)]);
  }
}

// In the stand pose the forward kinematics of the targets puts every paw ball on the ground
// and the J1 axes at the genes' shoulder heights (g01 front, g02 back).
TEST(WalkEngine, StandPoseStandsOnTheGroundAtTheGenesHeights) {
  for (const std::string& name : kThesisGaits) {
    const WalkEngine engine(gait_preset(name));
    const WalkParameters& p = engine.parameters();
    const WalkFrame stand = engine.stand_frame();
    for (Leg leg : kAllLegs) {
      const int i = index_of(leg);
      EXPECT_TRUE(stand.reachable[i]) << name;
      const Eigen::Vector3d paw = to_world(p, paw_position_body(leg, stand.targets.legs[i]));
      EXPECT_NEAR(paw.z(), paw_radius_m(), 1e-9) << name << " leg " << i;
      const double hip_height_m = to_world(p, hip_position_body(leg)).z();
      const double gene_mm =
          gait_preset(name)[is_front(leg) ? Gene::kFrontShoulderHeight : Gene::kBackShoulderHeight];
      EXPECT_NEAR(hip_height_m, gene_mm * 1e-3, 1e-9) << name << " leg " << i;
    }
    // the initial state is the stand pose
    const WalkFrame first = engine.frame_at(engine.initial_state());
    EXPECT_EQ(first.targets.as_array(), stand.targets.as_array());
  }
}

// Walking starts from the stand pose without a jump: the stride ramps up smoothly and
// consecutive joint frames differ little, from the first frame on.
TEST(WalkEngine, TransitionFromStandIsSmooth) {
  const WalkEngine engine(gait_preset("thesis-gen002"));
  WalkState state = engine.initial_state();
  WalkFrame previous = engine.stand_frame();
  double previous_amplitude = 0.0;
  for (int k = 0; k < 250; ++k) {
    const WalkFrame frame = engine.advance(state, 0.0);
    EXPECT_GE(frame.amplitude, previous_amplitude);
    EXPECT_LT(frame.amplitude - previous_amplitude, 0.015);  // smoothstep slope <= 1.5 / 125 frames
    // at most 0.17 rad (about 21 rad/s) between frames, far below a discontinuity
    EXPECT_LT(max_joint_step_rad(previous.targets, frame.targets), 0.17) << k;
    if (k == 0) {
      EXPECT_LT(max_joint_step_rad(previous.targets, frame.targets), 1e-3);
    }
    previous = frame;
    previous_amplitude = frame.amplitude;
  }
  EXPECT_DOUBLE_EQ(previous.amplitude, 1.0);
}

// Joint targets are continuous from frame to frame for every thesis gait, with and without the
// carry overlap, and the servo-rate interpolation runs straight from one frame to the next.
TEST(WalkEngine, JointTargetsAreContinuousBetweenFrames) {
  for (double overlap : {0.0, 1.0}) {
    for (const std::string& name : kThesisGaits) {
      WalkOptions options;
      options.carry_overlap = overlap;
      const WalkEngine engine(gait_preset(name), options);
      WalkState state = engine.initial_state();
      WalkFrame previous = engine.stand_frame();
      for (int k = 0; k < 500; ++k) {
        const WalkFrame frame = engine.advance(state, 0.0);
        EXPECT_LT(max_joint_step_rad(previous.targets, frame.targets), 0.25) << name << " " << k;
        // eight 1 ms servo steps between the frames
        for (int sub = 0; sub <= 8; ++sub) {
          const JointTargets mid = interpolate_targets(previous.targets, frame.targets, sub / 8.0);
          const auto qa = previous.targets.as_array();
          const auto qb = frame.targets.as_array();
          const auto qm = mid.as_array();
          for (std::size_t j = 0; j < qm.size(); ++j) {
            EXPECT_NEAR(qm[j], qa[j] + (sub / 8.0) * (qb[j] - qa[j]), 1e-12);
          }
        }
        previous = frame;
      }
    }
  }
  JointTargets a;
  JointTargets b;
  b.legs[2].knee_rad = 1.0;
  EXPECT_DOUBLE_EQ(interpolate_targets(a, b, 0.25).legs[2].knee_rad, 0.25);
  EXPECT_DOUBLE_EQ(interpolate_targets(a, b, 1.5).legs[2].knee_rad, 1.0);
}

// Every stance paw moves backwards along the ground, relative to the body, at the commanded
// speed g09 * g10 times the stance edge's length (x4 - x1) / 100, and up or down at the slope
// of that edge ((y1 - y4) / 100 of the step height over the stance), so the body moves forward
// at that speed.
TEST(WalkEngine, StanceSpeedIsCommandedSpeedTimesStanceEdge) {
  for (const std::string& name : kThesisGaits) {
    const GaitGenes genes = gait_preset(name);
    const WalkEngine engine(genes);
    const WalkParameters& p = engine.parameters();
    const double commanded_m_s =
        genes[Gene::kStepsPerSecond] * genes[Gene::kMaximumForwardSpeed] / 100.0;
    const double edge = (genes[Gene::kBackLocusX4] - genes[Gene::kFrontLocusX1]) / 100.0;
    const double expected_m_s = commanded_m_s * edge;
    EXPECT_NEAR(p.commanded_speed_m_s, commanded_m_s, 1e-12) << name;
    EXPECT_NEAR(p.stance_speed_m_s, expected_m_s, 1e-12) << name;
    EXPECT_NEAR(p.cycle_period_s, 1.0 / genes[Gene::kStepsPerSecond], 1e-12);
    const double stance_s = 0.5 * p.cycle_period_s;
    const double slope = (genes[Gene::kFrontLocusY1] - genes[Gene::kBackLocusY4]) / 100.0;
    for (Leg leg : kAllLegs) {
      const FootLocus locus = engine.leg_locus(leg, 1.0, 0.0);
      const double step_height_m =
          is_front(leg) ? genes.front_step_height_m() : genes.back_step_height_m();
      const double dt_s = 0.01;
      const double dphase = dt_s / p.cycle_period_s;
      for (double phase = 0.05; phase + dphase < 0.45; phase += 0.1) {
        const Eigen::Vector3d v_body =
            (locus.position_m(phase + dphase) - locus.position_m(phase)) / dt_s;
        const Eigen::Vector3d v_world = to_world(p, v_body) - to_world(p, Eigen::Vector3d::Zero());
        EXPECT_NEAR(v_world.x(), -expected_m_s, 1e-9) << name;
        EXPECT_NEAR(v_world.y(), 0.0, 1e-12) << name;
        EXPECT_NEAR(v_world.z(), slope * step_height_m / stance_s, 1e-9) << name;
      }
      EXPECT_NEAR(locus.stance_speed_m_s(p.cycle_period_s), expected_m_s, 1e-12);
    }
    // the four thesis gaits ask for 30-45 cm/s (their edges are 111-116 % of the nominal stroke)
    EXPECT_GT(100.0 * p.stance_speed_m_s, 30.0) << name;
    EXPECT_LT(100.0 * p.stance_speed_m_s, 45.0) << name;
  }
}

// The locus of a leg is the rectangle of the genes with its corners moved by g11..g18, by
// hand for thesis-gen002's left front leg: the nominal stroke is 0.5 * 131.64 mm = 65.82 mm
// along the heading, the step height 32.088 mm along world up, and corner (x, y) % lies at
// (x - 57.0835) % of the stroke and (y - 6.6905) % of the step height from the mid-stance point
// (the middle of the stance edge P4-P1).
TEST(WalkEngine, LocusIsTheRectangleWithTheGenesCorners) {
  const WalkEngine engine(gait_preset("thesis-gen002"));
  const WalkParameters& p = engine.parameters();
  const FootLocus locus = engine.leg_locus(Leg::kLeftFront, 1.0, 0.0);
  const std::array<Eigen::Vector3d, 4> corners = locus.corner_positions_m();
  const double x_percent[4] = {0.230, 22.065, 117.120, 113.937};
  const double y_percent[4] = {6.711, 105.590, 106.340, 6.670};
  const Eigen::Vector3d centre = p.stance_centre_body_m[index_of(Leg::kLeftFront)];
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector3d expected = centre +
                                     (x_percent[c] - 57.0835) / 100.0 * 0.06582 * p.forward_body +
                                     (y_percent[c] - 6.6905) / 100.0 * 0.032088 * p.up_body;
    EXPECT_LT((corners[c] - expected).norm(), 1e-12) << "corner P" << c + 1;
  }
  // touchdown on P4, lift-off from P1
  EXPECT_LT((locus.position_m(0.0) - corners[3]).norm(), 1e-12);
  EXPECT_LT((locus.position_m(0.5) - corners[0]).norm(), 1e-12);
}

// Every gene, moved within its safe range (a quarter of the range away from thesis-gen002's
// value), changes the joint targets that the trial's walk (the default WalkEngine) produces.
TEST(WalkEngine, EveryGeneChangesTheJointTargets) {
  const GeneVector base = gait_preset("thesis-gen002").values();
  const auto walk = [](const GeneVector& values) {
    const WalkEngine engine{GaitGenes(values)};
    WalkState state = engine.initial_state();
    std::vector<std::array<double, 3 * kLegCount>> frames;
    for (int k = 0; k < 400; ++k) frames.push_back(engine.advance(state, 0.0).targets.as_array());
    return frames;
  };
  const auto reference = walk(base);
  for (int i = 0; i < kGeneCount; ++i) {
    const GeneInfo& info = gene_table()[i];
    const double quarter = 0.25 * (info.safe_upper - info.safe_lower);
    GeneVector values = base;
    values[i] = base[i] + quarter <= info.safe_upper ? base[i] + quarter : base[i] - quarter;
    ASSERT_TRUE(within_safe_range(GaitGenes(values))) << info.id;
    const auto moved = walk(values);
    double largest_rad = 0.0;
    for (std::size_t k = 0; k < moved.size(); ++k) {
      for (std::size_t j = 0; j < moved[k].size(); ++j) {
        largest_rad = std::max(largest_rad, std::abs(moved[k][j] - reference[k][j]));
      }
    }
    EXPECT_GT(largest_rad, 1e-3) << "gene " << info.id << " (" << info.name << ") moved from "
                                 << base[i] << " to " << values[i] << " " << info.unit
                                 << " leaves the joint targets unchanged (largest change "
                                 << largest_rad << " rad)";
  }
}

// Every joint target of every thesis gait (the trial's walk, ramp included, with steering) is
// reachable, within the joint limits, and puts the paw where the locus asks.
TEST(WalkEngine, ThesisGaitTargetsAreReachableAndWithinJointLimits) {
  {
    for (const std::string& name : kThesisGaits) {
      const WalkEngine engine(gait_preset(name));
      WalkState state = engine.initial_state();
      for (int k = 0; k < 600; ++k) {
        const double turn = k < 300 ? 0.0 : (k < 450 ? 0.1 : -0.1);
        const WalkFrame frame = engine.advance(state, turn);
        for (Leg leg : kAllLegs) {
          const int i = index_of(leg);
          ASSERT_TRUE(frame.reachable[i]) << name << " leg " << i << " frame " << k;
          EXPECT_TRUE(within_joint_limits(leg, frame.targets.legs[i])) << name;
          const Eigen::Vector3d paw = paw_position_body(leg, frame.targets.legs[i]);
          EXPECT_LT((paw - frame.paw_target_body_m[i]).norm(), 1e-6) << name;
        }
      }
      EXPECT_EQ(state.unreachable_solves, 0) << name;
      EXPECT_EQ(state.unreachable_frames, 0) << name;
      EXPECT_EQ(state.frames, 600);
    }
  }
}

// Each gene across its safe range (nine values from bound to bound, the other genes at
// thesis-gen002's values) still gives a walk whose every target is reachable: the safe ranges
// are walkable.
TEST(WalkEngine, EachGeneAcrossItsSafeRangeGivesAReachableWalk) {
  const GeneVector base = gait_preset("thesis-gen002").values();
  for (int i = 0; i < kGeneCount; ++i) {
    for (int step = 0; step <= 8; ++step) {
      const double bound = gene_table()[i].safe_lower +
                           step / 8.0 * (gene_table()[i].safe_upper - gene_table()[i].safe_lower);
      GeneVector values = base;
      values[i] = bound;
      const WalkEngine engine{GaitGenes(values)};
      WalkState state = engine.initial_state();
      for (int k = 0; k < 300; ++k) engine.advance(state, 0.0);
      EXPECT_EQ(state.unreachable_frames, 0) << gene_table()[i].id << " = " << bound;
      EXPECT_EQ(engine.stand_frame().unreachable_count, 0) << gene_table()[i].id << " = " << bound;
    }
  }
}

// A swing paw never comes nearer its hip than the folded leg reaches plus the margin; where
// the locus would, the lift is lowered and the frame says so.
TEST(WalkEngine, SwingLiftIsLoweredToTheLegsReach) {
  const WalkEngine engine(gait_preset("thesis-gen002"));
  const WalkParameters& p = engine.parameters();
  WalkState state = engine.initial_state();
  long limited = 0;
  for (int k = 0; k < 500; ++k) {
    const WalkFrame frame = engine.advance(state, 0.0);
    for (Leg leg : kAllLegs) {
      const int i = index_of(leg);
      const double distance_m = (frame.paw_target_body_m[i] - hip_position_body(leg)).norm();
      EXPECT_GE(distance_m, p.min_reach_m[i] + engine.options().reach_margin_m - 1e-12);
      if (frame.lift_limited[i]) {
        EXPECT_FALSE(frame.in_stance[i]);
        ++limited;
      }
    }
  }
  EXPECT_GT(limited, 0);
  EXPECT_GT(state.lift_limited_frames, 0);
  // the folded front leg reaches 77.8 mm (knee at its 122 deg limit)
  EXPECT_NEAR(p.min_reach_m[index_of(Leg::kLeftFront)], 0.0778, 0.0005);
}

// Steering shortens the stride on the inside of the turn and lengthens it outside; the stance
// paws' velocities then describe a body yaw of the commanded turn per cycle.
TEST(WalkEngine, SteeringTurnsWithADifferentialStride) {
  const WalkEngine engine(gait_preset("thesis-gen002"));
  const WalkParameters& p = engine.parameters();
  const double turn = 0.1;  // rad per cycle, to the left
  const FootLocus lf = engine.leg_locus(Leg::kLeftFront, 1.0, turn);
  const FootLocus rf = engine.leg_locus(Leg::kRightFront, 1.0, turn);
  const FootLocus lh = engine.leg_locus(Leg::kLeftHind, 1.0, turn);
  EXPECT_LT(lf.params().stroke_m.norm(), rf.params().stroke_m.norm());
  EXPECT_GT(lf.params().stroke_m.y(), 0.0);  // front paws swing to the left
  EXPECT_LT(lh.params().stroke_m.y(), 0.0);  // hind paws swing to the right
  // the stance displacement of a paw at ground point r is -duty * (D - turn * r_y, turn * r_x)
  for (Leg leg : kAllLegs) {
    const int i = index_of(leg);
    const FootLocus locus = engine.leg_locus(leg, 1.0, turn);
    const Eigen::Vector3d stroke_world =
        to_world(p, locus.params().stroke_m) - to_world(p, Eigen::Vector3d::Zero());
    const Eigen::Vector2d r = p.paw_ground_m[i];
    EXPECT_NEAR(stroke_world.x(), 0.5 * (p.advance_per_cycle_m - turn * r.y()), 1e-12);
    EXPECT_NEAR(stroke_world.y(), 0.5 * turn * r.x(), 1e-12);
    EXPECT_NEAR(stroke_world.z(), 0.0, 1e-12);
  }
  // yaw rate from the left/right stroke difference: turn per cycle
  const Eigen::Vector2d r_lf = p.paw_ground_m[index_of(Leg::kLeftFront)];
  const Eigen::Vector2d r_rf = p.paw_ground_m[index_of(Leg::kRightFront)];
  const double d_lf =
      (to_world(p, lf.params().stroke_m) - to_world(p, Eigen::Vector3d::Zero())).x();
  const double d_rf =
      (to_world(p, rf.params().stroke_m) - to_world(p, Eigen::Vector3d::Zero())).x();
  EXPECT_NEAR((d_rf - d_lf) / (0.5 * (r_lf.y() - r_rf.y())), turn, 1e-12);
}

// The heading correction is proportional, signed and bounded, and the applied turn follows the
// command at the slew limit.
TEST(WalkEngine, SteeringCommandIsBoundedAndSlewed) {
  const WalkEngine engine(gait_preset("thesis-gen002"));
  EXPECT_DOUBLE_EQ(engine.turn_for_heading_error(0.05, 1.5), 0.075);
  EXPECT_DOUBLE_EQ(engine.turn_for_heading_error(-0.05, 1.5), -0.075);
  EXPECT_DOUBLE_EQ(engine.turn_for_heading_error(1.0, 1.5), 0.2);
  EXPECT_DOUBLE_EQ(engine.turn_for_heading_error(std::nan(""), 1.5), 0.0);
  WalkState state = engine.initial_state();
  engine.advance(state, 5.0);
  EXPECT_NEAR(state.turn_rad_per_cycle, 1.0 * kJointFrameS, 1e-15);
  for (int k = 0; k < 100; ++k) engine.advance(state, 5.0);
  EXPECT_DOUBLE_EQ(state.turn_rad_per_cycle, 0.2);
}

// Targets outside the workspace are counted as data, not thrown: shoulders 200 mm high cannot
// reach the ground.
TEST(WalkEngine, UnreachableTargetsAreCountedNotThrown) {
  GeneVector values = gait_preset("thesis-gen002").values();
  values[gene_index(Gene::kFrontShoulderHeight)] = 180.0;
  values[gene_index(Gene::kBackShoulderHeight)] = 200.0;
  const WalkEngine engine{GaitGenes(values)};
  WalkState state = engine.initial_state();
  WalkFrame frame;
  EXPECT_NO_THROW(frame = engine.advance(state, 0.0));
  EXPECT_EQ(frame.unreachable_count, 4);
  for (int k = 0; k < 9; ++k) engine.advance(state, 0.0);
  EXPECT_EQ(state.unreachable_frames, 10);
  EXPECT_EQ(state.unreachable_solves, 40);
  EXPECT_EQ(engine.stand_frame().unreachable_count, 4);
}

// Genes the walk cannot run at all, and invalid options, are rejected at construction.
TEST(WalkEngine, ImpossibleGenesAndOptionsAreRejected) {
  GeneVector values = gait_preset("thesis-gen002").values();
  values[gene_index(Gene::kStepsPerSecond)] = 0.0;
  EXPECT_THROW(WalkEngine{GaitGenes(values)}, std::invalid_argument);
  values = gait_preset("thesis-gen002").values();
  values[gene_index(Gene::kBackShoulderHeight)] = 300.0;  // 200 mm above the front: pitch > 90 deg
  EXPECT_THROW(WalkEngine{GaitGenes(values)}, std::invalid_argument);
  values = gait_preset("thesis-gen002").values();
  values[gene_index(Gene::kBackForwardFactor)] = 0.0;
  EXPECT_THROW(WalkEngine{GaitGenes(values)}, std::invalid_argument);
  WalkOptions options;
  options.duty_factor = 1.0;
  EXPECT_THROW(WalkEngine(gait_preset("default"), options), std::invalid_argument);
  options = WalkOptions{};
  options.carry_overlap = 1.5;
  EXPECT_THROW(WalkEngine(gait_preset("default"), options), std::invalid_argument);
  options = WalkOptions{};
  options.carry_ramp = 0.0;
  EXPECT_THROW(WalkEngine(gait_preset("default"), options), std::invalid_argument);
}

// The walk is a pure function of genes, options and commands: two walks give equal frames.
TEST(WalkEngine, SameInputsGiveIdenticalFrames) {
  const WalkEngine a(gait_preset("thesis-gen095"));
  const WalkEngine b = a;
  WalkState sa = a.initial_state();
  WalkState sb = b.initial_state();
  for (int k = 0; k < 300; ++k) {
    const double turn = 0.1 * std::sin(0.05 * k);
    EXPECT_EQ(a.advance(sa, turn).targets.as_array(), b.advance(sb, turn).targets.as_array());
  }
}

}  // namespace
}  // namespace wearlab::aibo

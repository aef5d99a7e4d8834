#pragma once
/// The thesis's trial on the simulated ERS-7: two timed laps of 1.8 m, each after a short
/// untimed stretch so that timing starts at walking speed; speed = timed distance over timed
/// time, averaged over the laps, in cm/s. The robot keeps its heading by steering toward a far
/// beacon on the track's centre line. A fall or a lap over its time limit ends the trial; both
/// are results, with the distance covered.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "aibo/gait_genes.h"
#include "aibo/simulated_robot.h"
#include "aibo/walk_engine.h"
#include "deal/random.h"
#include "physics/pd_servo.h"
#include "wear/servo_bank.h"

namespace wearlab::aibo {

/// The trial's protocol (thesis §3.3.1: 1.8 m between the two end points, two laps).
struct TrialProtocol {
  int laps = 2;                       ///< timed laps
  double lap_distance_m = 1.8;        ///< timed distance of one lap [m]
  double run_up_m = 0.25;             ///< untimed walking before the first lap [m]
  double between_laps_m = 0.5;        ///< untimed walking between laps (the real robot turns there) [m]
  double stand_s = 0.5;               ///< settling in the stand pose before walking [s]
  double lap_time_limit_s = 30.0;     ///< a lap slower than this ends the trial [s]
  double beacon_distance_m = 20.0;    ///< distance of the far beacon ahead of the start [m]
  double steering_gain = 1.5;         ///< heading correction per rad of bearing error [-]
};

/// How this one trial differs from the nominal one (the study's noise model draws these).
struct TrialConditions {
  double start_yaw_rad = 0.0;          ///< initial heading error [rad]
  double start_roll_rad = 0.0;         ///< initial roll of the body about its heading (a tipped start) [rad]
  double start_offset_m = 0.0;         ///< initial lateral offset [m]
  double friction_scale = 1.0;         ///< multiplies paw–ground friction [-]
  std::vector<double> lap_time_noise_s;  ///< added to each measured lap time [s] (empty: none)
};

/// How real trials vary (the thesis's robot met noisy lap times, start poses and carpet):
/// standard deviations of the quantities `draw_conditions` draws.
struct TrialNoise {
  double lap_time_sd_s = 0.05;          ///< timing noise per lap [s]
  double start_yaw_sd_rad = 0.02;       ///< start heading spread [rad]
  double start_offset_sd_m = 0.005;     ///< lateral start offset spread [m]
  double friction_sd_fraction = 0.05;   ///< relative spread of paw–ground friction [-]
};

/// Draws one trial's conditions: normal deviates with the given spreads (friction scale
/// bounded to [0.5, 1.5]), one lap-time noise per lap, in a fixed order from `rng`.
TrialConditions draw_conditions(const TrialNoise& noise, int laps, deal::Rng& rng);

/// Per-servo outcome of a trial.
struct ServoTrialSummary {
  std::string joint;                 ///< URDF joint name (legLF1 ...)
  std::string joint_type;            ///< J1, J2 or J3
  double winding_peak_c = 0.0;       ///< peak winding temperature during the trial [°C]
  double housing_peak_c = 0.0;       ///< peak housing temperature during the trial [°C]
  double energy_j = 0.0;             ///< electrical energy drawn during the trial [J]
  double peak_torque_nm = 0.0;       ///< largest |joint torque| during the trial [N·m]
  double life_gear_wear = 0.0;       ///< cumulative life used, gear tooth wear [-]
  double life_gear_fatigue = 0.0;    ///< cumulative life used, tooth fatigue [-]
  double life_bearing = 0.0;         ///< cumulative life used, bearings [-]
  double life_brush = 0.0;           ///< cumulative life used, brushes/commutator [-]
  double life_insulation = 0.0;      ///< cumulative life used, winding insulation [-]
  double life_used = 0.0;            ///< largest of the above [-]
};

/// Everything a trial reports.
struct TrialResult {
  double speed_cm_s = 0.0;             ///< measured speed over completed laps (0 if none) [cm/s]
  double true_speed_cm_s = 0.0;        ///< same, without lap-time noise [cm/s]
  std::vector<double> lap_times_s;     ///< measured time of each completed lap [s]
  int laps_completed = 0;
  bool fell = false;
  int fell_in_lap = 0;                 ///< lap (1-based) the fall happened in; 0 = none/run-up
  bool timed_out = false;              ///< a lap exceeded the time limit
  bool blew_up = false;                ///< the physics produced NaN or runaway motion
  std::string end_reason;              ///< "completed", "fell", "timeout", "blew-up"
  double distance_m = 0.0;             ///< forward distance covered [m]
  double sim_time_s = 0.0;             ///< simulated time of the trial [s]
  double lateral_drift_m = 0.0;        ///< |lateral offset| at the end [m]
  double energy_j = 0.0;               ///< electrical energy of all servos [J]
  double mechanical_work_j = 0.0;      ///< ∫ Σ |τ·q̇| dt [J]
  int unreachable_targets = 0;         ///< walk frames with an unreachable paw target
  double torque_limited_share = 0.0;   ///< share of servo steps whose command the available torque clipped [-]
  double available_torque_min_nm = 0.0;  ///< smallest holding torque any servo had during the trial [N·m]
  int clamped_genes = 0;               ///< genes clamped to their safe range
  std::vector<ServoTrialSummary> servos;  ///< one per leg servo, URBI order
  double life_used_max = 0.0;          ///< largest life used over servos and mechanisms [-]
  double life_used_max_low = 0.0;      ///< the same with the band's least-damage parameters [-]
  double life_used_max_high = 0.0;     ///< the same with the band's most-damage parameters [-]
  double life_used_sum = 0.0;          ///< sum over servos of each servo's life used [-]
  double winding_peak_c = 0.0;         ///< hottest winding during the trial [°C]
};

/// One row of a trial trace (every 8 ms joint frame).
struct TraceFrame {
  double time_s = 0.0;
  std::array<double, 7> base_pose{};          ///< x, y, z [m], qx, qy, qz, qw
  std::array<double, 12> joint_rad{};          ///< measured joint angles [rad]
  std::array<double, 12> target_rad{};         ///< commanded joint angles [rad]
  std::array<double, 12> joint_speed_rad_s{};  ///< [rad/s]
  std::array<double, 12> torque_nm{};          ///< applied joint torque [N·m]
  std::array<double, 12> winding_c{};          ///< winding temperature [°C]
  std::array<bool, 4> paw_contact{};           ///< paw on the ground (LF, RF, LH, RH)
};

/// Lap timing along the track (the protocol's gates): a lap starts when the track position
/// crosses its start gate and ends when it crosses its end gate, each crossing time
/// interpolated linearly between two consecutive samples.
class LapTimer {
 public:
  /// Throws std::invalid_argument for an invalid protocol.
  explicit LapTimer(const TrialProtocol& protocol);
  /// Walking begins at `t_s` [s]: the first untimed segment starts.
  void start(double t_s);
  /// Feeds the track position `x_m` [m] (forward distance from the start) at time `t_s` [s];
  /// samples come in time order.
  void update(double t_s, double x_m);
  /// True while a lap is being timed.
  bool timing() const { return timing_; }
  /// Index of the lap being timed or approached (0-based; equals laps when done).
  int lap() const { return lap_; }
  /// True once every lap is complete.
  bool done() const { return lap_ >= static_cast<int>(lap_start_m_.size()); }
  /// Time since the current segment (an untimed stretch or a lap) began, at `t_s` [s].
  double segment_elapsed_s(double t_s) const { return t_s - segment_start_s_; }
  /// Times of the completed laps [s].
  const std::vector<double>& lap_times_s() const { return lap_times_s_; }

 private:
  std::vector<double> lap_start_m_;
  std::vector<double> lap_end_m_;
  std::vector<double> lap_times_s_;
  bool timing_ = false;
  int lap_ = 0;
  double segment_start_s_ = 0.0;
  double lap_start_s_ = 0.0;
  double t_prev_s_ = 0.0;
  double x_prev_m_ = 0.0;
};

/// The joint servo law of the trial (shared by the trial and the live simulation): the PD
/// command limited by what the motor can deliver at the joint's speed and temperature, less the
/// gear train's Coulomb friction (regularised below kFrictionSpeedRadS).
struct ServoCommand {
  double motor_nm = 0.0;    ///< torque the motor delivers (into the servo model) [N·m]
  double joint_nm = 0.0;    ///< torque on the joint: motor torque less gear friction [N·m]
  bool limited = false;     ///< the available torque clipped the PD command
};

/// Speed below which the gear friction is proportional to speed (a regularised Coulomb
/// friction, stable in the explicit 1 kHz loop; docs/simulated-robot.md) [rad/s].
inline constexpr double kFrictionSpeedRadS = 1.0;

/// The robot's start: standing in `engine`'s stand pose with its paws just above the ground,
/// the body at the genes' height and pitch, turned by the conditions' start yaw and roll and
/// offset sideways by their start offset.
physics::InitialState stand_start(const SimulatedRobotModel& robot, const WalkEngine& engine,
                                  const TrialConditions& conditions);

/// One servo's command for one physics step: the PD law of `pd` at the target and measured
/// state, clamped to the motor's drive/brake limits (times `torque_scale`), then the gear
/// friction `friction_nm` [N·m] subtracted against the joint speed.
/// @param[in] target_rad, target_rad_s  position [rad] and speed [rad/s] targets.
/// @param[in] position_rad, velocity_rad_s  measured joint state [rad], [rad/s].
ServoCommand servo_command(physics::PdServo& pd, const wear::TorqueLimits& limits,
                           double torque_scale, double friction_nm, double target_rad,
                           double target_rad_s, double position_rad, double velocity_rad_s);

/// Walks `genes` (clamped to their safe range first) through the protocol on a fresh physics
/// world built from `robot`, coupled both ways to the servo state `servos`: each physics step
/// the servos' available torque limits the joint servos, and each joint frame the joint
/// torques and speeds advance the servo model (heating and damage accumulate in place). With
/// `wear_feedback`, the backlash and friction grown from gear wear act on the joints; without,
/// those of a new servo. If `trace` is given, every joint frame is appended to it.
TrialResult run_trial(const SimulatedRobotModel& robot, const GaitGenes& genes,
                      const TrialProtocol& protocol, const TrialConditions& conditions,
                      wear::ServoBank& servos, bool wear_feedback = true,
                      std::vector<TraceFrame>* trace = nullptr);

/// Writes a trace as CSV (one row per frame; columns named with units).
void write_trace_csv(const std::filesystem::path& path, const std::vector<TraceFrame>& trace);

}  // namespace wearlab::aibo

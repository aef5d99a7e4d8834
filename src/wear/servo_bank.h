#pragma once
/// The twelve leg servos' mutable state (temperatures, damage, energy), advanced over control
/// intervals with piecewise-constant joint torque and speed by SUNDIALS CVODE (BDF, dense
/// linear solver, analytic Jacobian, root finding for the over-temperature protection).
///
/// One SUNDIALS context per bank and one small CVODE integrator per servo on that context;
/// no global state, so one bank per thread is safe. A bank is movable, not copyable: to
/// duplicate one, build a new bank from `snapshot()`. A moved-from bank may only be destroyed
/// or assigned to.
///
/// Example (one control interval, then a rest between trials):
/// @code
///   wear::ServoBank bank(wear::load_servo_table("robots/aibo_ers7/servos.toml"));
///   wear::PerServo<double> torque_nm{}, speed_rad_s{};
///   const double limit_nm = bank.available_torque_nm(0, speed_rad_s[0]);  // every physics step
///   bank.sample(0, delivered_nm, speed_rad_s[0]);                         // every physics step
///   bank.advance(0.008);                                                  // every 8 ms
///   bank.rest(60.0);
///   const double used = bank.life_used_max();
/// @endcode

#include <array>
#include <memory>
#include <optional>
#include <span>

#include "wear/damage.h"
#include "wear/motor.h"
#include "wear/rainflow.h"
#include "wear/servo_params.h"

namespace wearlab::wear {

/// Numerical trouble and protection events of one servo, counted as data.
struct ServoCounters {
  long derating_events = 0;          ///< upward crossings of derate_start_k
  long over_temperature_events = 0;  ///< upward crossings of winding_max_k
  long runaway_intervals = 0;        ///< intervals whose command has no finite steady temperature
  long solver_failures = 0;          ///< intervals CVODE could not integrate (state held)
  long bad_inputs = 0;               ///< intervals with a non-finite input (taken as zero)
};

/// Full state of one servo: everything needed to continue a run exactly.
struct ServoState {
  double winding_k = 0.0;            ///< winding temperature [K]
  double housing_k = 0.0;            ///< housing temperature [K]
  Damage damage;                     ///< life used by mechanism [-]
  double electrical_energy_j = 0.0;  ///< net electrical energy drawn from the supply [J]
  double heat_lost_j = 0.0;          ///< heat given to the ambient air [J]
  double work_j = 0.0;               ///< mechanical work delivered at the joint [J]
  double last_torque_nm = 0.0;       ///< delivered torque at the end of the last interval [N·m]
  RainflowCounter rainflow;          ///< rainflow residue of the delivered joint torque [N·m]
  /// Miner sums of the closed rainflow cycles, one per Band [-]; `damage.gear_fatigue*` add
  /// the residue counted as half cycles.
  std::array<double, kBandCount> fatigue_closed{};
  double peak_winding_k = 0.0;             ///< largest winding temperature since the last reset [K]
  std::optional<double> first_derating_s;  ///< bank time of the first derate crossing [s]
  std::optional<double> first_over_temperature_s;  ///< bank time of the first limit crossing [s]
  ServoCounters counters;
};

/// Full state of a bank (a value: save it, and build a bank from it to continue).
struct ServoBankState {
  double time_s = 0.0;     ///< bank time [s]
  double ambient_k = 0.0;  ///< ambient temperature [K]
  PerServo<ServoState> servos;
};

/// What a servo is doing at the end of the last interval (computed, not stored).
struct ServoReading {
  double command_nm = 0.0;           ///< torque commanded over the last interval [N·m]
  double torque_nm = 0.0;            ///< torque delivered (command clamped to the limit) [N·m]
  double speed_rad_s = 0.0;          ///< joint speed [rad/s]
  double current_a = 0.0;            ///< motor current [A]
  double copper_loss_w = 0.0;        ///< winding heat [W]
  double electrical_power_w = 0.0;   ///< drawn from the supply [W]
  double available_torque_nm = 0.0;  ///< drive torque limit at this speed [N·m]
  double derating = 1.0;             ///< over-temperature derating factor [-]
  bool runaway = false;              ///< the command's current has no finite steady temperature
};

/// Integration effort, summed over the servos (for benchmarks).
struct IntegratorStats {
  long steps = 0;    ///< CVODE steps
  long reinits = 0;  ///< CVodeReInit calls (input changes, roots, restores)
  long roots = 0;    ///< root returns
};

/// Solver tolerances (docs/servo-model.md §4 gives the reasoning).
struct ServoBankOptions {
  double relative_tolerance = 1e-8;       ///< [-]
  double temperature_tolerance_k = 1e-5;  ///< absolute, temperatures [K]
  double energy_tolerance_j = 1e-6;       ///< absolute, energy accounts [J]
  double damage_tolerance = 1e-12;        ///< absolute, life-used states [-]
};

/// Mutable state of the twelve leg servos of one run.
class ServoBank {
 public:
  /// A new robot: every servo at the table's ambient temperature, no damage, time 0.
  explicit ServoBank(ServoTable table, ServoBankOptions options = {});
  /// A robot that has already worked: continues from `state`.
  /// @throws std::invalid_argument if `state` holds non-finite or negative values.
  ServoBank(ServoTable table, const ServoBankState& state, ServoBankOptions options = {});
  ~ServoBank();
  ServoBank(ServoBank&&) noexcept;
  ServoBank& operator=(ServoBank&&) noexcept;
  ServoBank(const ServoBank&) = delete;
  ServoBank& operator=(const ServoBank&) = delete;

  /// The description the bank was built from.
  const ServoTable& table() const;
  /// Bank time [s].
  double time_s() const;
  /// Ambient temperature [K].
  double ambient_k() const;
  /// Sets the ambient temperature [K] from now on.
  void set_ambient_k(double ambient_k);

  /// Largest torque [N·m] servo `servo` can deliver in the direction of `joint_speed_rad_s`
  /// (or hold, at zero speed) at its present winding temperature: voltage and current limits
  /// and thermal derating. Cheap (no ODE solve); callable every physics step.
  double available_torque_nm(int servo, double joint_speed_rad_s) const;
  /// Drive and brake torque limits of servo `servo` at `joint_speed_rad_s` [rad/s].
  TorqueLimits torque_limits(int servo, double joint_speed_rad_s) const;

  /// Advances all servos by `dt_s` [s] with each servo's joint torque [N·m] and joint speed
  /// [rad/s] held constant (the interval's means; kServoCount values each, URBI order).
  /// `joint_torque_peak_nm`, if not empty, gives each servo's largest |torque| within the
  /// interval [N·m], so that short peaks (impacts) count in the fatigue sum.
  /// @throws std::invalid_argument for wrong span sizes or a non-positive or non-finite dt.
  void advance(double dt_s, std::span<const double> joint_torque_nm,
               std::span<const double> joint_speed_rad_s,
               std::span<const double> joint_torque_peak_nm = {});

  /// One physics step's delivered joint torque [N·m] and joint speed [rad/s] of servo
  /// `servo`: counted at once in the servo's rainflow (fatigue), and accumulated for the next
  /// `advance(dt_s)`, which integrates the interval with the samples' means (copper loss
  /// from I_rms², Archard wear from the mean |τ ω|, ...). A non-finite sample counts in
  /// `bad_inputs` and is taken as zero.
  /// @throws std::invalid_argument for a servo index outside 0..11.
  void sample(int servo, double joint_torque_nm, double joint_speed_rad_s);
  /// The same for a joint whose rotor inertia stands between motor and link: the motor's
  /// torque at the joint `motor_torque_nm` [N·m] sets the current (heat, brushes, energy);
  /// the torque the gear train passed to the link `gear_torque_nm` [N·m] (physics::World::
  /// joint_drive_torque) loads the teeth (rainflow fatigue, Archard wear) and the bearing.
  /// While the motor accelerates its own rotor, the teeth carry only the link's share.
  /// @throws std::invalid_argument for a servo index outside 0..11.
  void sample(int servo, double motor_torque_nm, double gear_torque_nm, double joint_speed_rad_s);
  /// Advances all servos by `dt_s` [s] over the samples given since the last advance; a
  /// servo without samples rests at zero load. Pending samples are not part of `snapshot()`:
  /// take snapshots between advances.
  /// @throws std::invalid_argument for a non-positive or non-finite dt.
  void advance(double dt_s);

  /// Zero load and zero speed for `duration_s` [s] (the motors cool). A rest of 0 s changes
  /// nothing (a study may ask for no rest between trials).
  /// @throws std::invalid_argument for a negative or non-finite duration.
  void rest(double duration_s);
  /// Rest at a new ambient temperature `ambient_k` [K].
  void rest(double duration_s, double ambient_k);

  /// State of servo `servo`.
  const ServoState& servo(int servo) const;
  /// Present currents, losses and limits of servo `servo`.
  ServoReading reading(int servo) const;
  /// Life used of servo `servo`: its largest mechanism [-].
  double life_used(int servo) const;
  /// Life used of servo `servo` with the parameters of band `band` [-].
  double life_used(int servo, Band band) const;
  /// Robot's life used: the largest over the servos [-].
  double life_used_max() const;
  /// Robot's life used with the parameters of band `band` [-].
  double life_used_max(Band band) const;
  /// Sum over the servos of their life used [-].
  double life_used_sum() const;
  /// Joint backlash of servo `servo` grown from its gear wear [rad].
  double backlash_rad(int servo) const;
  /// Joint Coulomb friction of servo `servo` grown from its gear wear [N·m].
  double friction_nm(int servo) const;
  /// Largest peak winding temperature over the servos since the last reset [K].
  double winding_peak_k() const;
  /// Starts the peak winding temperatures afresh from the present ones.
  void reset_peaks();

  /// The bank's full state.
  ServoBankState snapshot() const;
  /// Replaces the bank's state with `state`.
  /// @throws std::invalid_argument if `state` holds non-finite or negative values.
  void restore(const ServoBankState& state);

  /// Integration effort so far.
  IntegratorStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wearlab::wear

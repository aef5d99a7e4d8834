#include "wear/servo_bank.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sundials/sundials_context.hpp>

#include "wear/servo_ode.h"
#include "wear/thermal.h"
#include "wear/units.h"

namespace wearlab::wear {
namespace {

// an interval shorter than this after a root is finished with one explicit Euler step [s]
constexpr double kSliverS = 1e-9;
// intervals up to this long start with one step across the whole interval [s]
constexpr double kWholeIntervalStepS = 0.05;
// root returns within one interval beyond which the interval counts as a solver failure
constexpr int kMaxRootsPerInterval = 64;
// steps CVODE may take within one call (long rests)
constexpr long kMaxStepsPerCall = 100000;

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("CVODE setup failed in ") + what);
}

template <typename T>
T* check_ptr(T* ptr, const char* what) {
  if (ptr == nullptr) throw std::runtime_error(std::string("SUNDIALS allocation failed: ") + what);
  return ptr;
}

bool finite_state(const ServoState& s) {
  const double values[] = {s.winding_k,
                           s.housing_k,
                           s.damage.gear_wear,
                           s.damage.gear_fatigue,
                           s.damage.gear_fatigue_low,
                           s.damage.gear_fatigue_high,
                           s.damage.bearing,
                           s.damage.brush,
                           s.damage.insulation,
                           s.electrical_energy_j,
                           s.heat_lost_j,
                           s.work_j,
                           s.last_torque_nm,
                           s.peak_winding_k,
                           s.fatigue_closed[0],
                           s.fatigue_closed[1],
                           s.fatigue_closed[2]};
  const auto finite = [](double v) { return std::isfinite(v); };
  return std::all_of(std::begin(values), std::end(values), finite) &&
         std::all_of(s.rainflow.stack().begin(), s.rainflow.stack().end(), finite);
}

// physics-step samples of one servo within the current interval
struct SampleSums {
  long count = 0;
  double torque_nm = 0.0;    // sum [N·m]
  double speed_rad_s = 0.0;  // sum [rad/s]
  SampledLoad load;          // sums of the per-step loads
};

// one servo's integrator; lives inside Impl, so CVODE's user-data pointer stays valid on move
struct Servo {
  const ServoParams* params = nullptr;
  std::array<ToothFatigueCurve, kBandCount> fatigue;  // the S–N curve of each band
  std::array<double, kBandCount> strength_per_nm{};   // each curve's strength per N·m
  std::vector<double> residue_scratch;                // working copy of the residue
  ServoInputs inputs;
  ServoState state;
  SampleSums samples;
  void* cvode = nullptr;
  N_Vector y = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  bool needs_reinit = true;
  long steps_done = 0;  // steps of earlier CVodeReInit segments

  Servo() = default;
  Servo(const Servo&) = delete;
  Servo& operator=(const Servo&) = delete;
  ~Servo() {
    // the order of the SUNDIALS examples: vector, integrator, solver, matrix
    if (y != nullptr) N_VDestroy(y);
    if (cvode != nullptr) CVodeFree(&cvode);
    if (solver != nullptr) SUNLinSolFree(solver);
    if (matrix != nullptr) SUNMatDestroy(matrix);
  }

  std::span<double, kStateSize> values() {
    return std::span<double, kStateSize>(N_VGetArrayPointer(y), kStateSize);
  }

  // state -> CVODE vector
  void load() {
    auto v = values();
    v[kWindingK] = state.winding_k;
    v[kHousingK] = state.housing_k;
    v[kGearWearState] = state.damage.gear_wear;
    v[kBearingState] = state.damage.bearing;
    v[kBrushState] = state.damage.brush;
    v[kInsulationState] = state.damage.insulation;
    v[kElectricalEnergyJ] = state.electrical_energy_j;
    v[kHeatLostJ] = state.heat_lost_j;
    v[kWorkJ] = state.work_j;
  }

  // CVODE vector -> state
  void store() {
    auto v = values();
    state.winding_k = v[kWindingK];
    state.housing_k = v[kHousingK];
    state.damage.gear_wear = v[kGearWearState];
    state.damage.bearing = v[kBearingState];
    state.damage.brush = v[kBrushState];
    state.damage.insulation = v[kInsulationState];
    state.electrical_energy_j = v[kElectricalEnergyJ];
    state.heat_lost_j = v[kHeatLostJ];
    state.work_j = v[kWorkJ];
    state.peak_winding_k = std::max(state.peak_winding_k, state.winding_k);
  }
};

int rhs_callback(sunrealtype, N_Vector y, N_Vector ydot, void* user_data) {
  const auto* servo = static_cast<const Servo*>(user_data);
  const std::span<const double, kStateSize> in(N_VGetArrayPointer(y), kStateSize);
  const std::span<double, kStateSize> out(N_VGetArrayPointer(ydot), kStateSize);
  servo_derivative(*servo->params, servo->inputs, in, out);
  // a non-finite rate is recoverable: CVODE retries with a smaller step
  return std::all_of(out.begin(), out.end(), [](double v) { return std::isfinite(v); }) ? 0 : 1;
}

// the Newton matrix A = I − γ J from the analytic Jacobian, written in place (this spares
// CVODE's saved-Jacobian copy and scaling, which cost more than the Jacobian itself here)
int linear_system_callback(sunrealtype, N_Vector y, N_Vector, SUNMatrix a, booleantype,
                           booleantype* jacobian_current, sunrealtype gamma, void* user_data,
                           N_Vector, N_Vector, N_Vector) {
  const auto* servo = static_cast<const Servo*>(user_data);
  const std::span<const double, kStateSize> in(N_VGetArrayPointer(y), kStateSize);
  const std::span<double, kStateSize * kStateSize> out(SUNDenseMatrix_Data(a),
                                                       kStateSize * kStateSize);
  servo_jacobian(*servo->params, servo->inputs, in, out);
  for (double& entry : out) entry *= -gamma;
  for (int i = 0; i < kStateSize; ++i) out[i * kStateSize + i] += 1.0;
  *jacobian_current = SUNTRUE;
  return 0;
}

int roots_callback(sunrealtype, N_Vector y, sunrealtype* g, void* user_data) {
  const auto* servo = static_cast<const Servo*>(user_data);
  const std::span<const double, kStateSize> in(N_VGetArrayPointer(y), kStateSize);
  servo_roots(*servo->params, servo->inputs, in, std::span<double, kRootCount>(g, kRootCount));
  return 0;
}

// solver trouble is counted per servo, not printed
void silent_error_handler(int, const char*, const char*, char*, void*) {}

}  // namespace

struct ServoBank::Impl {
  // the context is declared first so that it is destroyed after every integrator on it
  sundials::Context context;
  ServoTable table;
  ServoBankOptions options;
  double time_s = 0.0;
  double ambient_k = 0.0;
  PerServo<Servo> servos;
  long reinits = 0;
  long roots = 0;

  Impl(ServoTable t, ServoBankOptions o) : table(std::move(t)), options(o) {
    for (int i = 0; i < kServoCount; ++i) create_integrator(i);
  }

  void create_integrator(int index) {
    Servo& s = servos[static_cast<std::size_t>(index)];
    s.params = &table.params(index);
    for (int b = 0; b < kBandCount; ++b) {
      const auto k = static_cast<std::size_t>(b);
      s.fatigue[k] = tooth_fatigue_curve(*s.params, static_cast<Band>(b));
      s.strength_per_nm[k] = s.fatigue[k].strength_per_nm();
    }
    s.y = check_ptr(N_VNew_Serial(kStateSize, context), "state vector");
    N_VConst(0.0, s.y);
    // fused vector operations: fewer calls per step (CVODE clones its vectors from this one)
    check(N_VEnableFusedOps_Serial(s.y, SUNTRUE), "N_VEnableFusedOps_Serial");
    s.cvode = check_ptr(CVodeCreate(CV_BDF, context), "CVODE");
    check(CVodeInit(s.cvode, rhs_callback, 0.0, s.y), "CVodeInit");

    // per-component absolute tolerances
    N_Vector abstol = check_ptr(N_VNew_Serial(kStateSize, context), "tolerance vector");
    const std::span<double, kStateSize> tol(N_VGetArrayPointer(abstol), kStateSize);
    tol[kWindingK] = tol[kHousingK] = options.temperature_tolerance_k;
    tol[kGearWearState] = tol[kBearingState] = tol[kBrushState] = tol[kInsulationState] =
        options.damage_tolerance;
    tol[kElectricalEnergyJ] = tol[kHeatLostJ] = tol[kWorkJ] = options.energy_tolerance_j;
    const int flag = CVodeSVtolerances(s.cvode, options.relative_tolerance, abstol);
    N_VDestroy(abstol);
    check(flag, "CVodeSVtolerances");

    check(CVodeSetUserData(s.cvode, &s), "CVodeSetUserData");
    s.matrix = check_ptr(SUNDenseMatrix(kStateSize, kStateSize, context), "dense matrix");
    s.solver = check_ptr(SUNLinSol_Dense(s.y, s.matrix, context), "dense solver");
    check(CVodeSetLinearSolver(s.cvode, s.solver, s.matrix), "CVodeSetLinearSolver");
    check(CVodeSetLinSysFn(s.cvode, linear_system_callback), "CVodeSetLinSysFn");
    check(CVodeRootInit(s.cvode, kRootCount, roots_callback), "CVodeRootInit");
    check(CVodeSetNoInactiveRootWarn(s.cvode), "CVodeSetNoInactiveRootWarn");
    check(CVodeSetErrHandlerFn(s.cvode, silent_error_handler, nullptr), "CVodeSetErrHandlerFn");
    check(CVodeSetMaxNumSteps(s.cvode, kMaxStepsPerCall), "CVodeSetMaxNumSteps");
  }

  void new_robot() {
    time_s = 0.0;
    ambient_k = table.ambient_k();
    for (Servo& s : servos) {
      s.state = ServoState{};
      s.state.winding_k = s.state.housing_k = s.state.peak_winding_k = ambient_k;
      s.inputs = ServoInputs{.ambient_k = ambient_k, .sampled = false, .load = {}};
      s.samples = SampleSums{};
      s.needs_reinit = true;
    }
  }

  // one torque value into the servo's rainflow count; closed cycles add to the Miner sums at
  // the present root (housing) temperature
  static void count_torque(Servo& s, double torque_nm) {
    const double root_c = s.state.housing_k - kZeroCelsiusK;
    s.state.rainflow.push(torque_nm, [&](const RainflowCycle& cycle) {
      for (int b = 0; b < kBandCount; ++b) {
        const auto k = static_cast<std::size_t>(b);
        s.state.fatigue_closed[k] +=
            cycle_damage(s.fatigue[k], s.strength_per_nm[k], cycle, root_c);
      }
    });
  }

  // the fatigue life used: closed cycles plus the residue counted as half cycles
  static void update_fatigue(Servo& s) {
    const double root_c = s.state.housing_k - kZeroCelsiusK;
    std::array<double, kBandCount> used = s.state.fatigue_closed;
    s.state.rainflow.for_each_residue_cycle(
        [&](const RainflowCycle& cycle) {
          for (int b = 0; b < kBandCount; ++b) {
            const auto k = static_cast<std::size_t>(b);
            used[k] += cycle_damage(s.fatigue[k], s.strength_per_nm[k], cycle, root_c);
          }
        },
        s.residue_scratch);
    // the residue's provisional half cycles cool with the root; the sum never falls
    Damage& d = s.state.damage;
    d.gear_fatigue_low = std::max(d.gear_fatigue_low, used[static_cast<std::size_t>(Band::kLow)]);
    d.gear_fatigue = std::max(d.gear_fatigue, used[static_cast<std::size_t>(Band::kNominal)]);
    d.gear_fatigue_high =
        std::max(d.gear_fatigue_high, used[static_cast<std::size_t>(Band::kHigh)]);
  }

  void sample(int index, double torque_nm, double gear_torque_nm, double speed_rad_s) {
    Servo& s = servos.at(static_cast<std::size_t>(index));
    if (!std::isfinite(torque_nm) || !std::isfinite(gear_torque_nm) ||
        !std::isfinite(speed_rad_s)) {
      ++s.state.counters.bad_inputs;
      torque_nm = gear_torque_nm = speed_rad_s = 0.0;
    }
    const SampledLoad load = sampled_load(*s.params, torque_nm, gear_torque_nm, speed_rad_s);
    SampleSums& sum = s.samples;
    ++sum.count;
    sum.torque_nm += torque_nm;
    sum.speed_rad_s += speed_rad_s;
    sum.load.current_sq_a2 += load.current_sq_a2;
    sum.load.housing_loss_w += load.housing_loss_w;
    sum.load.emf_power_w += load.emf_power_w;
    sum.load.work_w += load.work_w;
    sum.load.gear_wear_per_s += load.gear_wear_per_s;
    sum.load.bearing_per_s += load.bearing_per_s;
    sum.load.brush_per_s += load.brush_per_s;
    s.state.last_torque_nm = torque_nm;
    count_torque(s, gear_torque_nm);
  }

  // advances a servo over its samples' interval with their means as inputs
  void advance_sampled(int index, double t_end) {
    Servo& s = servos[static_cast<std::size_t>(index)];
    const SampleSums sum = s.samples;
    s.samples = SampleSums{};
    const double n = static_cast<double>(sum.count);
    ServoInputs inputs{.torque_nm = sum.torque_nm / n,
                       .speed_rad_s = sum.speed_rad_s / n,
                       .ambient_k = ambient_k,
                       .sampled = true,
                       .load = {}};
    inputs.load = SampledLoad{sum.load.current_sq_a2 / n,   sum.load.housing_loss_w / n,
                              sum.load.emf_power_w / n,     sum.load.work_w / n,
                              sum.load.gear_wear_per_s / n, sum.load.bearing_per_s / n,
                              sum.load.brush_per_s / n};
    if (std::sqrt(inputs.load.current_sq_a2) >= runaway_current_a(*s.params)) {
      ++s.state.counters.runaway_intervals;
    }
    integrate_interval(s, inputs, t_end);
    update_fatigue(s);
  }

  // integrates one servo over [time_s, t_end] under `inputs`; trouble is data
  void integrate_interval(Servo& s, const ServoInputs& inputs, double t_end) {
    const ServoState before = s.state;
    // the integrator is restarted only when the inputs change
    if (!(inputs == s.inputs)) {
      s.inputs = inputs;
      s.needs_reinit = true;
    }
    const bool ok = integrate(s, t_end);
    if (ok) s.store();
    if (!ok || !finite_state(s.state)) {
      // solver trouble is data: hold the state of the interval's start, count it
      s.state = before;
      ++s.state.counters.solver_failures;
      s.needs_reinit = true;
    }
  }

  void set_state(const ServoBankState& state) {
    if (!std::isfinite(state.time_s) || !(state.ambient_k > 0.0) ||
        !std::isfinite(state.ambient_k)) {
      throw std::invalid_argument(
          "servo bank state: time_s and ambient_k must be finite, "
          "ambient_k > 0 K");
    }
    for (int i = 0; i < kServoCount; ++i) {
      const ServoState& s = state.servos[static_cast<std::size_t>(i)];
      const Damage& d = s.damage;
      const bool ok = finite_state(s) && s.winding_k > 0.0 && s.housing_k > 0.0 &&
                      d.gear_wear >= 0.0 && d.gear_fatigue >= 0.0 && d.gear_fatigue_low >= 0.0 &&
                      d.gear_fatigue_high >= 0.0 && d.bearing >= 0.0 && d.brush >= 0.0 &&
                      d.insulation >= 0.0;
      if (!ok) {
        throw std::invalid_argument("servo bank state: servo " + std::string(kServoNames[i]) +
                                    ": expected finite values, temperatures > 0 K and "
                                    "damage >= 0");
      }
    }
    time_s = state.time_s;
    ambient_k = state.ambient_k;
    for (int i = 0; i < kServoCount; ++i) {
      Servo& s = servos[static_cast<std::size_t>(i)];
      s.state = state.servos[static_cast<std::size_t>(i)];
      s.inputs = ServoInputs{.ambient_k = ambient_k, .sampled = false, .load = {}};
      s.samples = SampleSums{};
      s.needs_reinit = true;
    }
  }

  void reinit(Servo& s, double t0, double t_end) {
    long steps = 0;
    CVodeGetNumSteps(s.cvode, &steps);
    s.steps_done += steps;
    s.load();
    check(CVodeReInit(s.cvode, t0, s.y), "CVodeReInit");
    // a short interval is nearly linear: try it in one step; let CVODE choose for long ones
    const double remaining = t_end - t0;
    CVodeSetInitStep(s.cvode, remaining <= kWholeIntervalStepS ? remaining : 0.0);
    s.needs_reinit = false;
    ++reinits;
  }

  // integrates one servo from time_s to t_end; returns false on solver failure
  bool integrate(Servo& s, double t_end) {
    double t = time_s;
    for (int root_returns = 0;; ++root_returns) {
      if (t_end - t < kSliverS * std::max(1.0, std::abs(t))) {
        // too short for CVODE: one explicit Euler step across the sliver
        std::array<double, kStateSize> rate{};
        const auto v = s.values();
        servo_derivative(*s.params, s.inputs, v, rate);
        for (int j = 0; j < kStateSize; ++j) v[j] += (t_end - t) * rate[j];
        s.needs_reinit = true;
        return true;
      }
      if (s.needs_reinit) reinit(s, t, t_end);
      CVodeSetStopTime(s.cvode, t_end);
      sunrealtype reached = t;
      const int flag = CVode(s.cvode, t_end, s.y, &reached, CV_NORMAL);
      if (flag < 0) return false;
      t = reached;
      if (flag != CV_ROOT_RETURN) return true;

      // a switch of the protection: record crossings, restart the integrator past the kink
      ++roots;
      std::array<int, kRootCount> found{};
      CVodeGetRootInfo(s.cvode, found.data());
      s.store();
      if (found[kRootDerateStart] > 0) {
        ++s.state.counters.derating_events;
        if (!s.state.first_derating_s) s.state.first_derating_s = t;
      }
      if (found[kRootWindingMax] > 0) {
        ++s.state.counters.over_temperature_events;
        if (!s.state.first_over_temperature_s) s.state.first_over_temperature_s = t;
      }
      if (root_returns + 1 >= kMaxRootsPerInterval) return false;
      s.needs_reinit = true;
    }
  }

  void advance_servo(int index, double t_end, double torque_nm, double speed_rad_s,
                     std::optional<double> peak_nm) {
    Servo& s = servos[static_cast<std::size_t>(index)];
    const ServoParams& p = *s.params;
    if (!std::isfinite(torque_nm) || !std::isfinite(speed_rad_s) ||
        (peak_nm && !std::isfinite(*peak_nm))) {
      ++s.state.counters.bad_inputs;
      torque_nm = speed_rad_s = 0.0;
      peak_nm.reset();
    }
    const ServoInputs inputs{.torque_nm = torque_nm,
                             .speed_rad_s = speed_rad_s,
                             .ambient_k = ambient_k,
                             .sampled = false,
                             .load = {}};

    // fatigue: the delivered torque at the interval's start, its peak, and at its end
    const double start_nm = delivered_torque(p, inputs, s.state.winding_k).torque_nm;
    count_torque(s, start_nm);
    if (peak_nm && std::abs(*peak_nm) > std::abs(start_nm)) {
      const bool negative = start_nm < 0.0 || (start_nm == 0.0 && torque_nm < 0.0);
      count_torque(s, negative ? -std::abs(*peak_nm) : std::abs(*peak_nm));
      count_torque(s, start_nm);
    }

    // a command whose current has no finite steady temperature
    const MotorPoint command = motor_point(p, s.state.winding_k, torque_nm, speed_rad_s);
    if (std::abs(command.current_a) >= runaway_current_a(p)) ++s.state.counters.runaway_intervals;

    integrate_interval(s, inputs, t_end);
    s.state.last_torque_nm = delivered_torque(p, inputs, s.state.winding_k).torque_nm;
    count_torque(s, s.state.last_torque_nm);
    update_fatigue(s);
  }
};

ServoBank::ServoBank(ServoTable table, ServoBankOptions options)
    : impl_(std::make_unique<Impl>(std::move(table), options)) {
  impl_->new_robot();
}

ServoBank::ServoBank(ServoTable table, const ServoBankState& state, ServoBankOptions options)
    : impl_(std::make_unique<Impl>(std::move(table), options)) {
  impl_->set_state(state);
}

ServoBank::~ServoBank() = default;
ServoBank::ServoBank(ServoBank&&) noexcept = default;
ServoBank& ServoBank::operator=(ServoBank&&) noexcept = default;

const ServoTable& ServoBank::table() const {
  return impl_->table;
}
double ServoBank::time_s() const {
  return impl_->time_s;
}
double ServoBank::ambient_k() const {
  return impl_->ambient_k;
}

void ServoBank::set_ambient_k(double ambient_k) {
  if (!std::isfinite(ambient_k) || ambient_k <= 0.0) {
    throw std::invalid_argument("servo bank: ambient_k = " + std::to_string(ambient_k) +
                                ": expected a finite temperature > 0 K");
  }
  impl_->ambient_k = ambient_k;
}

double ServoBank::available_torque_nm(int servo, double joint_speed_rad_s) const {
  return torque_limits(servo, joint_speed_rad_s).drive_nm;
}

TorqueLimits ServoBank::torque_limits(int servo, double joint_speed_rad_s) const {
  const Servo& s = impl_->servos.at(static_cast<std::size_t>(servo));
  return wear::torque_limits(*s.params, s.state.winding_k, joint_speed_rad_s);
}

void ServoBank::advance(double dt_s, std::span<const double> joint_torque_nm,
                        std::span<const double> joint_speed_rad_s,
                        std::span<const double> joint_torque_peak_nm) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) {
    throw std::invalid_argument("servo bank advance: dt_s = " + std::to_string(dt_s) +
                                ": expected a finite interval > 0 s");
  }
  const auto need = static_cast<std::size_t>(kServoCount);
  if (joint_torque_nm.size() != need || joint_speed_rad_s.size() != need ||
      (!joint_torque_peak_nm.empty() && joint_torque_peak_nm.size() != need)) {
    throw std::invalid_argument("servo bank advance: expected " + std::to_string(kServoCount) +
                                " torques, speeds (and peaks, if any), got " +
                                std::to_string(joint_torque_nm.size()) + ", " +
                                std::to_string(joint_speed_rad_s.size()) + ", " +
                                std::to_string(joint_torque_peak_nm.size()));
  }
  const double t_end = impl_->time_s + dt_s;
  for (int i = 0; i < kServoCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const std::optional<double> peak = joint_torque_peak_nm.empty()
                                           ? std::nullopt
                                           : std::optional<double>(joint_torque_peak_nm[k]);
    impl_->advance_servo(i, t_end, joint_torque_nm[k], joint_speed_rad_s[k], peak);
  }
  impl_->time_s = t_end;
}

void ServoBank::sample(int servo, double joint_torque_nm, double joint_speed_rad_s) {
  sample(servo, joint_torque_nm, joint_torque_nm, joint_speed_rad_s);
}

void ServoBank::sample(int servo, double motor_torque_nm, double gear_torque_nm,
                       double joint_speed_rad_s) {
  if (servo < 0 || servo >= kServoCount) {
    throw std::invalid_argument("servo bank sample: servo = " + std::to_string(servo) +
                                ": expected 0.." + std::to_string(kServoCount - 1));
  }
  impl_->sample(servo, motor_torque_nm, gear_torque_nm, joint_speed_rad_s);
}

void ServoBank::advance(double dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) {
    throw std::invalid_argument("servo bank advance: dt_s = " + std::to_string(dt_s) +
                                ": expected a finite interval > 0 s");
  }
  const double t_end = impl_->time_s + dt_s;
  for (int i = 0; i < kServoCount; ++i) {
    if (impl_->servos[static_cast<std::size_t>(i)].samples.count > 0) {
      impl_->advance_sampled(i, t_end);
    } else {
      impl_->advance_servo(i, t_end, 0.0, 0.0, std::nullopt);
    }
  }
  impl_->time_s = t_end;
}

void ServoBank::rest(double duration_s) {
  if (!std::isfinite(duration_s) || duration_s < 0.0) {
    throw std::invalid_argument("servo bank rest: duration_s = " + std::to_string(duration_s) +
                                ": expected a finite duration >= 0 s");
  }
  if (duration_s == 0.0) return;
  const PerServo<double> zero{};
  advance(duration_s, zero, zero);
}

void ServoBank::rest(double duration_s, double ambient_k) {
  set_ambient_k(ambient_k);
  rest(duration_s);
}

const ServoState& ServoBank::servo(int servo) const {
  return impl_->servos.at(static_cast<std::size_t>(servo)).state;
}

ServoReading ServoBank::reading(int servo) const {
  const Servo& s = impl_->servos.at(static_cast<std::size_t>(servo));
  const ServoParams& p = *s.params;
  const double winding_k = s.state.winding_k;
  const DeliveredTorque torque = delivered_torque(p, s.inputs, winding_k);
  const MotorPoint motor = motor_point(p, winding_k, torque.torque_nm, s.inputs.speed_rad_s);
  const MotorPoint command = motor_point(p, winding_k, s.inputs.torque_nm, s.inputs.speed_rad_s);
  ServoReading r;
  r.command_nm = s.inputs.torque_nm;
  r.torque_nm = torque.torque_nm;
  r.speed_rad_s = s.inputs.speed_rad_s;
  r.current_a = motor.current_a;
  r.copper_loss_w = motor.copper_loss_w;
  r.electrical_power_w = motor.electrical_power_w;
  r.available_torque_nm = wear::torque_limits(p, winding_k, s.inputs.speed_rad_s).drive_nm;
  r.derating = derating_factor(p, winding_k);
  r.runaway = std::abs(command.current_a) >= runaway_current_a(p);
  return r;
}

double ServoBank::life_used(int servo) const {
  return this->servo(servo).damage.life_used();
}

double ServoBank::life_used(int servo, Band band) const {
  const Servo& s = impl_->servos.at(static_cast<std::size_t>(servo));
  return banded_damage(*s.params, s.state.damage, band).life_used();
}

double ServoBank::life_used_max(Band band) const {
  double used = 0.0;
  for (int i = 0; i < kServoCount; ++i) used = std::max(used, life_used(i, band));
  return used;
}

double ServoBank::life_used_max() const {
  double used = 0.0;
  for (int i = 0; i < kServoCount; ++i) used = std::max(used, life_used(i));
  return used;
}

double ServoBank::life_used_sum() const {
  double used = 0.0;
  for (int i = 0; i < kServoCount; ++i) used += life_used(i);
  return used;
}

double ServoBank::backlash_rad(int servo) const {
  const Servo& s = impl_->servos.at(static_cast<std::size_t>(servo));
  return wear::backlash_rad(*s.params, s.state.damage.gear_wear);
}

double ServoBank::friction_nm(int servo) const {
  const Servo& s = impl_->servos.at(static_cast<std::size_t>(servo));
  return wear::friction_nm(*s.params, s.state.damage.gear_wear);
}

double ServoBank::winding_peak_k() const {
  double peak = 0.0;
  for (const Servo& s : impl_->servos) peak = std::max(peak, s.state.peak_winding_k);
  return peak;
}

void ServoBank::reset_peaks() {
  for (Servo& s : impl_->servos) s.state.peak_winding_k = s.state.winding_k;
}

ServoBankState ServoBank::snapshot() const {
  ServoBankState state;
  state.time_s = impl_->time_s;
  state.ambient_k = impl_->ambient_k;
  for (int i = 0; i < kServoCount; ++i) {
    state.servos[static_cast<std::size_t>(i)] = impl_->servos[static_cast<std::size_t>(i)].state;
  }
  return state;
}

void ServoBank::restore(const ServoBankState& state) {
  impl_->set_state(state);
}

IntegratorStats ServoBank::stats() const {
  IntegratorStats stats;
  for (const Servo& s : impl_->servos) {
    long steps = 0;
    CVodeGetNumSteps(s.cvode, &steps);
    stats.steps += s.steps_done + steps;
  }
  stats.reinits = impl_->reinits;
  stats.roots = impl_->roots;
  return stats;
}

}  // namespace wearlab::wear

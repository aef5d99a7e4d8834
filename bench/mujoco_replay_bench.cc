// The speed target of the simulated trial, side by side in one process: MuJoCo (Debian's 2.2.2)
// replaying the same ERS-7 URDF and the same joint targets at 1 kHz, against the full two-lap
// trial of thesis-gen002 (protocol and walk engine, servo model, Bullet). Steps per CPU second
// of each, and the ratio trial / MuJoCo (target: >= 1).
//
//   cmake --build build --target mujoco_replay_bench && build/bench/mujoco_replay_bench
//
// The targets are recorded from one traced trial (bench/trial_replay.h): each physics step's
// target is the trial's linear interpolation between its 8 ms joint frames, so MuJoCo sees the
// same command stream the trial's servos saw. Both replays (MuJoCo and Bullet) drive each joint
// with the trial's PID law (PdServo::command_nm of SimulatedRobotModel::make_servos, position
// and speed targets, the new motor's stall torque as bound), without the motor model. The
// MuJoCo model is MuJoCo's own import of the URDF (visual meshes discarded: every collider of
// the ERS-7 model is a primitive), saved as MJCF and completed with what a URDF cannot say: a
// free root joint, a floor, one torque (motor) actuator per leg joint, each leg joint's
// reflected rotor inertia as joint armature (SimulatedRobotModel::armature_kg_m2, the inertia
// of the trial's rotor rows), the trial's time step and paw friction. Only paws, lower legs,
// body and head collide, and only with the floor (the trial's world has no self collision).
// Everything else is MuJoCo's default (Euler, Newton solver, pyramidal cones). A second MuJoCo
// model follows issue 9's wording literally: plain position actuators (the law's kp, its kd as
// joint damping, its torque bound as force range), without armature and without the law.

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "aibo/sim/simulated_robot.h"
#include "aibo/sim/trial.h"
#include "physics/pd_servo.h"
#include "trial_replay.h"
#include "wear/servo_bank.h"
#include "wear/servo_params.h"

namespace {

using namespace wearlab;
namespace fs = std::filesystem;

const fs::path kRobotDir = fs::path(WEARLAB_DATA_DIR) / "robots" / "aibo_ers7";

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// how the MuJoCo robot's joints are driven
enum class Actuation {
  // the trial's PID law as torque (motor) actuators, each joint with its reflected rotor inertia
  // as armature: the same geared actuator as the trial's
  kTrialLaw,
  // issue 9's wording: plain position actuators (kp of the trial's law, the law's kd as joint
  // damping, force range of the law's bound), no armature and no law in front of them
  kPosition,
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path.string() + ": cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

ModelPtr load_xml(const fs::path& path) {
  std::array<char, 1000> error{};
  ModelPtr model(mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size())));
  if (!model) throw std::invalid_argument(path.string() + ": MuJoCo: " + error.data());
  return model;
}

// the value of attribute `key` in one line of MJCF ("" when absent)
std::string attribute(const std::string& line, const std::string& key) {
  const std::string start = key + "=\"";
  const std::size_t at = line.find(start);
  if (at == std::string::npos) return "";
  const std::size_t begin = at + start.size();
  return line.substr(begin, line.find('"', begin) - begin);
}

// links that may touch the ground (the collision set: paws, lower legs, body, head)
bool collides_with_ground(const std::string& link) {
  return link == "body" || link == "head" || link.rfind("paw", 0) == 0 ||
         (link.rfind("leg", 0) == 0 && link.find("3_link") != std::string::npos);
}

// a number for MJCF, without std::to_string's six fixed decimals (armatures are ~1e-4)
std::string number_text(double v) {
  std::ostringstream out;
  out << std::setprecision(10) << v;
  return out.str();
}

// one actuator per leg servo (URBI order), its force bounded as the trial's servo law: a torque
// actuator the law drives, or a position actuator with the law's kp
std::string actuators_mjcf(const aibo::SimulatedRobotModel& robot, Actuation actuation) {
  const std::vector<physics::PdServo> pd = robot.make_servos();
  std::ostringstream out;
  out << "  <actuator>\n";
  for (int s = 0; s < wear::kServoCount; ++s) {
    const std::string name(wear::kServoNames[s]);
    const std::string range =
        number_text(pd[s].torque_lower_nm()) + " " + number_text(pd[s].torque_upper_nm());
    if (actuation == Actuation::kTrialLaw) {
      out << "    <motor name=\"" << name << "\" joint=\"" << name << "\" gear=\"1\" "
          << "ctrllimited=\"true\" ctrlrange=\"" << range << "\"/>\n";
    } else {
      out << "    <position name=\"" << name << "\" joint=\"" << name << "\" kp=\""
          << number_text(pd[s].stiffness_nm_rad()) << "\" forcelimited=\"true\" forcerange=\""
          << range << "\"/>\n";
    }
  }
  out << "  </actuator>\n";
  return out.str();
}

// MuJoCo's MJCF of the URDF, completed for the trial but for the actuators (see the file
// comment); one element per line, as mj_saveLastXML writes it
std::string complete_mjcf(const aibo::SimulatedRobotModel& robot, const std::string& mjcf,
                          Actuation actuation) {
  const std::vector<physics::PdServo> pd = robot.make_servos();
  const double friction = robot.world_settings(1.0).ground_friction;
  const double dt_s = robot.world_settings(1.0).time_step_s;
  const std::string friction_attr = " friction=\"" + std::to_string(friction) + " 0 0\"";
  std::istringstream in(mjcf);
  std::ostringstream out;
  std::vector<std::string> bodies;
  bool has_root = false;
  for (std::string line; std::getline(in, line);) {
    const std::size_t indent = line.find_first_not_of(' ');
    const std::string pad = line.substr(0, indent == std::string::npos ? 0 : indent);
    if (line.find("<compiler ") != std::string::npos) {
      line.insert(line.find("<compiler ") + 10, "fusestatic=\"true\" ");
    } else if (line.find("<worldbody>") != std::string::npos) {
      out << pad << "<option timestep=\"" << dt_s << "\"/>\n" << line << "\n";
      out << pad << "  <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"0\" "
          << "conaffinity=\"1\"" << friction_attr << "/>\n";
      continue;
    } else if (line.find("<body ") != std::string::npos) {
      bodies.push_back(attribute(line, "name"));
      if (line.find("/>") != std::string::npos) bodies.pop_back();
      if (bodies.size() == 1 && bodies.back() == "body") {
        out << line << "\n" << pad << "  <freejoint name=\"root\"/>\n";
        has_root = true;
        continue;
      }
    } else if (line.find("</body>") != std::string::npos) {
      bodies.pop_back();
    } else if (line.find("<geom ") != std::string::npos && !bodies.empty()) {
      const bool ground = collides_with_ground(bodies.back());
      line.insert(line.find("<geom ") + 6, std::string("contype=\"") + (ground ? "1" : "0") +
                                               "\" conaffinity=\"0\"" + friction_attr + " ");
    } else if (line.find("<joint ") != std::string::npos) {
      const std::optional<int> servo = wear::servo_index(attribute(line, "name"));
      if (servo && actuation == Actuation::kTrialLaw) {
        // the geared motor's rotor, as the trial's world couples it (rigid spur train)
        line.insert(line.find("<joint ") + 7,
                    "armature=\"" + number_text(robot.armature_kg_m2(*servo)) + "\" ");
      } else if (servo) {
        // the law's kd as joint damping, which MuJoCo integrates implicitly
        line.insert(line.find("<joint ") + 7,
                    "damping=\"" + number_text(pd[*servo].damping_nm_s_rad()) + "\" ");
      }
    }
    out << line << "\n";
  }
  if (!has_root) throw std::invalid_argument("MuJoCo's import of the URDF has no root body 'body'");
  return out.str();
}

// `mjcf` with `block` inserted before its closing </mujoco>
std::string insert_before_end(std::string mjcf, const std::string& block) {
  const std::size_t end = mjcf.rfind("</mujoco>");
  if (end == std::string::npos) throw std::invalid_argument("MJCF without </mujoco>");
  return mjcf.insert(end, block);
}

// the model MuJoCo last parsed, saved as MJCF and read back
std::string saved_mjcf(const mjModel* model, const fs::path& path) {
  std::array<char, 1000> error{};
  if (!mj_saveLastXML(path.c_str(), model, error.data(), static_cast<int>(error.size()))) {
    throw std::runtime_error("MuJoCo: cannot save " + path.string() + ": " + error.data());
  }
  return read_text(path);
}

// the ERS-7 in MuJoCo, in three passes through MuJoCo's compiler: the URDF imported; completed
// and compiled again, which fuses the static links (paws, neck, head, tail) into their moving
// parents; the actuators added (MuJoCo 2.2.2 fuses no static bodies in a model with
// actuators). The files live in a scratch folder that is removed afterwards.
ModelPtr load_mujoco_ers7(const aibo::SimulatedRobotModel& robot, const fs::path& urdf,
                          Actuation actuation) {
  std::string text = read_text(urdf);
  const std::size_t robot_tag = text.find("<robot");
  if (robot_tag == std::string::npos) throw std::invalid_argument(urdf.string() + ": no <robot>");
  text.insert(text.find('>', robot_tag) + 1,
              "<mujoco><compiler meshdir=\"" + urdf.parent_path().string() +
                  "\" discardvisual=\"true\" fusestatic=\"false\"/></mujoco>");

  const fs::path scratch =
      fs::temp_directory_path() / ("wearlab-mujoco-" + std::to_string(getpid()));
  fs::create_directories(scratch);
  ModelPtr model;
  try {
    write_text(scratch / "aibo_ers7.urdf", text);
    const ModelPtr imported = load_xml(scratch / "aibo_ers7.urdf");
    write_text(
        scratch / "scene.xml",
        complete_mjcf(robot, saved_mjcf(imported.get(), scratch / "imported.xml"), actuation));
    const ModelPtr fused = load_xml(scratch / "scene.xml");
    const std::string fused_mjcf = saved_mjcf(fused.get(), scratch / "fused.xml");
    write_text(scratch / "actuated.xml",
               insert_before_end(fused_mjcf, actuators_mjcf(robot, actuation)));
    model = load_xml(scratch / "actuated.xml");
  } catch (...) {
    fs::remove_all(scratch);
    throw;
  }
  fs::remove_all(scratch);
  return model;
}

// a fresh MuJoCo state at the trial's stand start
DataPtr start_state(const mjModel* m, const aibo::SimulatedRobotModel& robot,
                    const bench::RecordedTrial& trial) {
  DataPtr d(mj_makeData(m));
  const physics::InitialState& start = trial.start;
  for (int i = 0; i < 3; ++i) d->qpos[i] = start.base_position_m[i];
  d->qpos[3] = start.base_orientation.w();
  d->qpos[4] = start.base_orientation.x();
  d->qpos[5] = start.base_orientation.y();
  d->qpos[6] = start.base_orientation.z();
  for (int s = 0; s < wear::kServoCount; ++s) {
    const std::string name(wear::kServoNames[s]);
    const int joint = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
    if (joint < 0 || actuator != s) throw std::invalid_argument("MuJoCo model lacks joint " + name);
    d->qpos[m->jnt_qposadr[joint]] = start.joint_positions[robot.joint_of_servo(s)];
  }
  mj_forward(m, d.get());
  return d;
}

// the recorded targets replayed on MuJoCo, one mj_step every step: the trial's servo law into
// ctrl, or the target itself into a position actuator's ctrl
bench::ReplayOutcome replay_on_mujoco(const mjModel* m, const aibo::SimulatedRobotModel& robot,
                                      const bench::RecordedTrial& trial, Actuation actuation) {
  DataPtr d = start_state(m, robot, trial);
  std::vector<physics::PdServo> pd = robot.make_servos();
  wear::PerServo<int> qpos{};
  wear::PerServo<int> qvel{};
  for (int s = 0; s < wear::kServoCount; ++s) {
    const int joint = mj_name2id(m, mjOBJ_JOINT, std::string(wear::kServoNames[s]).c_str());
    qpos[s] = m->jnt_qposadr[joint];
    qvel[s] = m->jnt_dofadr[joint];
  }
  double last_x_m = d->qpos[0];
  double last_y_m = d->qpos[1];
  bench::ReplayOutcome out;
  long contacts = 0;
  const double begin = bench::thread_cpu_s();
  for (long frame = 0; frame < static_cast<long>(trial.trace.size()); ++frame) {
    for (int k = 1; k <= trial.steps_per_frame; ++k) {
      for (int s = 0; s < wear::kServoCount; ++s) {
        const double target_rad = trial.target_rad(frame, k, s);
        d->ctrl[s] = actuation == Actuation::kPosition
                         ? target_rad
                         : pd[s].command_nm(target_rad, trial.target_rad_s(frame, s),
                                            d->qpos[qpos[s]], d->qvel[qvel[s]]);
      }
      mj_step(m, d.get());
      contacts += d->ncon;
    }
    out.distance_m += std::hypot(d->qpos[0] - last_x_m, d->qpos[1] - last_y_m);
    last_x_m = d->qpos[0];
    last_y_m = d->qpos[1];
  }
  out.cpu_s = bench::thread_cpu_s() - begin;
  out.steps = trial.steps();
  out.contacts_per_step = static_cast<double>(contacts) / static_cast<double>(out.steps);
  out.end_height_m = d->qpos[2];
  return out;
}

// one full two-lap trial, its steps and CPU time
bench::ReplayOutcome run_full_trial(const aibo::SimulatedRobotModel& robot,
                                    const aibo::GaitGenes& genes) {
  wear::ServoBank bank(robot.servo_table());
  const double begin = bench::thread_cpu_s();
  const aibo::TrialResult r =
      aibo::run_trial(robot, genes, aibo::TrialProtocol{}, aibo::TrialConditions{}, bank);
  bench::ReplayOutcome out;
  out.cpu_s = bench::thread_cpu_s() - begin;
  out.steps = std::lround(r.sim_time_s / robot.world_settings(1.0).time_step_s);
  out.distance_m = r.distance_m;
  return out;
}

void report(benchmark::State& state, const bench::ReplayOutcome& sum,
            const bench::ReplayOutcome& last, double dt_s) {
  state.counters["steps_per_s"] = static_cast<double>(sum.steps) / sum.cpu_s;
  state.counters["x_real_time"] = static_cast<double>(sum.steps) * dt_s / sum.cpu_s;
  state.counters["distance_m"] = last.distance_m;
  state.counters["end_height_m"] = last.end_height_m;
  if (last.contacts_per_step > 0.0) state.counters["contacts_per_step"] = last.contacts_per_step;
}

void add(bench::ReplayOutcome& sum, const bench::ReplayOutcome& one) {
  sum.steps += one.steps;
  sum.cpu_s += one.cpu_s;
}

struct Fixture {
  aibo::SimulatedRobotModel robot{kRobotDir / "aibo_ers7.urdf", kRobotDir / "servos.toml"};
  aibo::GaitGenes genes = aibo::gait_preset("thesis-gen002");
  bench::RecordedTrial trial = bench::record_trial(robot, genes);
  ModelPtr mujoco = load_mujoco_ers7(robot, kRobotDir / "aibo_ers7.urdf", Actuation::kTrialLaw);
  ModelPtr mujoco_position =
      load_mujoco_ers7(robot, kRobotDir / "aibo_ers7.urdf", Actuation::kPosition);
};

// every iteration one replay of the recorded targets on the MuJoCo model of `actuation`, and the
// counters of their sum
void replay_iterations(benchmark::State& state, const Fixture& f, Actuation actuation) {
  const mjModel* m = actuation == Actuation::kTrialLaw ? f.mujoco.get() : f.mujoco_position.get();
  bench::ReplayOutcome sum;
  bench::ReplayOutcome last;
  for (auto _ : state) {
    last = replay_on_mujoco(m, f.robot, f.trial, actuation);
    add(sum, last);
  }
  report(state, sum, last, f.trial.time_step_s);
}

// the recorded targets on MuJoCo; one iteration = the whole trial's steps
void BM_MuJoCoReplay(benchmark::State& state) {
  const Fixture f;
  replay_iterations(state, f, Actuation::kTrialLaw);
  // the model as MuJoCo compiled it: bodies (static links fused) and robot colliders
  int colliders = 0;
  for (int g = 0; g < f.mujoco->ngeom; ++g) colliders += f.mujoco->geom_contype[g] != 0 ? 1 : 0;
  state.counters["bodies"] = f.mujoco->nbody;
  state.counters["colliders"] = colliders;
}
BENCHMARK(BM_MuJoCoReplay)->Unit(benchmark::kMillisecond)->Iterations(3);

// the recorded targets on MuJoCo's plain position actuators (issue 9's wording)
void BM_MuJoCoPositionReplay(benchmark::State& state) {
  const Fixture f;
  replay_iterations(state, f, Actuation::kPosition);
}
BENCHMARK(BM_MuJoCoPositionReplay)->Unit(benchmark::kMillisecond)->Iterations(3);

// the same targets on Bullet with the same servo law (the trial's physics alone)
void BM_BulletReplay(benchmark::State& state) {
  const Fixture f;
  bench::ReplayOutcome sum;
  bench::ReplayOutcome last;
  for (auto _ : state) {
    last = bench::replay_on_bullet(f.robot, f.trial);
    add(sum, last);
  }
  report(state, sum, last, f.trial.time_step_s);
}
BENCHMARK(BM_BulletReplay)->Unit(benchmark::kMillisecond)->Iterations(3);

// side by side: one iteration = one full trial, one MuJoCo replay of its targets with the trial's
// law, one with plain position actuators and one Bullet replay, so that all four meet the same
// machine load; ratio = trial steps/s over MuJoCo's with the law (the target: >= 1),
// position_ratio = trial over MuJoCo's with position actuators, bullet_ratio = Bullet replay
// over MuJoCo with the law
void BM_TrialVersusMuJoCo(benchmark::State& state) {
  const Fixture f;
  bench::ReplayOutcome trial_sum;
  bench::ReplayOutcome mujoco_sum;
  bench::ReplayOutcome position_sum;
  bench::ReplayOutcome bullet_sum;
  bench::ReplayOutcome trial_last;
  for (auto _ : state) {
    trial_last = run_full_trial(f.robot, f.genes);
    add(trial_sum, trial_last);
    add(mujoco_sum, replay_on_mujoco(f.mujoco.get(), f.robot, f.trial, Actuation::kTrialLaw));
    add(position_sum,
        replay_on_mujoco(f.mujoco_position.get(), f.robot, f.trial, Actuation::kPosition));
    add(bullet_sum, bench::replay_on_bullet(f.robot, f.trial));
  }
  const auto rate = [](const bench::ReplayOutcome& sum) {
    return static_cast<double>(sum.steps) / sum.cpu_s;
  };
  state.counters["trial_steps_per_s"] = rate(trial_sum);
  state.counters["mujoco_steps_per_s"] = rate(mujoco_sum);
  state.counters["bullet_steps_per_s"] = rate(bullet_sum);
  state.counters["ratio"] = rate(trial_sum) / rate(mujoco_sum);
  state.counters["bullet_ratio"] = rate(bullet_sum) / rate(mujoco_sum);
  state.counters["mujoco_position_steps_per_s"] = rate(position_sum);
  state.counters["position_ratio"] = rate(trial_sum) / rate(position_sum);
  state.counters["trial_x_real_time"] = rate(trial_sum) * f.trial.time_step_s;
  state.counters["trial_distance_m"] = trial_last.distance_m;
}
BENCHMARK(BM_TrialVersusMuJoCo)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();

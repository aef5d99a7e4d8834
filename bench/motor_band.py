#!/usr/bin/env python3
"""The leg motor against the real robot's speeds: replays a lap log with a band of motors
(torque_scale x motor_speed_scale over the shipped RE-max 17 class motor at 150.27:1 and over
the alternative 1524 SR at 257:1, servos-1524sr.toml) and prints, per motor, `wearlab validate`'s simulated speeds, MAE, bias
and Spearman's rho against the logged speeds, and the plausibility keys of `wearlab trial` on
each logged gait.

    /usr/bin/python3 bench/motor_band.py --wearlab build/src/cli/wearlab \
        --log ../shared/data/thesis_laps.csv

docs/simulated-robot.md, "The motor against the real robot's speeds", holds its output.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import subprocess
import tempfile

# (label, servo table relative to the repository, torque_scale, motor_speed_scale)
SR1524 = "robots/aibo_ers7/servos-1524sr.toml"
REMAX = "robots/aibo_ers7/servos.toml"
MOTORS = [
    ("1524 SR, 257/0.8:1", SR1524, 1.0, 0.8),
    ("1524 SR, 257:1", SR1524, 1.0, 1.0),
    ("1524 SR, 257/1.4:1", SR1524, 1.0, 1.4),
    ("1524 SR, 257/2:1", SR1524, 1.0, 2.0),
    ("1524 SR, twice the torque, 257/1.8:1", SR1524, 2.0, 1.8),
    ("RE-max 17 class, 150.27:1 (default)", REMAX, 1.0, 1.0),
    ("RE-max 17 class, 1.5 x the torque", REMAX, 1.5, 1.0),
    ("RE-max 17 class, twice the torque", REMAX, 2.0, 1.0),
]
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run_json(command):
    return json.loads(subprocess.run(command, capture_output=True, text=True, check=True).stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--wearlab", default="build/src/cli/wearlab")
    ap.add_argument("--log", default="../shared/data/thesis_laps.csv")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--lap-distance", default="nominal", choices=("nominal", "walked"),
                    help="how validate reads the log's lap distance (docs/calibration.md)")
    args = ap.parse_args()
    with open(args.log, newline="") as f:
        rows = list(csv.DictReader(f))
    work = tempfile.mkdtemp(prefix="wearlab-motor-band-")
    print("| motor | " + " | ".join(r["trial_id"] for r in rows)
          + " | MAE / bias [cm/s] | Spearman | double touchdowns | slip max [mm] |"
          + " stance contact min | joint speed max / no-load |")
    print("|---|" + "---|" * (len(rows) + 6))
    print("| real robot | " + " | ".join(r["speed_cm_s"] for r in rows) + " | | | | | | |")
    for label, servos, torque, speed in MOTORS:
        params = os.path.join(work, f"p_{torque}_{speed}.toml")
        with open(params, "w") as p:
            p.write(f"[simulator]\ntorque_scale = {torque}\nmotor_speed_scale = {speed}\n")
        servos_path = os.path.join(REPO, servos)
        report = run_json([args.wearlab, "validate", "--log", args.log, "--servos", servos_path,
                           "--params", params, "--json", "--no-figure", "--jobs", str(args.jobs),
                           "--lap-distance", args.lap_distance,
                           "--out", os.path.join(work, "validation")])
        sim = {t["trial_id"]: t["sim_speed_cm_s"] for t in report["trials"]}
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as ex:
            trials = list(ex.map(lambda r: run_json(
                [args.wearlab, "trial", "--log", args.log, "--trial-id", r["trial_id"],
                 "--servos", servos_path, "--params", params, "--json"]), rows))
        plaus = [t["plausibility"] for t in trials]
        dtd = [p["double_touchdowns"] for p in plaus]
        # the no-load speed at 22 °C, from the motor lines of the servo table and the scale
        no_load = no_load_speed_rad_s(servos_path) * speed
        print(f"| {label} | " + " | ".join(f"{sim[r['trial_id']]:.1f}" for r in rows)
              + f" | {report['mae_cm_s']:.1f} / {report['bias_cm_s']:+.1f}"
              + f" | {report['spearman']:+.2f} | {min(dtd)}–{max(dtd)}"
              + f" | {max(p['slip_per_stance_mm_max'] for p in plaus):.1f}"
              + f" | {min(p['stance_contact_fraction_min'] for p in plaus):.2f}"
              + f" | {max(p['joint_speed_max_rad_s'] for p in plaus) / no_load:.2f} |")


def no_load_speed_rad_s(servos_path):
    """(V - R I0) / (k_M N) of the table's J1 motor at its reference temperature [rad/s]."""
    values = {}
    section = ""
    with open(servos_path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line.startswith("["):
                section = line
            elif "=" in line and section in ("[common]", "[types.J1]"):
                key, value = (s.strip() for s in line.split("=", 1))
                values[key] = value
    v = float(values["supply_voltage_v"])
    r = float(values["resistance_ohm"])
    i0 = float(values["no_load_current_a"])
    k = float(values["torque_constant_nm_a"])
    n = float(values["gear_ratio"])
    return (v - r * i0) / (k * n)


if __name__ == "__main__":
    main()

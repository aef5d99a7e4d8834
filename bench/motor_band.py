#!/usr/bin/env python3
"""The leg motor against the real robot's speeds: walks the four thesis gaits of a lap log
with a band of motors (torque_scale x motor_speed_scale over the sourced 1524 SR at 257:1, and
the alternative servos-remax17.toml)
and prints, per motor, the speeds on the log's own measure (each lap's logged distance over
its simulated time), their error against the logged speeds and the plausibility keys.

    /usr/bin/python3 bench/motor_band.py --wearlab build/src/cli/wearlab \
        --log ../shared/data/thesis_laps.csv [--jobs 2]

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
MOTORS = [
    ("1524 SR, 257/0.8:1", "robots/aibo_ers7/servos.toml", 1.0, 0.8),
    ("1524 SR, 257:1 (default)", "robots/aibo_ers7/servos.toml", 1.0, 1.0),
    ("1524 SR, 257/1.4:1", "robots/aibo_ers7/servos.toml", 1.0, 1.4),
    ("1524 SR, 257/2:1", "robots/aibo_ers7/servos.toml", 1.0, 2.0),
    ("twice the torque, 257/1.8:1", "robots/aibo_ers7/servos.toml", 2.0, 1.8),
    ("three times the torque, 257/1.8:1", "robots/aibo_ers7/servos.toml", 3.0, 1.8),
    ("RE-max 17 class, 150.27:1", "robots/aibo_ers7/servos-remax17.toml", 1.0, 1.0),
]
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def trial(wearlab, log, trial_id, servos_path, params_path):
    out = subprocess.run([wearlab, "trial", "--log", log, "--trial-id", trial_id, "--servos",
                          servos_path, "--params", params_path, "--json"],
                         capture_output=True, text=True, check=True).stdout
    return json.loads(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--wearlab", default="build/src/cli/wearlab")
    ap.add_argument("--log", default="../shared/data/thesis_laps.csv")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    with open(args.log, newline="") as f:
        rows = [r for r in csv.DictReader(f)]
    work = tempfile.mkdtemp(prefix="wearlab-motor-band-")
    print("| motor | " + " | ".join(r["trial_id"] for r in rows)
          + " | MAE / bias [cm/s] | double touchdowns | slip max [mm] | stance contact min |")
    print("|---|" + "---|" * (len(rows) + 4))
    print("| real robot | " + " | ".join(r["speed_cm_s"] for r in rows) + " | | | | |")
    for label, servos, torque, speed in MOTORS:
        params = os.path.join(work, f"p_{torque}_{speed}.toml")
        with open(params, "w") as p:
            p.write(f"[simulator]\ntorque_scale = {torque}\nmotor_speed_scale = {speed}\n")
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as ex:
            results = list(ex.map(lambda r: trial(args.wearlab, args.log, r["trial_id"],
                                                    os.path.join(REPO, servos), params),
                                  rows))
        speeds, errors, dtd, slip, contact = [], [], [], [], []
        for r, res in zip(rows, results):
            laps = res["lap_times_s"]
            v = 100.0 * sum(float(r["lap_distance_m"]) / t for t in laps) / len(laps) if laps else 0.0
            speeds.append(v)
            errors.append(v - float(r["speed_cm_s"]))
            pl = res["plausibility"]
            dtd.append(pl["double_touchdowns"])
            slip.append(pl["slip_per_stance_mm_max"])
            contact.append(pl["stance_contact_fraction_min"])
        mae = sum(abs(e) for e in errors) / len(errors)
        bias = sum(errors) / len(errors)
        print(f"| {label} | " + " | ".join(f"{v:.1f}" for v in speeds)
              + f" | {mae:.1f} / {bias:+.1f} | {min(dtd)}–{max(dtd)} | {max(slip):.1f}"
              + f" | {min(contact):.2f} |")


if __name__ == "__main__":
    main()

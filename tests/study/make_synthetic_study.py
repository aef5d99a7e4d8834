#!/usr/bin/python3
"""Writes a small synthetic study folder (trials.csv, runs.csv, servos.csv, summary.csv,
meta.json) with the columns of DESIGN.md, for testing studies/plot_study.py and
studies/check_csv.py without running a study. The numbers are made up (seeded, deterministic):
speed climbs towards a learner-specific plateau, wear grows with every trial, DEAL rejects some
candidates before they cost a trial. runs.csv has one row per run and fixed target
(`target_cm_s`), summary.csv one per learner and target, with the paired-test columns filled
with made-up values (they are read, not checked, by the figures).

Usage: python3 tests/study/make_synthetic_study.py OUTDIR [--seeds N] [--trials N]
Uses only the standard library.
"""

import argparse
import csv
import json
import os
import random

GENES = ["g%02d" % i for i in range(1, 21)]
SERVOS = [("leg%s%d" % (leg, j), ("rotator", "elevator", "knee")[j - 1])
          for leg in ("LF", "RF", "LH", "RH") for j in (1, 2, 3)]
LEARNERS = {  # plateau speed [cm/s], climb rate per trial, wear per trial, reject probability
    "deal": (39.0, 0.25, 0.004, 0.3),
    "ga": (36.0, 0.08, 0.006, 0.0),
    "hill-climbing": (37.0, 0.06, 0.005, 0.0),
}
TARGETS_CM_S = [30.0, 32.0, 34.0, 36.0]
MECHANISMS = ["life_gear_wear", "life_gear_fatigue", "life_bearing", "life_brush", "life_insulation"]


def median(values):
    ordered = sorted(values)
    n = len(ordered)
    if n == 0:
        return ""
    return ordered[n // 2] if n % 2 else 0.5 * (ordered[n // 2 - 1] + ordered[n // 2])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("--seeds", type=int, default=4)
    parser.add_argument("--trials", type=int, default=12)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    trials_rows, runs_rows, servo_rows = [], [], []
    for learner, (plateau, rate, wear, p_reject) in LEARNERS.items():
        for seed in range(1, args.seeds + 1):
            rng = random.Random("%s-%d" % (learner, seed))
            servo_life = [0.0] * len(SERVOS)  # each servo's life used: its largest mechanism
            mechanism_life = [[0.0] * len(MECHANISMS) for _ in SERVOS]
            best = best_true = float("-inf")
            trial = candidate = falls = rejected = 0
            to_target = {t: None for t in TARGETS_CM_S}
            life_to_target = {t: None for t in TARGETS_CM_S}
            energy = 0.0
            while trial < args.trials:
                candidate += 1
                genes = [round(rng.uniform(0, 120), 3) for _ in GENES]
                row = {"study": "synthetic", "learner": learner, "seed": seed,
                       "candidate": candidate}
                if rng.random() < p_reject:
                    rejected += 1
                    row.update({"trial": "", "evaluated": "false", "rejected_reason": "divergent",
                                "speed_cm_s": "", "best_speed_cm_s": "" if best < 0 else best,
                                "best_true_speed_cm_s": "" if best_true < 0 else best_true,
                                "fell": "false", "energy_j": 0.0,
                                "life_used_max": max(servo_life), "life_used_sum": sum(servo_life),
                                "winding_peak_c": ""})
                    row.update(dict(zip(GENES, genes)))
                    trials_rows.append(row)
                    continue
                trial += 1
                true_speed = plateau - (plateau - 25.0) * (1.0 - rate) ** trial + rng.gauss(0, 0.8)
                measured = true_speed + rng.gauss(0, 1.0)
                fell = rng.random() < 0.05
                if fell:
                    falls += 1
                    measured = 0.0
                if measured > best:
                    best, best_true = measured, true_speed
                peaks = []
                for s, (name, joint) in enumerate(SERVOS):
                    factor = 1.6 if joint == "knee" else (1.2 if joint == "elevator" else 1.0)
                    step = wear * factor * (1.0 + 0.3 * rng.random())
                    # cumulative life by mechanism: gear wear leads, fatigue grows on knees
                    weights = (1.0, 0.9 if joint == "knee" else 0.5, 0.5, 0.35, 0.1)
                    for k, w in enumerate(weights):
                        mechanism_life[s][k] += step * w
                    servo_life[s] = max(mechanism_life[s])
                    winding = 25.0 + 30.0 * factor + rng.uniform(0, 5)
                    peaks.append(winding)
                    servo_rows.append({
                        "study": "synthetic", "learner": learner, "seed": seed, "trial": trial,
                        "servo": name, "joint_type": joint, "winding_peak_c": round(winding, 3),
                        "housing_peak_c": round(winding - 8.0, 3),
                        "energy_j": round(20.0 * factor, 3),
                        **dict(zip(MECHANISMS, mechanism_life[s])),
                        "life_used": servo_life[s]})
                for t in TARGETS_CM_S:
                    if to_target[t] is None and best_true >= t:
                        to_target[t], life_to_target[t] = trial, max(servo_life)
                energy += 250.0
                row.update({"trial": trial, "evaluated": "true", "rejected_reason": "",
                            "speed_cm_s": round(measured, 4), "best_speed_cm_s": round(best, 4),
                            "best_true_speed_cm_s": round(best_true, 4),
                            "fell": "true" if fell else "false", "energy_j": 250.0,
                            "life_used_max": max(servo_life), "life_used_sum": sum(servo_life),
                            "winding_peak_c": round(max(peaks), 3)})
                row.update(dict(zip(GENES, genes)))
                trials_rows.append(row)
            for t in TARGETS_CM_S:
                reached = to_target[t] is not None
                runs_rows.append({
                    "study": "synthetic", "learner": learner, "seed": seed,
                    "run_seed": 1000 + seed, "trials": trial, "proposals": candidate,
                    "rejected": rejected, "falls": falls, "finished": "true",
                    "best_speed_cm_s": round(best, 4),
                    "best_true_speed_cm_s": round(best_true, 4), "target_cm_s": t,
                    "reached_target": "true" if reached else "false",
                    "trials_to_target": to_target[t] if reached else "",
                    "life_used_to_target": life_to_target[t] if reached else "",
                    "life_used_final": max(servo_life), "energy_j": energy,
                    "life_used_max_low": min(servo_life), "life_used_max_high": max(servo_life)})

    summary_rows = []
    for learner in LEARNERS:
        for t in TARGETS_CM_S:
            rows = [r for r in runs_rows if r["learner"] == learner and r["target_cm_s"] == t]
            reached = [r for r in rows if r["reached_target"] == "true"]
            row = {"study": "synthetic", "learner": learner, "target_cm_s": t, "runs": len(rows),
                   "reached_target": len(reached), "reference": "deal"}
            columns = {
                "best_true_speed_cm_s": [r["best_true_speed_cm_s"] for r in rows],
                "trials_to_target": [r["trials_to_target"] for r in reached],
                "life_used_to_target": [r["life_used_to_target"] for r in reached],
                "life_used_final": [r["life_used_final"] for r in rows]}
            for name, values in columns.items():
                m = median(values)
                row.update({name + "_median": m,
                            name + "_ci_low": min(values) if values else "",
                            name + "_ci_high": max(values) if values else ""})
            # aRT: the trials of every run (to the target, or all of them) over the successes
            spent = sum(r["trials_to_target"] if r["reached_target"] == "true" else r["trials"]
                        for r in rows)
            row["trials_to_target_art"] = spent / len(reached) if reached else "inf"
            row["trials_median"] = median([r["trials"] for r in rows])
            row["rejected_fraction"] = sum(r["rejected"] for r in rows) / max(
                1, sum(r["proposals"] for r in rows))
            is_deal = learner == "deal"
            for suffix in ("", "_life_to_target", "_best_speed", "_life_final"):
                row["p_wilcoxon" + suffix] = "" if is_deal else 0.03125
                row["p_wilcoxon_holm" + suffix] = "" if is_deal else 0.125
                row["a12_vs_deal" + suffix] = "" if is_deal else 0.25
            summary_rows.append(row)

    def write(name, rows):
        with open(os.path.join(args.out, name), "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
            writer.writeheader()
            writer.writerows(rows)

    write("trials.csv", trials_rows)
    write("runs.csv", runs_rows)
    write("servos.csv", servo_rows)
    write("summary.csv", summary_rows)
    with open(os.path.join(args.out, "meta.json"), "w") as f:
        json.dump({"study": "synthetic", "seeds": args.seeds, "trials": args.trials,
                   "targets_cm_s": TARGETS_CM_S}, f)


if __name__ == "__main__":
    main()

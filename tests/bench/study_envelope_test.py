#!/usr/bin/python3
"""ctest driver for bench/study_envelope.py: the envelope of a constructed lap log (a fallen
trial left out), the incumbents of a constructed study's trials, each placed against it, the
printed shares against hand-counted ones, with --plausibility the keys of the walked gaits
against `wearlab trial` itself, with --walked the shares of a constructed study's trials that
meet each target, and its errors.

Usage: python3 tests/bench/study_envelope_test.py --source REPO --tmp DIR --wearlab BINARY
Exit code 0 when every check passes, 1 when one fails.
"""

import csv
import os
import sys

from script_test_support import (arguments, check, check_lines, check_refused, finish, load, run,
                                 trial_json, write_csv)

GENES = [f"g{i:02d}" for i in range(1, 21)]


def gait(g09, g10):
    """Every gene 1, except g09 and g10."""
    return {**{g: "1" for g in GENES}, "g09": str(g09), "g10": str(g10)}


def main():
    args = arguments(wearlab=True)
    envelope, script = load(args.source, "study_envelope")
    failures = []

    # the log: two ok rows span g09 2.2-2.6 and g10 13.0-13.5; the fallen row lies outside
    log = [{"trial_id": "a", "status": "ok", **gait(2.2, 13.5)},
           {"trial_id": "b", "status": "ok", **gait(2.6, 13.0)},
           {"trial_id": "c", "status": "fell", **gait(3.0, 10.0)}]
    env = envelope.envelope(log)
    check(failures, "g09 low", env["g09"][0], 2.2)
    check(failures, "g09 high", env["g09"][1], 2.6)
    check(failures, "g10 low", env["g10"][0], 13.0)
    check(failures, "g10 high", env["g10"][1], 13.5)
    if [envelope.side(v, env["g10"]) for v in (12.9, 13.2, 14.5)] != [-1, 0, 1]:
        failures.append("side of 12.9 / 13.2 / 14.5 against 13.0-13.5")

    # the study: run x/1's fastest observed trial (31) is its incumbent, not the unevaluated one
    # (40) nor the faster true speed (trial 1); run y/1 has one evaluated trial
    def trial(learner, speed, evaluated, best_true, g09, g10):
        return {"learner": learner, "seed": "1", "evaluated": evaluated, "speed_cm_s": str(speed),
                "best_true_speed_cm_s": str(best_true), **gait(g09, g10)}
    trials = [trial("x", 30.0, "true", 33.0, 2.4, 13.2),
              trial("x", 31.0, "true", 32.5, 2.9, 14.5),
              trial("x", 40.0, "false", 32.5, 1.0, 1.0),
              trial("y", 28.0, "true", 28.5, 2.1, 12.0)]
    runs = envelope.incumbents(trials)
    got = [(l, s, b["g09"], t) for l, s, b, t in runs]
    if got != [("x", "1", "2.9", 32.5), ("y", "1", "2.1", 28.5)]:
        failures.append(f"incumbents {got}")

    # the script's tables: x above on both genes, y below on both; of the three evaluated
    # trials one lies below and one above on each gene (33 %)
    study = os.path.join(args.tmp, "study")
    os.makedirs(study, exist_ok=True)
    write_csv(os.path.join(study, "trials.csv"), trials, list(trials[0]))
    write_csv(os.path.join(args.tmp, "log.csv"), log, list(log[0]))
    code, lines, err = run(script, study, "--log", os.path.join(args.tmp, "log.csv"))
    if code != 0:
        failures.append(f"exit {code}: {err}")
    check_lines(failures, lines, ("| x | 1 | 32.50 | 2.900 (above) | 14.500 (above) |",
                                  "| y | 1 | 28.50 | 2.100 (below) | 12.000 (below) |",
                                  "| g09 | 2.2–2.6 | 1 / 1 | 33 % / 33 % |",
                                  "| g10 | 13–13.5 | 1 / 1 | 33 % / 33 % |"))

    # --plausibility: a log of thesis-gen002 alone and a study whose one incumbent walks
    # thesis-gen047's genes; each table cell is that gait's own `wearlab trial` key (the
    # incumbents' median and range of one value are that value), and thesis-gen047's stance
    # contact, 0.94, meets the 0.9 target
    with open(os.path.join(args.source, "data/thesis/thesis_laps.csv")) as f:
        thesis = {r["trial_id"]: r for r in csv.DictReader(f)}
    write_csv(os.path.join(args.tmp, "gen002.csv"), [thesis["thesis-gen002"]],
              list(thesis["thesis-gen002"]))
    walked = os.path.join(args.tmp, "walked")
    os.makedirs(walked, exist_ok=True)
    row = {"learner": "z", "seed": "1", "evaluated": "true", "speed_cm_s": "30",
           "best_true_speed_cm_s": "30", **{g: thesis["thesis-gen047"][g] for g in GENES}}
    write_csv(os.path.join(walked, "trials.csv"), [row], list(row))
    code, lines, err = run(script, walked, "--log", os.path.join(args.tmp, "gen002.csv"),
                           "--plausibility", "--wearlab", args.wearlab, "--jobs", "1")
    logged = trial_json(args.wearlab, "--preset", "thesis-gen002")
    own = trial_json(args.wearlab, "--preset", "thesis-gen047")
    if code != 0 or logged is None or own is None:
        failures.append(f"--plausibility exit {code}: {err}")
    else:
        def cell(value):
            return f"{value:.2f}"
        speed = (f"| walked speed [cm/s] |  | {cell(logged['speed_cm_s'])}–"
                 f"{cell(logged['speed_cm_s'])} | {cell(own['speed_cm_s'])} "
                 f"[{cell(own['speed_cm_s'])}–{cell(own['speed_cm_s'])}] |  |")
        contact_own = own["plausibility"]["stance_contact_fraction_min"]
        contact = (f"| stance contact min | >= 0.9 | "
                   f"{cell(logged['plausibility']['stance_contact_fraction_min'])}–"
                   f"{cell(logged['plausibility']['stance_contact_fraction_min'])} | "
                   f"{cell(contact_own)} [{cell(contact_own)}–{cell(contact_own)}] | 1 |")
        check_lines(failures, lines, (speed, contact))
        # --urdf walks both on the robot description given: the shipped one gives the same table
        code, urdf_lines, err = run(script, walked, "--log", os.path.join(args.tmp, "gen002.csv"),
                                    "--plausibility", "--wearlab", args.wearlab, "--jobs", "1",
                                    "--urdf", os.path.join(args.source,
                                                           "robots/aibo_ers7/aibo_ers7.urdf"))
        if code != 0 or urdf_lines != lines:
            failures.append(f"--urdf with the shipped robot: exit {code}, {err}, {urdf_lines}")

    # --walked: learner x walks two trials with the keys, one meeting every target, one
    # meeting only the stance contact, and one resumed from an old journal without them;
    # learner y walks one trial with a lower leg on the ground in 40 % of its frames
    good = {"stance_contact_fraction_min": "0.95", "double_touchdowns": "0",
            "double_touchdown_rise_mm_max": "0", "slip_per_stance_mm_max": "1.5",
            "joint_speed_over_no_load_max": "1.05", "walk_sag_mm": "0.8",
            "swing_contact_fraction_max": "0", "non_paw_contact_fraction": "0",
            "non_paw_load_fraction": "0", "torque_limited_fraction": "0.1",
            "cost_of_transport": "3"}
    poor = {**good, "double_touchdowns": "3", "slip_per_stance_mm_max": "9",
            "joint_speed_over_no_load_max": "1.4", "walk_sag_mm": "2.5",
            "swing_contact_fraction_max": "0.3", "non_paw_contact_fraction": "0.2"}
    unknown = {k: "" for k in good}
    leaning = {**good, "non_paw_contact_fraction": "0.4"}
    keyed = [{**trial("x", 30.0, "true", 30.0, 2.4, 13.2), **good},
             {**trial("x", 31.0, "true", 31.0, 2.4, 13.2), **poor},
             {**trial("x", 32.0, "true", 31.0, 2.4, 13.2), **unknown},
             {**trial("x", 33.0, "false", 31.0, 2.4, 13.2), **unknown},
             {**trial("y", 28.0, "true", 28.0, 2.1, 12.0), **leaning}]
    keyed_study = os.path.join(args.tmp, "keyed")
    os.makedirs(keyed_study, exist_ok=True)
    write_csv(os.path.join(keyed_study, "trials.csv"), keyed, list(keyed[0]))
    code, lines, err = run(script, keyed_study, "--log", os.path.join(args.tmp, "log.csv"),
                           "--walked")
    if code != 0:
        failures.append(f"--walked exit {code}: {err}")
    check_lines(failures, lines,
                ("| x | 2 | 100 % | 50 % | 50 % | 50 % | 50 % | 50 % | 50 % | 0.10 | 1 |",
                 "| y | 1 | 100 % | 100 % | 100 % | 100 % | 100 % | 100 % | 0 % | 0.40 | 0 |"),
                "--walked: ")
    check_refused(failures, "--walked without the keys", script,
                  [study, "--log", os.path.join(args.tmp, "log.csv"), "--walked"],
                  "no column 'stance_contact_fraction_min'")

    # bad input: no trials.csv, a gene that is not one, a log without a gene column
    check_refused(failures, "no study", script, [os.path.join(args.tmp, "none")], "no such file")
    check_refused(failures, "bad gene", script, [study, "--genes", "g21"], "g21 is not a gene")
    check_refused(failures, "no binary", script,
                  [study, "--plausibility", "--wearlab", os.path.join(args.tmp, "none")],
                  "is not an executable")
    write_csv(os.path.join(args.tmp, "short.csv"), log, ["trial_id", "status", "g01"])
    check_refused(failures, "short log", script,
                  [study, "--log", os.path.join(args.tmp, "short.csv")], "no column g02")
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())

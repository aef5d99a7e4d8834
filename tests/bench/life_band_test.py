#!/usr/bin/python3
"""ctest driver for bench/life_band.py: the table and the anchor's verdict on constructed
lives, one gait walked at two values of a servo key against `wearlab life` on the same edited
table, and its refusals.

Usage: python3 tests/bench/life_band_test.py --source REPO --tmp DIR --wearlab BINARY
Exit code 0 when every check passes, 1 when one fails.
"""

import csv
import json
import os
import subprocess
import sys

from script_test_support import (LOG_FIELDS, arguments, check, check_lines, check_refused, finish,
                                 load, run, write_csv)


def main():
    args = arguments(wearlab=True)
    band, script = load(args.source, "life_band")
    study_band, _ = load(args.source, "study_band")
    failures = []

    # constructed lives: value 1 puts gait b below 300 h, value 2 keeps both inside; the bounds
    # count as inside
    by_value = {"1": {"a": (300.0, "gear_fatigue"), "b": (120.4, "gear_fatigue")},
                "2": {"a": (3000.0, "gear_wear"), "b": (1000.0, "bearing")}}
    lines = band.report("k", ["1", "2"], ["a", "b"], by_value, (300.0, 3000.0))
    check_lines(failures, lines, ("| k | a [h] | b [h] | all inside 300–3000 h |",
                                  "| 1 | 300 (gear fatigue) | 120 (gear fatigue) | no |",
                                  "| 2 | 3000 (gear wear) | 1000 (bearing) | yes |",
                                  "inside the anchor for every gait: 2 (of 1, 2)"))

    # one gait at two values of the safety factor, one trial each: each row's hours are those of
    # `wearlab life` on the same edited table
    with open(os.path.join(args.source, "data/thesis/thesis_laps.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r["trial_id"] == "thesis-gen002"]
    log = os.path.join(args.tmp, "gen002.csv")
    write_csv(log, rows, LOG_FIELDS)
    code, lines, err = run(script, "--key", "fatigue_safety_factor", "--values", "1.25,1.5",
                           "--log", log, "--trials", "1", "--jobs", "1", "--wearlab", args.wearlab)
    if code != 0:
        failures.append(f"exit {code}: {err}")
    with open(os.path.join(args.source, "robots/aibo_ers7/servos.toml")) as f:
        table = f.read()
    for value in ("1.25", "1.5"):
        path = os.path.join(args.tmp, f"servos-{value}.toml")
        with open(path, "w") as f:
            f.write(study_band.servo_table_with(table, "fatigue_safety_factor", value))
        out = subprocess.run([args.wearlab, "life", "--log", log, "--trial-id", "thesis-gen002",
                              "--servos", path, "--trials", "1", "--json"],
                             capture_output=True, text=True)
        want = json.loads(out.stdout)["hours_to_first_end_of_life"] if out.returncode == 0 else None
        row = next((l for l in lines if l.startswith(f"| {value} | ")), None)
        if want is None or row is None:
            failures.append(f"value {value}: life exit {out.returncode}, row {row!r}")
            continue
        check(failures, f"hours at {value}", float(row.split("|")[2].split("(")[0]), want, 0.5)

    # refusals, each naming what was wrong
    base = ["--key", "fatigue_safety_factor", "--log", log, "--wearlab", args.wearlab]
    check_refused(failures, "an anchor upside down", script,
                  base + ["--values", "1.25", "--anchor", "3000,300"], "LOW < HIGH")
    check_refused(failures, "a value that is no number", script,
                  base + ["--values", "1.25,strong"], "--values")
    check_refused(failures, "a key on no line", script,
                  ["--key", "no_such_key", "--values", "1", "--log", log,
                   "--wearlab", args.wearlab], "'no_such_key'")
    check_refused(failures, "a missing log", script,
                  ["--key", "fatigue_safety_factor", "--values", "1.25",
                   "--log", os.path.join(args.tmp, "missing.csv")], "missing.csv")
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())

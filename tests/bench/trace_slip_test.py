#!/usr/bin/python3
"""ctest driver for bench/trace_slip.py: its stance slips of a constructed trace against
hand-computed sums, and its errors for a trace without the columns or without a stance.

Usage: python3 tests/bench/trace_slip_test.py --source REPO --tmp DIR
Exit code 0 when every check passes, 1 when one fails.
"""

import os
import sys

from script_test_support import (arguments, check_refused, check_refuses_old_trace, finish, load,
                                 run, write_csv)

LEGS = ("LF", "RF", "LH", "RH")


def row(t, phase, stance, slip_m, force_n):
    """A trace row: `stance` the legs in intended stance, every paw with `slip_m` and `force_n`."""
    r = {"time_s": f"{t:.3f}", "phase": str(phase)}
    for leg in LEGS:
        r[f"paw_{leg}_stance"] = "1" if leg in stance else "0"
        r[f"paw_{leg}_slip_m"] = str(slip_m)
        r[f"paw_{leg}_force_n"] = str(force_n)
    return r


def main():
    args = arguments()
    slip, script = load(args.source, "trace_slip")
    failures = []

    # stand (phase 0, ignored), then a walk stance of LF + RH over 4 frames slipping 1 mm each
    # under 5 N, then a turn stance of RF + LH over 3 frames slipping 2 mm each under 1 N. The
    # first frame of each stance does not count: LF and RH slip 3 mm, RF and LH 4 mm, all light
    rows = [row(0.008 * i, 0, LEGS, 0.01, 9.0) for i in range(3)]
    rows += [row(0.024 + 0.008 * i, 1, ("LF", "RH"), 0.001, 5.0) for i in range(4)]
    rows += [row(0.056 + 0.008 * i, 3, ("RF", "LH"), 0.002, 1.0) for i in range(3)]
    found = slip.stances(rows, 3.0)
    walk = sorted((round(s, 9), round(light, 9), leg) for s, light, leg, _ in found["walk"])
    turn = sorted((round(s, 9), round(light, 9), leg) for s, light, leg, _ in found["turn"])
    if walk != [(3.0, 0.0, "LF"), (3.0, 0.0, "RH")]:
        failures.append(f"walk stances: {walk}")
    if turn != [(4.0, 4.0, "LH"), (4.0, 4.0, "RF")]:
        failures.append(f"turn stances: {turn}")
    starts = sorted(t for *_, t in found["walk"])
    if starts != [0.024, 0.024]:
        failures.append(f"walk stance starts: {starts}")
    # the percentile interpolates between order statistics
    if abs(slip.percentile([1.0, 2.0, 3.0, 4.0], 50) - 2.5) > 1e-12:
        failures.append("median of 1..4 is not 2.5")

    # the command line: the walk row carries the sums; bad inputs exit 2 naming the file
    path = os.path.join(args.tmp, "trace.csv")
    write_csv(path, rows, list(rows[0]))
    code, lines, _ = run(script, path)
    walk_line = next((line for line in lines if line.startswith("| walk |")), "")
    expected = "| walk | 2 | 3.00 | 3.00 | 3.00 (LF at 0.024 s) | 3.00 / 3.00 | 0 % |"
    if code != 0 or walk_line != expected:
        failures.append(f"command line: exit {code}, output {lines}")
    standing = os.path.join(args.tmp, "standing.csv")
    write_csv(standing, rows[:3], list(rows[0]))
    check_refused(failures, "no stance", script, [standing], standing)
    check_refuses_old_trace(failures, script, args.tmp, rows, "phase", "phase")
    missing = os.path.join(args.tmp, "missing.csv")
    check_refused(failures, "missing file", script, [missing], f"{missing}: cannot be read")

    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())

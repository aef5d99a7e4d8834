#!/usr/bin/python3
"""ctest driver for bench/diagonal_tipping.py: its measures of a constructed trace against
hand-computed values, the split into stances, and its error for a trace with no stance.

Usage: python3 tests/bench/diagonal_tipping_test.py --source REPO --tmp DIR
Exit code 0 when every check passes, 1 when one fails.
"""

import math
import os
import sys

from script_test_support import (arguments, check, check_refused, check_refuses_old_trace, finish,
                                 load, run, write_csv)

LEGS = ("LF", "RF", "LH", "RH")


def row(t, stance, paws, com, roll_rad, contact=()):
    """A trace row: `stance` the legs in intended stance, `paws` leg -> (x, y, z) [m]."""
    r = {"time_s": t, "base_qx": math.sin(roll_rad / 2), "base_qy": 0.0, "base_qz": 0.0,
         "base_qw": math.cos(roll_rad / 2), "com_x_m": com[0], "com_y_m": com[1], "com_z_m": 0.09}
    for leg in LEGS:
        r[f"paw_{leg}_stance"] = "1" if leg in stance else "0"
        r[f"paw_{leg}_contact"] = "1" if leg in stance or leg in contact else "0"
        for axis, v in zip("xyz", paws[leg]):
            r[f"paw_{leg}_{axis}_m"] = v
    return {k: str(v) for k, v in r.items()}


# LF + RH stance on the line y = x / 2; LH swinging 10 mm above RH; RF high
PAWS_A = {"LF": (0.1, 0.05, 0.01), "RF": (0.1, -0.05, 0.04), "LH": (-0.1, 0.05, 0.02),
          "RH": (-0.1, -0.05, 0.01)}
# the mirror image: RF + LH stance, RH swinging 10 mm above LH
PAWS_B = {"LF": (0.1, 0.05, 0.04), "RF": (0.1, -0.05, 0.01), "LH": (-0.1, 0.05, 0.01),
          "RH": (-0.1, -0.05, 0.02)}


def main():
    args = arguments()
    tipping, script = load(args.source, "diagonal_tipping")
    failures = []

    # the centre of mass at (0, 0.01) lies |0.01 - 0| / sqrt(1.25) = 8.944 mm from y = x / 2, on
    # LH's side; a roll of +3 degrees raises the left side, so it is -3 toward LH
    roll = math.radians(3.0)
    diagonal, m = tipping.frame_measures(row(0.0, ("LF", "RH"), PAWS_A, (0.0, 0.01), roll))
    if diagonal != ("LF", "RH"):
        failures.append(f"diagonal: got {diagonal}, expected ('LF', 'RH')")
    check(failures, "com_mm", m["com_mm"], 10.0 / math.sqrt(1.25))
    check(failures, "roll_deg", m["roll_deg"], -3.0)
    check(failures, "pitch_deg", m["pitch_deg"], 0.0)
    check(failures, "lift_mm", m["lift_mm"], 10.0)
    check(failures, "touch", m["touch"], 0.0)
    # mirrored: the same distance toward RH, whose side (right) the +3 degree roll lowers
    _, m = tipping.frame_measures(row(0.0, ("RF", "LH"), PAWS_B, (0.0, -0.01), roll, ("RH",)))
    check(failures, "mirrored com_mm", m["com_mm"], 10.0 / math.sqrt(1.25))
    check(failures, "mirrored roll_deg", m["roll_deg"], 3.0)
    check(failures, "mirrored touch", m["touch"], 1.0)
    # a frame on all four paws stands on no single diagonal
    if tipping.frame_measures(row(0.0, LEGS, PAWS_A, (0.0, 0.0), 0.0)) is not None:
        failures.append("a four-paw frame was measured as a diagonal stance")

    # 8 frames of A, 8 of B, 3 of A (too short to count), 4 standing: two whole stances
    rows = ([row(0.008 * i, ("LF", "RH"), PAWS_A, (0.0, 0.01), 0.0) for i in range(8)] +
            [row(0.064 + 0.008 * i, ("RF", "LH"), PAWS_B, (0.0, -0.01), 0.0) for i in range(8)] +
            [row(0.128 + 0.008 * i, ("LF", "RH"), PAWS_A, (0.0, 0.01), 0.0) for i in range(3)] +
            [row(0.152 + 0.008 * i, LEGS, PAWS_A, (0.0, 0.0), 0.0) for i in range(4)])
    found = tipping.stances(rows, 0.0, math.inf)
    if [len(s) for s in found] != [8, 8]:
        failures.append(f"stances: got lengths {[len(s) for s in found]}, expected [8, 8]")
    if [len(s) for s in tipping.stances(rows, 0.03, math.inf)] != [8]:
        failures.append("a window from 0.03 s should keep only the second stance whole")

    # the command line: the table's first data row carries the hand-computed distance; a trace
    # without a diagonal stance is refused naming the file (exit 2)
    path = os.path.join(args.tmp, "trace.csv")
    write_csv(path, rows, list(rows[0]))
    code, lines, _ = run(script, path)
    if code != 0 or lines[0] != "2 stances" or "| touchdown frame | +8.9 |" not in lines[3]:
        failures.append(f"command line: exit {code}, output {lines[:4]}")
    check_refused(failures, "no-stance window", script, [path, "--from", "0.15"], path)
    # a trace of an older format (no centre of mass) is refused naming the column
    check_refuses_old_trace(failures, script, args.tmp, rows, "com_", "com_x_m")

    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())

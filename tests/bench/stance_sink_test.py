#!/usr/bin/python3
"""ctest driver for bench/stance_sink.py: the hip shortfall of constructed frames split into its
parts against hand-computed values from the ERS-7 URDF's numbers, the per-phase means, and its
errors.

Usage: python3 tests/bench/stance_sink_test.py --source REPO --tmp DIR
Exit code 0 when every check passes, 1 when one fails.
"""

import math
import os
import sys

from script_test_support import (arguments, check, check_refused, check_refuses_old_trace, finish,
                                 load, run, write_csv)

LEGS = ("LF", "RF", "LH", "RH")
RADIUS_M = 0.0117165  # the paw ball (robots/aibo_ers7/aibo_ers7.urdf)
# the left front paw relative to its hip at zero joint angles: the knee joint's origin plus the
# paw joint's, from the URDF
X0, Z0 = 0.009 - 0.005030053, -0.0695 - 0.065240378
HIP_X_M = 0.065
DELTA_RAD = 0.1  # the LF J1 lag of the first frame
ALPHA_RAD = 0.05  # the body pitch of the second frame (nose down), commanded level


def frame(t, phase, base_z, pitch, lf_j1, lf_z, lf_contact, limited):
    """A frame commanded level at height RADIUS - Z0 (the front paws' zero targets put them on
    the ground), every joint at target 0 except LF J1 at `lf_j1`, the body
    pitched by `pitch`; LF's paw centre at `lf_z`, LF in stance, the others in swing."""
    r = {"time_s": t, "phase": phase, "base_z_m": base_z, "base_qx": 0.0,
         "base_qy": math.sin(pitch / 2), "base_qz": 0.0, "base_qw": math.cos(pitch / 2),
         "body_z_cmd_m": RADIUS_M - Z0, "body_pitch_cmd_rad": 0.0}
    for leg in LEGS:
        r[f"paw_{leg}_stance"] = "1" if leg == "LF" else "0"
        r[f"paw_{leg}_contact"] = "1" if leg == "LF" and lf_contact else "0"
        r[f"paw_{leg}_z_m"] = lf_z if leg == "LF" else 0.03
        r[f"paw_{leg}_force_n"] = 4.0 if leg == "LF" else 0.0
        for j in (1, 2, 3):
            r[f"leg{leg}{j}_q_rad"] = lf_j1 if (leg, j) == ("LF", 1) else 0.0
            r[f"leg{leg}{j}_target_rad"] = 0.0
            r[f"leg{leg}{j}_limited"] = limited if (leg, j) == ("LF", 1) else 0.0
    return {k: str(v) for k, v in r.items()}


def trace():
    """Frame 1: level, LF J1 lagging by DELTA (about the URDF's -y), LF on the ground at its
    radius, clipped all frame. Frame 2: pitched by ALPHA, joints on target, LF clipped half the
    frame. Frame 3: a stand frame (phase 0), left out."""
    z_lagged = X0 * math.sin(DELTA_RAD) + Z0 * math.cos(DELTA_RAD)  # LF paw below its hip
    lag = frame(0.0, 1, RADIUS_M - z_lagged, 0.0, DELTA_RAD, RADIUS_M, True, 1.0)
    # pitched: hip at base + R hip, paw at hip + R (X0, Z0)
    s, c = math.sin(ALPHA_RAD), math.cos(ALPHA_RAD)
    paw_z = RADIUS_M - Z0 - HIP_X_M * s + (-X0 * s + Z0 * c)
    tilt = frame(0.008, 1, RADIUS_M - Z0, ALPHA_RAD, 0.0, paw_z, True, 0.5)
    stand = frame(0.016, 0, 0.0, 0.3, 0.5, 0.0, False, 0.0)
    return [lag, tilt, stand]


def main():
    args = arguments()
    sink, script = load(args.source, "stance_sink")
    failures = []
    rows = trace()
    legs = sink.read_legs(sink.DEFAULT_URDF)
    check(failures, "paw radius", legs["LF"].radius_m, RADIUS_M)
    paw = legs["LF"].paw_from_hip([0.0, 0.0, 0.0])
    check(failures, "zero-angle paw x", paw[0], X0)
    check(failures, "zero-angle paw z", paw[2], Z0)

    # the lag frame: the hip is as much lower as J1's turn raises the paw toward it
    lag = sink.frame_terms(rows[0], "LF", legs["LF"])
    raised = (X0 * math.sin(DELTA_RAD) + Z0 * math.cos(DELTA_RAD)) - Z0
    check(failures, "lag shortfall", lag["shortfall"], raised)
    check(failures, "lag J1", lag["J1"], raised)
    for key in ("paw", "J2", "J3", "body", "residual"):
        check(failures, f"lag {key}", lag[key], 0.0)

    # the pitched frame: the hip drops by its arm times sin(alpha), shared by paw and body
    tilt = sink.frame_terms(rows[1], "LF", legs["LF"])
    s, c = math.sin(ALPHA_RAD), math.cos(ALPHA_RAD)
    check(failures, "tilt shortfall", tilt["shortfall"], HIP_X_M * s)
    check(failures, "tilt body", tilt["body"], -X0 * s + Z0 * c - Z0)
    check(failures, "tilt paw", tilt["paw"], HIP_X_M * s + X0 * s + Z0 - Z0 * c)
    check(failures, "tilt residual", tilt["residual"], 0.0)

    # the means: two walk frames per leg, the stand frame left out
    result = sink.sink(rows, legs, 0.0, math.inf)
    lf = result[("LF", "stance")]
    if lf["frames"] != 2 or result[("RH", "swing")]["frames"] != 2:
        failures.append(f"frames: {lf['frames']} LF stance, {result[('RH', 'swing')]['frames']}"
                        " RH swing; expected 2 each")
    check(failures, "mean shortfall", lf["shortfall"], (raised + HIP_X_M * s) / 2)
    check(failures, "mean J1 limited", lf["limited J1"], 0.75)
    check(failures, "mean contact", lf["contact"], 1.0)
    check(failures, "mean load", lf["load"], 4.0)
    check(failures, "swing clearance", result[("RH", "swing")]["clearance"], 0.03 - RADIUS_M)

    # the command line prints the table; an older trace, a bad URDF and an empty window are
    # refused with exit 2, naming what is missing
    path = os.path.join(args.tmp, "trace.csv")
    write_csv(path, rows, list(rows[0]))
    code, lines, _ = run(script, path)
    expected = (f"| LF | stance | 2 | {1000 * (raised + HIP_X_M * s) / 2:+.2f} |")
    if code != 0 or len(lines) < 4 or not lines[3].startswith(expected):
        failures.append(f"command line: exit {code}, output {lines[:4]}, expected {expected}")
    check_refuses_old_trace(failures, script, args.tmp, rows, "body_", "body_z_cmd_m")
    bad = os.path.join(args.tmp, "bad.urdf")
    with open(bad, "w") as f:
        f.write("<robot name='x'><link name='body'/></robot>")
    check_refused(failures, "bad URDF", script, [path, "--urdf", bad], f"{bad}: no joint legLF1")
    check_refused(failures, "empty window", script, [path, "--from", "5"], path)

    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""ctest driver for bench/joint_lag.py: the lag of constructed joints that follow their targets
two frames late, read from a telemetry CSV and from a trace CSV, with and without the shift,
against hand-computed values; and its errors.

Usage: python3 tests/bench/joint_lag_test.py --source REPO --tmp DIR
Exit code 0 when every check passes, 1 when one fails.
"""

import os
import sys

from script_test_support import arguments, check, check_refused, finish, load, run, write_csv

LEGS = ("LF", "RF", "LH", "RH")
DT_S = 0.008
RATE_RAD_S = 2.0  # every target ramps up at this rate
LATE = 2  # frames the measured angle runs behind its target
FRAMES = 20


def rows(trace):
    """Telemetry (or, with `trace`, a trial trace whose first 5 frames stand) in which each joint
    stands where its target was LATE frames before; every paw is down in even frames."""
    out = []
    for i in range(FRAMES):
        r = {"time_s": DT_S * i}
        if trace:
            r["phase"] = 0 if i < 5 else 1
        for leg in LEGS:
            r[f"paw_{leg}_contact" if trace else f"paw{leg}"] = 1 if i % 2 == 0 else 0
            for j in (1, 2, 3):
                name = f"leg{leg}{j}"
                r[name + ("_q_rad" if trace else "_rad")] = RATE_RAD_S * DT_S * (i - LATE)
                r[name + "_target_rad"] = RATE_RAD_S * DT_S * i
        out.append({k: str(v) for k, v in r.items()})
    return out


def main():
    args = arguments()
    lag, script = load(args.source, "joint_lag")
    failures = []
    behind = RATE_RAD_S * DT_S * LATE  # 0.032 rad

    # telemetry, no shift: frames 1..19, 9 with the paw down (even), 10 up
    telemetry = rows(trace=False)
    measured, paw_of, walk_only = lag.columns(list(telemetry[0]))
    got = lag.lag(telemetry, measured, paw_of, walk_only, 0, 0.0, float("inf"))
    n, signed, absolute = got[("LF", 1, "down")]
    if n != 9 or got[("RH", 3, "up")][0] != 10:
        failures.append(f"frames: {n} down, {got[('RH', 3, 'up')][0]} up; expected 9 and 10")
    check(failures, "lag", signed, behind)
    check(failures, "abs error", absolute, behind)
    # shifted by the two frames: no lag, frames 3..19
    got = lag.lag(telemetry, measured, paw_of, walk_only, LATE, 0.0, float("inf"))
    n, signed, absolute = got[("LH", 2, "down")]
    if n != 8:
        failures.append(f"shifted frames: {n} down; expected 8")
    check(failures, "shifted lag", signed, 0.0)
    check(failures, "shifted abs error", absolute, 0.0)

    # the automatic shift finds the two frames
    if lag.auto_shift(telemetry, measured, paw_of, walk_only, 0.0, float("inf")) != LATE:
        failures.append("auto shift: expected 2 frames")

    # a trace: its walk frames only (5..19, 7 down)
    trace = rows(trace=True)
    measured, paw_of, walk_only = lag.columns(list(trace[0]))
    got = lag.lag(trace, measured, paw_of, walk_only, 0, 0.0, float("inf"))
    n, signed, _ = got[("RF", 1, "down")]
    if n != 7 or not walk_only:
        failures.append(f"trace: {n} walk frames down (walk only {walk_only}); expected 7")
    check(failures, "trace lag", signed, behind)

    # the command line; a telemetry file without targets, a CSV of neither kind and a negative
    # shift are refused with exit 2
    path = os.path.join(args.tmp, "telemetry.csv")
    write_csv(path, telemetry, list(telemetry[0]))
    code, lines, _ = run(script, path)
    if code != 0 or len(lines) < 4 or not lines[3].startswith("| LF | J1 | 9 | +0.032 | 0.032 |"):
        failures.append(f"command line: exit {code}, output {lines[:4]}")
    bare = os.path.join(args.tmp, "bare.csv")
    write_csv(bare, telemetry, [k for k in telemetry[0] if not k.endswith("_target_rad")])
    check_refused(failures, "no targets", script, [bare], "no column legLF1_target_rad")
    other = os.path.join(args.tmp, "other.csv")
    write_csv(other, [{"time_s": "0"}], ["time_s"])
    check_refused(failures, "neither kind", script, [other], f"{other}: line 1")
    check_refused(failures, "negative shift", script, [path, "--shift-frames", "-1"],
                  "--shift-frames -1")
    code, lines, _ = run(script, path, "--shift-frames", "auto")
    if code != 0 or not lines or not lines[0].startswith("targets shifted by 2 frames (auto)"):
        failures.append(f"auto: exit {code}, output {lines[:1]}")

    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())

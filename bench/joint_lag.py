#!/usr/bin/env python3
"""How far each leg joint runs behind its target, paw down and paw up, measured the same way on
either robot: from a `wearlab trial --trace` CSV or from a real ERS-7's telemetry CSV
(docs/lap-log-format.md, "Telemetry", with its target and paw-switch columns).

For every frame i between --from and --to (walk frames only, for a trace), and each joint:

- the error e = target[i - k] - measured[i], with k = --shift-frames: the frames the command
  takes to reach the servo (0 for the simulator, whose trace pairs each frame's target with the
  angle at its end; 1 for the loopback robot, whose reply to a frame carries the angle read
  before that frame's targets act). `--shift-frames auto` takes the k of 0..8 with the
  smallest mean |e| with the paws up, where the joints are least loaded: use it for a real
  robot, whose buffering is not known exactly;
- the lag, e signed so that + is behind: e times the sign of the target's motion over that
  frame (frames whose target did not move are left out of the lag, not of |e|);

split by the leg's paw: down (the trace's `paw_XX_contact`, the telemetry's `pawXX` switch)
or up. In the simulator the front shoulders (J1) lag most with the paw down, at their motor's
torque-speed limit (docs/simulated-robot.md, "The hips' heights, measured").

    build/src/cli/wearlab trial --preset thesis-gen002 --trace t.csv
    python3 bench/joint_lag.py t.csv --from 3.5 --to 9
    python3 bench/joint_lag.py telemetry/trial-0001.csv --shift-frames auto

Standard library only.
"""
import argparse
import math

from trace_csv import LEGS, WALK_PHASE, fail, read_trace



def columns(header):
    """The format of a CSV header: (measured suffix, paw column of a leg, has a phase column),
    or None when it is neither a trace nor a telemetry file."""
    if "legLF1_q_rad" in header:
        return "_q_rad", (lambda leg: f"paw_{leg}_contact"), "phase" in header
    if "legLF1_rad" in header:
        return "_rad", (lambda leg: f"paw{leg}"), False
    return None


def lag(rows, measured, paw_of, walk_only, shift, t_from, t_to):
    """Per (leg, joint, "down" | "up"): frame count, mean signed lag [rad] over the frames whose
    target moved (None when none did), and mean |error| [rad]."""
    sums = {}
    for i in range(shift + 1, len(rows)):
        row, commanded, before = rows[i], rows[i - shift], rows[i - shift - 1]
        t = float(row["time_s"])
        if t < t_from or t > t_to:
            continue
        if walk_only and int(float(row["phase"])) != WALK_PHASE:
            continue
        for leg in LEGS:
            paw = "down" if row[paw_of(leg)] == "1" else "up"
            for j in (1, 2, 3):
                name = f"leg{leg}{j}"
                target = float(commanded[f"{name}_target_rad"])
                error = target - float(row[name + measured])
                motion = target - float(before[f"{name}_target_rad"])
                acc = sums.setdefault((leg, j, paw), [0, 0.0, 0, 0.0])
                acc[0] += 1
                acc[3] += abs(error)
                if motion != 0.0:
                    acc[1] += error if motion > 0.0 else -error
                    acc[2] += 1
    return {key: (n, lag_sum / moved if moved else None, abs_sum / n)
            for key, (n, lag_sum, moved, abs_sum) in sums.items()}


def auto_shift(rows, measured, paw_of, walk_only, t_from, t_to, most=8):
    """The shift of 0..`most` frames with the smallest mean |error| over every joint with its
    paw up (None when no frame has a paw up)."""
    best = None
    for shift in range(most + 1):
        result = lag(rows, measured, paw_of, walk_only, shift, t_from, t_to)
        up = [(n, absolute) for (_, _, paw), (n, _, absolute) in result.items() if paw == "up"]
        frames = sum(n for n, _ in up)
        if frames == 0:
            continue
        mean = sum(n * absolute for n, absolute in up) / frames
        if best is None or mean < best[1]:
            best = (shift, mean)
    return None if best is None else best[0]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", help="a wearlab trial --trace CSV or a robot's telemetry CSV")
    parser.add_argument("--from", dest="t_from", type=float, default=0.0, help="start [s]")
    parser.add_argument("--to", dest="t_to", type=float, default=math.inf, help="end [s]")
    parser.add_argument("--shift-frames", default="0",
                        help="frames from a target's sending to its servo, or `auto` (default 0)")
    args = parser.parse_args()
    if args.shift_frames != "auto" and not (args.shift_frames.isdigit()):
        fail(f"--shift-frames {args.shift_frames}; expected 0 or more frames, or auto")
    try:
        with open(args.csv, newline="") as f:
            header = f.readline().strip().split(",")
    except OSError as e:
        fail(f"{args.csv}: cannot be read ({e.strerror}); expected a trace or telemetry CSV")
    kind = columns(header)
    if kind is None:
        fail(f"{args.csv}: line 1: no column legLF1_q_rad or legLF1_rad; expected a "
             "`wearlab trial --trace` CSV or a robot's telemetry CSV")
    measured, paw_of, walk_only = kind
    needed = (["time_s"] + (["phase"] if walk_only else []) + [paw_of(leg) for leg in LEGS] +
              [f"leg{leg}{j}{s}" for leg in LEGS for j in (1, 2, 3)
               for s in (measured, "_target_rad")])
    rows = read_trace(args.csv, needed, "joint targets, measured angles and paw contacts")
    if args.shift_frames == "auto":
        shift = auto_shift(rows, measured, paw_of, walk_only, args.t_from, args.t_to)
        if shift is None:
            fail(f"{args.csv}: no frame with a paw up between {args.t_from} and {args.t_to} s; "
                 "give --shift-frames")
    else:
        shift = int(args.shift_frames)
    result = lag(rows, measured, paw_of, walk_only, shift, args.t_from, args.t_to)
    if not result:
        fail(f"{args.csv}: no frame between {args.t_from} and {args.t_to} s"
             + (" in the walk" if walk_only else ""))
    chosen = " (auto)" if args.shift_frames == "auto" else ""
    print(f"targets shifted by {shift} frames{chosen}; lag + = behind the target's motion [rad]")
    print("| leg | joint | paw down: frames | lag | mean abs error | paw up: frames | lag "
          "| mean abs error |")
    print("|---" * 8 + "|")
    for leg in LEGS:
        for j in (1, 2, 3):
            cells = []
            for paw in ("down", "up"):
                n, signed, absolute = result.get((leg, j, paw), (0, None, None))
                cells += [str(n), "" if signed is None else f"{signed:+.3f}",
                          "" if absolute is None else f"{absolute:.3f}"]
            print(f"| {leg} | J{j} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()

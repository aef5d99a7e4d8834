#!/usr/bin/env python3
"""How a trot tips about its support diagonal, from a `wearlab trial --trace` CSV.

A trot stands on one diagonal pair of paws (LF + RH, or RF + LH). Two points of support make a
line, and gravity tips the robot about it whenever its centre of mass is off the line. For
every frame with exactly one diagonal in its intended stance, this prints, by thirds of the
stance:

- the horizontal distance of the centre of mass from the line through the two stance paws,
  positive toward the diagonal's hind swing paw [mm];
- the body's roll toward that paw's side (URDF roll, signed so that + lowers the swing paw's
  side) [deg], and its pitch, nose down positive [deg]. Tipping toward the hind swing paw about
  a diagonal is a roll toward its side and a pitch nose up;
- the hind swing paw's height above the hind stance paw (both paw-ball centres) [mm], and the
  share of frames it touches the ground.

    build/src/cli/wearlab trial --preset thesis-gen095 --trace t.csv
    python3 bench/diagonal_tipping.py t.csv --from 3 --to 6

Standard library only. docs/simulated-robot.md, "Why its hind paws drag", holds its output.
"""
import argparse
import math

from trace_csv import LEGS, fail, read_trace

DIAGONALS = {("LF", "RH"): "LH", ("RF", "LH"): "RH"}  # stance pair -> its hind swing paw
PARTNER_HIND = {"LH": "RH", "RH": "LH"}


def roll_pitch_deg(row):
    """URDF roll (+ raises the left side) and pitch, nose down positive, of the base [deg]."""
    x, y, z, w = (float(row[k]) for k in ("base_qx", "base_qy", "base_qz", "base_qw"))
    roll = math.atan2(2 * (y * z + w * x), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - x * z))))
    return math.degrees(roll), math.degrees(pitch)


def paw(row, leg):
    return tuple(float(row[f"paw_{leg}_{a}_m"]) for a in "xyz")


def frame_measures(row):
    """(diagonal, measures) of a frame standing on one diagonal, else None."""
    stance = diagonal_of(row)
    if stance is None:
        return None
    swing_hind = DIAGONALS[stance]
    a, b, c = paw(row, stance[0]), paw(row, stance[1]), paw(row, swing_hind)
    dx, dy = b[0] - a[0], b[1] - a[1]
    length = math.hypot(dx, dy)
    nx, ny = -dy / length, dx / length  # horizontal normal of the support line
    if nx * (c[0] - a[0]) + ny * (c[1] - a[1]) < 0:
        nx, ny = -nx, -ny  # toward the hind swing paw
    com = (float(row["com_x_m"]), float(row["com_y_m"]))
    roll_deg, pitch_deg = roll_pitch_deg(row)
    stance_hind = paw(row, PARTNER_HIND[swing_hind])
    return stance, {
        "com_mm": 1000 * (nx * (com[0] - a[0]) + ny * (com[1] - a[1])),
        "roll_deg": roll_deg if swing_hind == "RH" else -roll_deg,
        "pitch_deg": pitch_deg,
        "lift_mm": 1000 * (c[2] - stance_hind[2]),
        "touch": float(row[f"paw_{swing_hind}_contact"]),
    }


def diagonal_of(row):
    """The stance pair of a frame standing on one diagonal, else None."""
    stance = tuple(leg for leg in LEGS if row[f"paw_{leg}_stance"] == "1")
    return stance if stance in DIAGONALS else None


def diagonal_rows(rows, t_from, t_to):
    """The trace's diagonal stances in the window, each a list of its consecutive rows; whole
    stances only (6 frames or more: a turn's step is shorter)."""
    out, current, last = [], [], None
    for row in rows:
        t = float(row["time_s"])
        diagonal = diagonal_of(row) if t_from <= t <= t_to else None
        if diagonal != last and current:
            out.append(current)
            current = []
        if diagonal:
            current.append(row)
        last = diagonal
    if current:
        out.append(current)
    return [s for s in out if len(s) >= 6]


def stances(rows, t_from, t_to):
    """The trace's diagonal stances in the window, each a list of frame measures."""
    return [[frame_measures(row)[1] for row in s] for s in diagonal_rows(rows, t_from, t_to)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trace", help="a wearlab trial --trace CSV")
    parser.add_argument("--from", dest="t_from", type=float, default=0.0, help="start [s]")
    parser.add_argument("--to", dest="t_to", type=float, default=math.inf, help="end [s]")
    args = parser.parse_args()
    needed = ["time_s", "com_x_m", "com_y_m"] + [f"base_q{a}" for a in "xyzw"] + [
        f"paw_{leg}_{c}" for leg in LEGS for c in ("stance", "contact", "x_m", "y_m", "z_m")]
    rows = read_trace(args.trace, needed, "paw and centre-of-mass columns")
    found = stances(rows, args.t_from, args.t_to)
    if not found:
        fail(f"{args.trace}: no diagonal stance of 6 frames or more between {args.t_from} and "
             f"{args.t_to} s")
    keys = ("com_mm", "roll_deg", "pitch_deg", "lift_mm", "touch")
    print(f"{len(found)} stances")
    print("| part of the stance | COM toward hind swing paw [mm] | roll toward its side [deg] "
          "| pitch [deg] | hind swing paw lift [mm] | hind swing paw on the ground |")
    print("|---|---|---|---|---|---|")
    parts = [("touchdown frame", lambda s: s[:1]), ("first third", lambda s: s[: len(s) // 3]),
             ("middle third", lambda s: s[len(s) // 3: 2 * len(s) // 3]),
             ("last third", lambda s: s[2 * len(s) // 3:]), ("lift-off frame", lambda s: s[-1:])]
    for name, part in parts:
        frames = [m for s in found for m in part(s)]
        mean = {k: sum(m[k] for m in frames) / len(frames) for k in keys}
        print(f"| {name} | {mean['com_mm']:+.1f} | {mean['roll_deg']:+.2f} | "
              f"{mean['pitch_deg']:.2f} | {mean['lift_mm']:.1f} | {mean['touch']:.2f} |")


if __name__ == "__main__":
    main()

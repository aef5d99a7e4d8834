#!/usr/bin/env python3
"""What turns a trot about its support diagonal: the angular-momentum budget of each diagonal
stance, from a `wearlab trial --trace` CSV.

About a fixed horizontal line on a flat ground, the whole robot's angular momentum changes only
by the moments of gravity and of the ground's normal forces: friction acts in the ground's
plane, so it has no moment about a line in that plane. For every diagonal stance (exactly one
diagonal pair in its intended stance, 6 frames or more) this takes the line through the two
stance paws at the stance's middle frame and sums, frame by frame:

- the change of the robot's angular momentum about the line, L = u . (L_com + (c - p) x m v_c),
  from the trace's `ang_mom_*`, `com_*` and `com_v*` columns;
- gravity's angular impulse about it (trapezoid over each frame's centre of mass);
- the angular impulse of each paw's normal force, and of the other links' (`paw_XX_impulse_n_s`
  at `paw_XX_cop_*`, exact over the frame);
- the residual: the change less those terms, the integration's and the line's error.

It does so over each half of the stance, and across the switch to the next stance (from the
lift-off frame through the first quarter of the next stance, still about this stance's line,
with the paws named by their roles in this stance: its swing paws are the next stance's
stance paws).

Signs: + tips the robot toward the diagonal's hind swing paw (that paw's side down). Units are
mN·m·s; over the robot's inertia about the line (about 0.017 kg·m², docs/simulated-robot.md)
10 mN·m·s is a tip rate of about 0.6 rad/s.

    build/src/cli/wearlab trial --preset thesis-gen095 --trace t.csv
    python3 bench/tip_budget.py t.csv --from 3 --to 6

Standard library only. docs/simulated-robot.md, "What keeps the tip going", holds its output.
"""
import argparse
import math

from diagonal_tipping import DIAGONALS, LEGS, diagonal_of, diagonal_rows
from trace_csv import fail, read_trace

FRONT_SWING = {"LH": "RF", "RH": "LF"}  # hind swing paw -> the front swing paw of its diagonal
SLOTS = LEGS + ("other",)
G_M_S2 = 9.81  # the trial's gravity [m/s²]


def impulse_key(slot, column):
    return f"other_{column}" if slot == "other" else f"paw_{slot}_{column}"


class Line:
    """The support line of a stance: through the stance paws at its middle frame, with u such
    that a positive turn about u lowers the hind swing paw's side."""

    def __init__(self, stance_rows):
        mid = stance_rows[len(stance_rows) // 2]
        stance = diagonal_of(mid)
        swing_hind = DIAGONALS[stance]
        a = [float(mid[f"paw_{stance[0]}_{c}_m"]) for c in "xy"]
        b = [float(mid[f"paw_{stance[1]}_{c}_m"]) for c in "xy"]
        h = [float(mid[f"paw_{swing_hind}_{c}_m"]) for c in "xy"]
        length = math.hypot(b[0] - a[0], b[1] - a[1])
        nx, ny = -(b[1] - a[1]) / length, (b[0] - a[0]) / length
        if nx * (h[0] - a[0]) + ny * (h[1] - a[1]) < 0:
            nx, ny = -nx, -ny  # toward the hind swing paw
        self.p = a
        self.u = (-ny, nx)  # u x n = -z: a positive turn about u takes n downward
        self.stance = stance
        self.swing_hind = swing_hind
        self.swing_front = FRONT_SWING[swing_hind]

    def arm_m(self, x, y):
        """u . ((r - p) x z) for a point (x, y) on the ground: a vertical force F there has
        the moment F times this about the line [m]."""
        return (y - self.p[1]) * self.u[0] - (x - self.p[0]) * self.u[1]

    def momentum(self, row, mass_kg):
        """The robot's angular momentum about the line [kg·m²/s]."""
        c = [float(row[f"com_{a}_m"]) for a in "xyz"]
        v = [float(row[f"com_v{a}_m_s"]) for a in "xyz"]
        spin = [float(row[f"ang_mom_{a}_kg_m2_s"]) for a in "xyz"]
        r = (c[0] - self.p[0], c[1] - self.p[1], c[2])
        cross = (r[1] * v[2] - r[2] * v[1], r[2] * v[0] - r[0] * v[2])
        return (self.u[0] * (spin[0] + mass_kg * cross[0]) +
                self.u[1] * (spin[1] + mass_kg * cross[1]))

    def gravity_moment(self, row, mass_kg):
        """Gravity's moment about the line [N·m]."""
        return -mass_kg * G_M_S2 * self.arm_m(float(row["com_x_m"]), float(row["com_y_m"]))


def budget(stance_rows, next_rows, mass_kg):
    """The stance's terms [N·m·s], keyed by name, about its own line: over its first and second
    halves, and across the switch, from its lift-off frame through the first quarter of the next
    stance (None when no stance follows at once), with the paws named by their roles in this
    stance."""
    line = Line(stance_rows)
    role = {line.stance[0]: "stance paws", line.stance[1]: "stance paws",
            line.swing_hind: "hind swing paw", line.swing_front: "front swing paw",
            "other": "other links"}
    halves = []
    middle = len(stance_rows) // 2
    parts = [stance_rows[: middle + 1], stance_rows[middle:]]
    follows = next_rows and (float(next_rows[0]["time_s"]) - float(stance_rows[-1]["time_s"]) <
                             1.5 * (float(stance_rows[-1]["time_s"]) -
                                    float(stance_rows[-2]["time_s"])))
    if follows:
        parts.append(stance_rows[-1:] + next_rows[: len(next_rows) // 4 + 1])
    for part in parts:
        terms = {"change": line.momentum(part[-1], mass_kg) - line.momentum(part[0], mass_kg),
                 "gravity": 0.0, "stance paws": 0.0, "hind swing paw": 0.0,
                 "front swing paw": 0.0, "other links": 0.0}
        for before, row in zip(part, part[1:]):
            dt = float(row["time_s"]) - float(before["time_s"])
            terms["gravity"] += 0.5 * dt * (line.gravity_moment(before, mass_kg) +
                                            line.gravity_moment(row, mass_kg))
            for slot in SLOTS:
                impulse = float(row[impulse_key(slot, "impulse_n_s")])
                if impulse > 0.0:
                    x, y = (float(row[impulse_key(slot, f"cop_{a}_m")]) for a in "xy")
                    terms[role[slot]] += impulse * line.arm_m(x, y)
        terms["residual"] = terms["change"] - sum(
            v for k, v in terms.items() if k not in ("change", "residual"))
        halves.append(terms)
    if not follows:
        halves.append(None)
    start = line.momentum(stance_rows[0], mass_kg)
    return start, halves


def mass_from(rows):
    """The robot's mass from its vertical momentum budget [kg]: over the whole trace,
    m (v_z,end - v_z,start) = sum of the ground's impulses - m g T."""
    t = float(rows[-1]["time_s"]) - float(rows[0]["time_s"])
    dv = float(rows[-1]["com_vz_m_s"]) - float(rows[0]["com_vz_m_s"])
    impulse = sum(float(r[impulse_key(s, "impulse_n_s")]) for r in rows[1:] for s in SLOTS)
    return impulse / (dv + G_M_S2 * t)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trace", help="a wearlab trial --trace CSV")
    parser.add_argument("--from", dest="t_from", type=float, default=0.0, help="start [s]")
    parser.add_argument("--to", dest="t_to", type=float, default=math.inf, help="end [s]")
    parser.add_argument("--mass", type=float, default=None,
                        help="the robot's mass [kg] (default: from the trace's momentum budget)")
    args = parser.parse_args()
    needed = (["time_s"] + [f"com_{a}_m" for a in "xyz"] + [f"com_v{a}_m_s" for a in "xyz"] +
              [f"ang_mom_{a}_kg_m2_s" for a in "xyz"] +
              [f"paw_{leg}_{c}" for leg in LEGS for c in ("stance", "x_m", "y_m")] +
              [impulse_key(s, c) for s in SLOTS for c in ("impulse_n_s", "cop_x_m", "cop_y_m")])
    rows = read_trace(args.trace, needed, "momentum and ground-impulse columns")
    if len(rows) < 2:
        fail(f"{args.trace}: {len(rows)} frames; expected a trace of a trial")
    mass_kg = args.mass if args.mass is not None else mass_from(rows)
    if not (mass_kg > 0.0):
        fail(f"{args.trace}: mass {mass_kg} kg from the trace; expected > 0 (give --mass)")
    found = diagonal_rows(rows, args.t_from, args.t_to)
    if not found:
        fail(f"{args.trace}: no diagonal stance of 6 frames or more between {args.t_from} and "
             f"{args.t_to} s")
    results = [budget(s, n, mass_kg) for s, n in zip(found, found[1:] + [None])]
    keys = ("change", "gravity", "hind swing paw", "front swing paw", "stance paws",
            "other links", "residual")
    print(f"{len(found)} stances, mass {mass_kg:.3f} kg; mean over the stances [mN·m·s]; "
          f"angular momentum at touchdown {1000 * sum(r[0] for r in results) / len(results):+.1f}")
    print("| part | " + " | ".join(keys) + " |")
    print("|---" * (len(keys) + 1) + "|")
    for half, name in ((0, "touchdown to mid-stance"), (1, "mid-stance to lift-off"),
                       (2, "lift-off to a quarter into the next stance")):
        parts = [r[1][half] for r in results if r[1][half] is not None]
        if not parts:
            continue
        means = [1000 * sum(p[k] for p in parts) / len(parts) for k in keys]
        print(f"| {name} | " + " | ".join(f"{m:+.1f}" for m in means) + " |")


if __name__ == "__main__":
    main()

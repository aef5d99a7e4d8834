#!/usr/bin/python3
"""ctest driver for bench/tip_budget.py: the angular-momentum budget of a constructed trace
against hand-computed terms, the mass it reads from the vertical momentum, and its errors.

Usage: python3 tests/bench/tip_budget_test.py --source REPO --tmp DIR
Exit code 0 when every check passes, 1 when one fails.
"""

import os
import sys

from script_test_support import (arguments, check, check_refused, check_refuses_old_trace, finish,
                                 load, run, write_csv)

LEGS = ("LF", "RF", "LH", "RH")
MASS_KG = 2.0
G = 9.81
DT = 0.01
# LF + RH stand on the line x = 0; LH, at x = -0.1, is the hind swing paw, so u = (0, -1) and
# a vertical force at x has the moment F x about the line; RF, at x = +0.1, swings in front
PAWS = {"LF": (0.0, 0.1), "RF": (0.1, -0.1), "LH": (-0.1, 0.1), "RH": (0.0, -0.1)}
COM_X = 0.01  # gravity's moment: -m g x = -0.1962 N·m
WEIGHT_N_S = MASS_KG * G * DT  # the ground's impulse per frame that holds the weight


def row(t, stance, impulses, momentum):
    """A frame: `impulses` leg -> normal impulse [N·s] at its paw, `momentum` the angular
    momentum about the line (all of it spin: the centre of mass does not move)."""
    r = {"time_s": t, "com_x_m": COM_X, "com_y_m": 0.0, "com_z_m": 0.09, "com_vx_m_s": 0.0,
         "com_vy_m_s": 0.0, "com_vz_m_s": 0.0, "ang_mom_x_kg_m2_s": 0.0,
         "ang_mom_y_kg_m2_s": -momentum, "ang_mom_z_kg_m2_s": 0.0, "other_impulse_n_s": 0.0,
         "other_cop_x_m": 0.0, "other_cop_y_m": 0.0}
    for leg in LEGS:
        r[f"paw_{leg}_stance"] = "1" if leg in stance else "0"
        r[f"paw_{leg}_x_m"], r[f"paw_{leg}_y_m"] = PAWS[leg]
        r[f"paw_{leg}_impulse_n_s"] = impulses.get(leg, 0.0)
        r[f"paw_{leg}_cop_x_m"], r[f"paw_{leg}_cop_y_m"] = PAWS[leg] if leg in impulses else (0, 0)
    return {k: str(v) for k, v in r.items()}


def trace():
    """8 frames on LF + RH with LH dragged under 0.05 N·s a frame, then 8 on RF + LH with RF
    landing under 0.1 N·s a frame; the stance paws carry the rest of the weight. Each frame's
    momentum change is what gravity and the off-line paws give it, so the budget closes."""
    rows, momentum = [], 0.0
    gravity = -MASS_KG * G * COM_X * DT
    for i in range(16):
        if i < 8:
            stance, off = ("LF", "RH"), {"LH": 0.05}
        else:
            stance, off = ("RF", "LH"), {"RF": 0.1, "LH": 0.05}
        if i > 0:
            momentum += gravity + sum(j * PAWS[leg][0] for leg, j in off.items())
        rest = (WEIGHT_N_S - sum(off.values())) / 2
        impulses = dict(off)
        for leg in ("LF", "RH"):
            impulses[leg] = impulses.get(leg, 0.0) + rest
        rows.append(row(DT * i, stance, impulses, momentum))
    return rows


def main():
    args = arguments()
    tip, script = load(args.source, "tip_budget")
    failures = []
    rows = trace()

    found = tip.diagonal_rows(rows, 0.0, float("inf"))
    if [len(s) for s in found] != [8, 8]:
        failures.append(f"stances: got lengths {[len(s) for s in found]}, expected [8, 8]")
    check(failures, "mass", tip.mass_from(rows), MASS_KG)

    # the first stance: halves of 4 and 3 frame steps; then the switch over the lift-off frame
    # and the next stance's first 3 frames (3 steps), with RF landing and LH still pushing
    _, (first, second, switch) = tip.budget(found[0], found[1], MASS_KG)
    gravity = -MASS_KG * G * COM_X * DT
    check(failures, "first gravity", first["gravity"], 4 * gravity)
    check(failures, "first hind swing paw", first["hind swing paw"], 4 * -0.005)
    check(failures, "first stance paws", first["stance paws"], 0.0)
    check(failures, "first change", first["change"], 4 * (gravity - 0.005))
    check(failures, "first residual", first["residual"], 0.0)
    check(failures, "second gravity", second["gravity"], 3 * gravity)
    check(failures, "second hind swing paw", second["hind swing paw"], 3 * -0.005)
    check(failures, "switch front swing paw", switch["front swing paw"], 3 * 0.01)
    check(failures, "switch hind swing paw", switch["hind swing paw"], 3 * -0.005)
    check(failures, "switch residual", switch["residual"], 0.0)
    # the last stance has no stance after it
    _, parts = tip.budget(found[1], None, MASS_KG)
    if parts[2] is not None:
        failures.append("the last stance got a switch part")

    # the command line: the hand-computed means over the two stances; a trace of an older format
    # is refused naming the missing column, and a window without a stance names the file (exit 2)
    path = os.path.join(args.tmp, "trace.csv")
    write_csv(path, rows, list(rows[0]))
    code, lines, _ = run(script, path)
    if code != 0 or not lines or not lines[0].startswith("2 stances, mass 2.000 kg"):
        failures.append(f"command line: exit {code}, output {lines[:3]}")
    elif "| lift-off to a quarter into the next stance | +9.1 | -5.9 | -15.0 | +30.0 |" \
            not in lines[5]:
        failures.append(f"switch row: {lines[5]}")
    check_refuses_old_trace(failures, script, args.tmp, rows, "ang_mom_", "ang_mom_x_kg_m2_s")
    check_refused(failures, "no-stance window", script, [path, "--from", "0.5"], path)

    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())

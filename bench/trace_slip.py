#!/usr/bin/env python3
"""Where a trial's paws slip, from a `wearlab trial --trace` CSV.

A stance is a run of frames in which the walk intends a paw to stand (`paw_XX_stance`) within
one walk or turn phase (`phase` 1 or 3). Its slip is the sum of the paw's traced slip
(`paw_XX_slip_m`) from its second frame on, which is how `slip_per_stance_mm_max` counts it.
For walk and turn stances this prints the count, the median, the 90th percentile and the largest
slip with its paw and start time, the front and hind paws' medians, and the share of the slip
that happened in frames in which the paw carried less than --light-n newtons.

    build/src/cli/wearlab trial --preset thesis-gen047 --trace t.csv
    python3 bench/trace_slip.py t.csv

Standard library only. docs/simulated-robot.md, "Where the slip is", holds its output.
"""
import argparse
import math

from trace_csv import LEGS, fail, read_trace, stance_runs

PHASES = {"1": "walk", "3": "turn"}  # the trace's phase numbers (0 stand, 2 settle)


def stances(rows, light_n):
    """Per phase name, the list of (slip_mm, light_mm, leg, start_s) of every stance."""
    out = {name: [] for name in PHASES.values()}
    for leg in LEGS:
        for run in stance_runs(rows, leg, PHASES, split_at_phase_change=True):
            slip_m = light_m = 0.0
            for row in run[1:]:  # the stance's first frame does not count
                slip = float(row[f"paw_{leg}_slip_m"])
                slip_m += slip
                if float(row[f"paw_{leg}_force_n"]) < light_n:
                    light_m += slip
            out[PHASES[run[0]["phase"]]].append(
                (1000 * slip_m, 1000 * light_m, leg, float(run[0]["time_s"])))
    return out


def percentile(values, q):
    """The q-th percentile, linear between order statistics."""
    s = sorted(values)
    x = (len(s) - 1) * q / 100
    lo = math.floor(x)
    return s[lo] + (s[min(lo + 1, len(s) - 1)] - s[lo]) * (x - lo)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trace", help="a wearlab trial --trace CSV")
    parser.add_argument("--light-n", type=float, default=3.0,
                        help="a paw under this normal force is lightly loaded [N] (default 3)")
    args = parser.parse_args()
    needed = ["time_s", "phase"] + [f"paw_{leg}_{c}" for leg in LEGS
                                    for c in ("stance", "slip_m", "force_n")]
    rows = read_trace(args.trace, needed, "paw slip and phase columns")
    found = stances(rows, args.light_n)
    if not any(found.values()):
        fail(f"{args.trace}: no walk or turn stance")
    print(f"| phase | stances | median [mm] | 90th percentile [mm] | largest [mm] | front / hind "
          f"median [mm] | share under {args.light_n:g} N |")
    print("|---|---|---|---|---|---|---|")
    for name, s in found.items():
        if not s:
            continue
        slips = [x[0] for x in s]
        worst = max(s, key=lambda x: x[0])  # the first of equal stances, in paw order
        front = [x[0] for x in s if x[2].endswith("F")]
        hind = [x[0] for x in s if x[2].endswith("H")]
        total = sum(slips)
        share = sum(x[1] for x in s) / total if total > 0 else 0.0
        halves = " / ".join(f"{percentile(h, 50):.2f}" if h else "-" for h in (front, hind))
        largest = f"{worst[0]:.2f} ({worst[2]} at {worst[3]:.3f} s)"
        print(f"| {name} | {len(s)} | {percentile(slips, 50):.2f} | {percentile(slips, 90):.2f} "
              f"| {largest} | {halves} | {100 * share:.0f} % |")


if __name__ == "__main__":
    main()

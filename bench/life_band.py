#!/usr/bin/env python3
"""The service-life anchor against a servo table key's band: walks each gait of a lap log with
`wearlab life` on copies of the servo table that differ only in one key's value, and prints,
per value, each gait's hours to its first end of life (and the mechanism), whether every gait
lies inside the anchor, and the values that keep them all inside. A band end that puts a good
gait outside what real AIBOs lasted is not a value the robot can have
(docs/servo-model.md §8, "The anchor narrows the fatigue band").

    /usr/bin/python3 bench/life_band.py --key fatigue_safety_factor \
        --values 1.0,1.1,1.25,1.4,1.5 --log ../shared/data/thesis_laps.csv

The anchor is 300-3000 h of continuous walking for a good thesis gait (--anchor LOW,HIGH;
docs/servo-model.md §8); `--trials` as `wearlab life --trials` (the last trial's wear rate is
extrapolated).
"""
import argparse
import concurrent.futures
import os
import tempfile

from study_band import servo_table_with
from trace_csv import fail, numbers, read_lap_log, run_json

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ANCHOR_H = (300.0, 3000.0)  # docs/servo-model.md §8: a good thesis gait's first end of life [h]


def lives(wearlab, log, trial_ids, servos, trials, jobs):
    """trial id -> (hours to the first end of life, its mechanism) of each gait on `servos`."""
    def one(trial_id):
        report = run_json([wearlab, "life", "--log", log, "--trial-id", trial_id,
                           "--servos", servos, "--trials", str(trials), "--json"])
        return report["hours_to_first_end_of_life"], report["first_mechanism"]
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        return dict(zip(trial_ids, pool.map(one, trial_ids)))


def inside(hours, anchor):
    """Whether every gait's hours lie inside the anchor [low, high]."""
    return all(anchor[0] <= h <= anchor[1] for h, _ in hours.values())


def report(key, values, trial_ids, by_value, anchor):
    """The printed lines: a row per value, then the values inside the anchor."""
    lines = [f"| {key} | " + " | ".join(f"{t} [h]" for t in trial_ids)
             + f" | all inside {anchor[0]:g}–{anchor[1]:g} h |",
             "|---|" + "---|" * (len(trial_ids) + 1)]
    for value in values:
        hours = by_value[value]
        cells = [f"{hours[t][0]:.0f} ({hours[t][1].replace('_', ' ')})" for t in trial_ids]
        lines.append(f"| {value} | " + " | ".join(cells)
                     + f" | {'yes' if inside(hours, anchor) else 'no'} |")
    kept = [v for v in values if inside(by_value[v], anchor)]
    lines.append("")
    lines.append(f"inside the anchor for every gait: {', '.join(kept) if kept else 'none'} "
                 f"(of {', '.join(values)})")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--key", required=True, help="a servo table key (robots/aibo_ers7/servos.toml)")
    ap.add_argument("--values", required=True, help="comma-separated values of the key")
    ap.add_argument("--log", default=os.path.join(REPO, "data/thesis/thesis_laps.csv"),
                    help="the gaits: a lap log's rows")
    ap.add_argument("--servos", default=os.path.join(REPO, "robots/aibo_ers7/servos.toml"),
                    help="the servo table whose key is varied")
    ap.add_argument("--anchor", default=f"{ANCHOR_H[0]:g},{ANCHOR_H[1]:g}",
                    help="LOW,HIGH hours a good gait should last")
    ap.add_argument("--trials", type=int, default=3, help="as wearlab life --trials")
    ap.add_argument("--wearlab", default=os.path.join(REPO, "build/src/cli/wearlab"))
    ap.add_argument("--jobs", type=int, default=2, help="gaits walked at once")
    args = ap.parse_args()
    anchor = numbers("--anchor", args.anchor, positive=True)
    if len(anchor) != 2 or anchor[0] >= anchor[1]:
        fail(f"--anchor '{args.anchor}': expected LOW,HIGH with LOW < HIGH")
    values = args.values.split(",")
    numbers("--values", args.values)
    if args.trials < 1:
        fail(f"--trials {args.trials}: expected >= 1")
    trial_ids = [row["trial_id"] for row in read_lap_log(args.log, ["trial_id"])]
    try:
        with open(args.servos) as f:
            table = f.read()
        tables = {v: servo_table_with(table, args.key, v) for v in values}
    except (OSError, ValueError) as e:
        fail(f"{args.servos}: {e}")
    by_value = {}
    with tempfile.TemporaryDirectory() as work:
        for value, text in tables.items():
            path = os.path.join(work, f"servos-{value}.toml")
            with open(path, "w") as f:
                f.write(text)
            by_value[value] = lives(args.wearlab, args.log, trial_ids, path, args.trials,
                                    args.jobs)
    print("\n".join(report(args.key, values, trial_ids, by_value, anchor)))


if __name__ == "__main__":
    main()

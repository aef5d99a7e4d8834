#!/usr/bin/env python3
"""How far a study's gaits lie outside the gaits the simulator was validated on.

The envelope is, per gene, the range of the lap log's replayed rows (the four thesis gaits by
default, `data/thesis/thesis_laps.csv`). For each run of a study (`wearlab study ... --out DIR`)
this prints its incumbent, the evaluated trial with the highest observed speed, the gait the
learner hands over, with the run's best true speed and its values of the chosen genes (--genes;
g09 and g10, the cycle rate and the stride, by default), each marked below, inside or above the
envelope; then, per gene, how many incumbents and what share of all evaluated trials lie below
or above it. A study's speeds and wear outside the envelope are the simulator's extrapolation
(docs/fidelity.md, "Where a study's best gaits lie").

    /usr/bin/python3 bench/study_envelope.py wearlab-out/quick [--genes g04,g09,g10]

With --plausibility it also walks every incumbent, and every gait of the log, once noise-free
(`wearlab trial --log ... --trial-id ... --json`, --jobs at a time) and prints, per physics
plausibility key, its target, its range over the log's gaits (with --urdf, all on that robot
description), its median and range over the
incumbents and how many incumbents meet the target: what the simulator does with the gaits a
study hands over, beside what it does with the gaits it was validated on.

    /usr/bin/python3 bench/study_envelope.py wearlab-out/thesis --plausibility --jobs 2

With --walked it reads instead the plausibility keys that trials.csv carries for every
evaluated trial, as the study walked it (under its noise, on its worn robot; docs/study.md),
and prints per learner how many of its trials meet each target and the median share of
walking frames with a lower leg, the body or the head on the ground: where each learner's
search went in the simulator's physics, not only where it ended.

    /usr/bin/python3 bench/study_envelope.py wearlab-out/baselines --walked

Standard library only.
"""
import argparse
import concurrent.futures
import os
import statistics
import sys
import tempfile

from plausibility_band import TARGETS, band, number, trial_keys
from trace_csv import read_rows, run_json

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GENES = [f"g{i:02d}" for i in range(1, 21)]


def fail(message):
    """Bad input: the message on stderr, exit code 2."""
    print(f"study_envelope: {message}", file=sys.stderr)
    sys.exit(2)


def read_csv(path, needed, expected):
    """The rows of CSV file `path` as dicts (trace_csv.read_rows); exit code 2 naming the file
    when it does not exist or lacks a column of `needed`."""
    if not os.path.exists(path):
        fail(f"{path}: no such file")
    return read_rows(path, needed, expected)


def envelope(log_rows):
    """gene -> (lowest, highest) over the log's replayed rows (status ok, or no status)."""
    rows = [r for r in log_rows if r.get("status", "ok") == "ok"]
    return {g: (min(float(r[g]) for r in rows), max(float(r[g]) for r in rows)) for g in GENES}


def incumbents(trials):
    """Per (learner, seed), in file order: (learner, seed, the evaluated trial with the highest
    speed_cm_s, the run's last best_true_speed_cm_s)."""
    runs = {}
    for t in trials:
        run = runs.setdefault((t["learner"], t["seed"]), {"best": None, "true": None})
        run["true"] = float(t["best_true_speed_cm_s"])
        if t["evaluated"] != "true":
            continue
        if run["best"] is None or float(t["speed_cm_s"]) > float(run["best"]["speed_cm_s"]):
            run["best"] = t
    return [(l, s, r["best"], r["true"]) for (l, s), r in runs.items() if r["best"] is not None]


def side(value, bounds):
    """-1 below the envelope `bounds` (lowest, highest), 0 inside it, +1 above it."""
    lo, hi = bounds
    return -1 if value < lo else (1 if value > hi else 0)


# the keys --plausibility reports: the walked speed, issue 9's targets, and where the ground
# carries the robot by other links than its paws (key, label, target as text, test or None)
PLAUSIBILITY = [("speed_cm_s", "walked speed [cm/s]", "", None)] + [
    t for t in TARGETS if t[0] != "stance_sag_mm"] + [
    ("non_paw_contact_fraction", "lower legs, body or head on the ground", "0",
     lambda v: v == 0.0),
    ("non_paw_load_fraction", "their share of the ground's load", "", None),
    ("torque_limited_fraction", "servo commands the motor clipped", "", None),
    ("cost_of_transport", "cost of transport", "", None)]
LOG_LEAD = ["robot", "trial_id", "generation", "laps", "lap_distance_m", "speed_cm_s"]


def walk_gaits(wearlab, log_path, trial_ids, jobs, extra=()):
    """trial id -> the plausibility keys and speed of `wearlab trial --log LOG --trial-id ID
    --json` with the options `extra` (plausibility_band.trial_keys), each gait walked once,
    noise-free."""
    def walk(trial_id):
        report = run_json([wearlab, "trial", "--log", log_path, "--trial-id", trial_id, "--json",
                           *extra])
        return trial_id, trial_keys(report)
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        return dict(pool.map(walk, trial_ids))


def incumbent_log(runs, path):
    """Writes the incumbents of `runs` (incumbents()) as a minimal lap log (one two-lap row per
    run, its observed speed as the logged one) and returns their trial ids; a run whose best
    observed speed is not above 0 is left out, as no lap log can hold it."""
    ids = []
    with open(path, "w") as f:
        f.write(",".join(LOG_LEAD + GENES) + "\n")
        for learner, seed, best, _ in runs:
            if float(best["speed_cm_s"]) <= 0.0:
                continue
            ids.append(f"{learner}-s{seed}")
            lead = ["ERS-7", ids[-1], "0", "2", "1.8", best["speed_cm_s"]]
            f.write(",".join(lead + [best[g] for g in GENES]) + "\n")
    return ids


def plausibility_table(logged, walked):
    """The lines of the --plausibility table: per key of PLAUSIBILITY, the range over the
    `logged` gaits' keys, the median and range over the `walked` incumbents' keys and how many
    of those meet the key's target."""
    lines = [f"| key | target | the log's {len(logged)} gaits | incumbents: median [range] |"
             f" incumbents meeting it (of {len(walked)}) |", "|---|---|---|---|---|"]
    for key, label, target, test in PLAUSIBILITY:
        log_values = [k[key] for k in logged]
        mid, lo, hi = band([k[key] for k in walked])
        meeting = f"{sum(1 for k in walked if test(k[key]))}" if test else ""
        lines.append(f"| {label} | {target} | {number(key, min(log_values))}–"
                     f"{number(key, max(log_values))} | {number(key, mid)} "
                     f"[{number(key, lo)}–{number(key, hi)}] | {meeting} |")
    return lines


# the keys --walked counts trials against: every key with a target but the standing sag, which
# is the stand before the walk and hardly varies between gaits
WALKED = [t for t in PLAUSIBILITY if t[3] is not None]


def walked_table(evaluated):
    """The lines of the --walked table: per learner, in first-seen order, its evaluated trials
    that carry the plausibility keys, the share of them meeting each target of WALKED, and
    their median `non_paw_contact_fraction`. Trials without the keys (a study resumed from a
    journal written before they were recorded) are counted apart."""
    missing = [k for k, *_ in WALKED if evaluated and k not in evaluated[0]]
    if missing:
        fail(f"trials.csv has no column '{missing[0]}': a study written before trials.csv "
             "carried the plausibility keys (docs/study.md); --walked needs them")
    learners = {}
    for t in evaluated:
        learners.setdefault(t["learner"], []).append(t)
    head = " | ".join(f"{label} {target}" for _, label, target, _ in WALKED)
    lines = [f"| learner | trials | {head} | lower legs, body or head on the ground, median |"
             f" trials without the keys |", "|---|---|" + "---|" * (len(WALKED) + 2)]
    for learner, rows in learners.items():
        known = [r for r in rows if r[WALKED[0][0]] != ""]
        cells = []
        for key, _, _, test in WALKED:
            meeting = sum(1 for r in known if test(float(r[key])))
            cells.append(f"{100 * meeting / len(known):.0f} %" if known else "—")
        ground = (f"{statistics.median(float(r['non_paw_contact_fraction']) for r in known):.2f}"
                  if known else "—")
        lines.append(f"| {learner} | {len(known)} | " + " | ".join(cells) +
                     f" | {ground} | {len(rows) - len(known)} |")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study", help="a study's output folder (its trials.csv)")
    ap.add_argument("--log", default=os.path.join(REPO, "data/thesis/thesis_laps.csv"),
                    help="the lap log whose gaits the simulator was validated on")
    ap.add_argument("--genes", default="g09,g10", help="comma-separated genes to place")
    ap.add_argument("--plausibility", action="store_true",
                    help="walk the incumbents and the log's gaits and compare their physics")
    ap.add_argument("--wearlab", default=os.path.join(REPO, "build/src/cli/wearlab"),
                    help="the wearlab binary (--plausibility)")
    ap.add_argument("--jobs", type=int, default=2, help="trials walked at once (--plausibility)")
    ap.add_argument("--urdf", help="walk them on this robot description (--plausibility; "
                    "default: wearlab's)")
    ap.add_argument("--walked", action="store_true",
                    help="count each learner's trials against the targets, from the "
                    "plausibility keys in trials.csv")
    args = ap.parse_args()
    if args.jobs < 1:
        fail(f"--jobs: {args.jobs} (expected at least 1)")
    if args.plausibility and not os.access(args.wearlab, os.X_OK):
        fail(f"--wearlab: {args.wearlab} is not an executable (build wearlab first)")
    genes = args.genes.split(",")
    unknown = [g for g in genes if g not in GENES]
    if unknown:
        fail(f"--genes: {unknown[0]} is not a gene (expected g01..g20)")
    log_rows = read_csv(args.log, GENES, "a lap log with genes g01..g20")
    env = envelope(log_rows)
    trials = read_csv(os.path.join(args.study, "trials.csv"),
                      ["learner", "seed", "evaluated", "speed_cm_s", "best_true_speed_cm_s"]
                      + GENES, "a study's trials.csv (`wearlab study --out DIR`)")
    runs = incumbents(trials)
    evaluated = [t for t in trials if t["evaluated"] == "true"]

    marks = {-1: "below", 0: "inside", 1: "above"}
    print("| learner | seed | best true speed [cm/s] | " + " | ".join(genes) + " |")
    print("|---|---|---|" + "---|" * len(genes))
    for learner, seed, best, true_speed in runs:
        cells = [f"{float(best[g]):.3f} ({marks[side(float(best[g]), env[g])]})" for g in genes]
        print(f"| {learner} | {seed} | {true_speed:.2f} | " + " | ".join(cells) + " |")
    print()
    print(f"| gene | envelope | incumbents below / above (of {len(runs)}) |"
          f" evaluated trials below / above (of {len(evaluated)}) |")
    print("|---|---|---|---|")
    for g in genes:
        lo, hi = env[g]
        inc = [float(b[g]) for _, _, b, _ in runs]
        all_ = [float(t[g]) for t in evaluated]
        share = (lambda n: f"{100 * n / len(all_):.0f} %") if all_ else (lambda n: "—")
        print(f"| {g} | {lo:g}–{hi:g} | {sum(v < lo for v in inc)} / {sum(v > hi for v in inc)}"
              f" | {share(sum(v < lo for v in all_))} / {share(sum(v > hi for v in all_))} |")
    if args.plausibility:
        logged_ids = [r["trial_id"] for r in log_rows if r.get("status", "ok") == "ok"]
        extra = ["--urdf", args.urdf] if args.urdf else []
        logged = walk_gaits(args.wearlab, args.log, logged_ids, args.jobs, extra)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "incumbents.csv")
            walked = walk_gaits(args.wearlab, path, incumbent_log(runs, path), args.jobs, extra)
        print()
        print("\n".join(plausibility_table(list(logged.values()), list(walked.values()))))
    if args.walked:
        print()
        print("\n".join(walked_table(evaluated)))


if __name__ == "__main__":
    main()

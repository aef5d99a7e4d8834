#!/usr/bin/python3
"""Checks a wearlab study's output folder the way a reader of its data would: every CSV parses
with pandas without options, has the columns of DESIGN.md ("A study's output folder"), and the
tables agree with each other.

Usage: /usr/bin/python3 studies/check_csv.py DIR [--runs N] [--trials-per-run N]
                                                 [--servos-per-trial N] [--require-summary]

Checks:
- trials.csv, runs.csv and servos.csv exist, parse with pd.read_csv(path), and have every
  column DESIGN.md lists (g01..g20 included); summary.csv, when present (or required), parses
  and has a `learner` column; meta.json, when present, is valid JSON;
- one row per key: (study, learner, seed, candidate) in trials.csv, (study, learner, seed,
  target_cm_s) in runs.csv (one row per run and target; without a target_cm_s column, one per
  run), (study, learner, seed, trial, servo) in servos.csv, and (study, learner, target_cm_s)
  in summary.csv when it has that column;
- every run of runs.csv has a row for the same set of targets;
- a candidate has a trial index exactly when it was evaluated, and a rejected one names its
  rejected_reason;
- runs.csv has one row per (study, learner, seed) of trials.csv, and its `trials` equals the
  number of evaluated candidates of that run;
- every evaluated trial has the same number of servos.csv rows (at least one), and servos.csv
  has no row for a trial that trials.csv does not have;
- with --runs / --trials-per-run / --servos-per-trial, those counts exactly (--runs counts
  runs, not rows).

Prints a one-line summary on stdout. Exit code 0 when every check passes, 1 when one fails (each
failure on its own line on stderr), 2 on bad usage, 77 when pandas is not installed (the ctest
skip code).
"""

import argparse
import json
import os
import sys

try:
    import pandas as pd
except ImportError:
    print("check_csv.py: pandas is not installed; skipping", file=sys.stderr)
    sys.exit(77)

GENES = ["g%02d" % i for i in range(1, 21)]
COLUMNS = {
    "trials.csv": [
        "study", "learner", "seed", "candidate", "trial", "evaluated", "rejected_reason",
        "speed_cm_s", "best_speed_cm_s", "best_true_speed_cm_s", "fell", "energy_j",
        "life_used_max", "life_used_sum", "winding_peak_c",
    ] + GENES,
    "runs.csv": [
        "study", "learner", "seed", "trials", "best_speed_cm_s", "best_true_speed_cm_s",
        "reached_target", "trials_to_target", "life_used_to_target", "life_used_final", "falls",
        "rejected",
    ],
    "servos.csv": [
        "study", "learner", "seed", "trial", "servo", "joint_type", "winding_peak_c",
        "housing_peak_c", "energy_j", "life_gear_wear", "life_gear_fatigue", "life_bearing",
        "life_brush", "life_insulation", "life_used",
    ],
}
RUN_KEY = ["study", "learner", "seed"]


def as_bool(series):
    """true/false, True/False, 1/0 as booleans; None where the text is none of them."""
    if series.dtype == bool:
        return series
    mapping = {"true": True, "false": False, "1": True, "0": False, "1.0": True, "0.0": False}
    return series.astype(str).str.strip().str.lower().map(mapping)


class Checker:
    def __init__(self):
        self.failures = []

    def fail(self, message):
        self.failures.append(message)

    def read(self, folder, name):
        path = os.path.join(folder, name)
        if not os.path.isfile(path):
            self.fail("%s: file not found" % path)
            return None
        try:
            table = pd.read_csv(path)
        except Exception as e:  # pandas raises several types for unreadable CSV
            self.fail("%s: does not parse with pandas: %s" % (path, e))
            return None
        for column in COLUMNS.get(name, []):
            if column not in table.columns:
                self.fail("%s:1: missing column '%s'" % (path, column))
        return table

    def unique(self, table, path, key):
        duplicated = table.duplicated(subset=key, keep=False)
        if duplicated.any():
            row = int(duplicated.to_numpy().nonzero()[0][0])
            self.fail("%s:%d: key (%s) is not unique" % (path, row + 2, ", ".join(key)))


def main(argv):
    parser = argparse.ArgumentParser(description="Check a wearlab study folder's CSV files.")
    parser.add_argument("study_dir")
    parser.add_argument("--runs", type=int, help="expected number of runs")
    parser.add_argument("--trials-per-run", type=int, help="expected evaluated trials per run")
    parser.add_argument("--servos-per-trial", type=int, help="expected servos.csv rows per trial")
    parser.add_argument("--require-summary", action="store_true", help="summary.csv must exist")
    args = parser.parse_args(argv)
    folder = args.study_dir
    if not os.path.isdir(folder):
        print("check_csv.py: error: %s is not a folder" % folder, file=sys.stderr)
        return 2

    c = Checker()
    trials = c.read(folder, "trials.csv")
    runs = c.read(folder, "runs.csv")
    servos = c.read(folder, "servos.csv")
    summary_path = os.path.join(folder, "summary.csv")
    summary = None
    if args.require_summary or os.path.exists(summary_path):
        summary = c.read(folder, "summary.csv")
        if summary is not None and "learner" not in summary.columns:
            c.fail("%s:1: missing column 'learner'" % summary_path)
    meta_path = os.path.join(folder, "meta.json")
    if os.path.exists(meta_path):
        try:
            with open(meta_path) as f:
                json.load(f)
        except ValueError as e:
            c.fail("%s: not valid JSON: %s" % (meta_path, e))
    columns_ok = not c.failures

    if columns_ok:
        tpath = os.path.join(folder, "trials.csv")
        rpath = os.path.join(folder, "runs.csv")
        spath = os.path.join(folder, "servos.csv")
        c.unique(trials, tpath, RUN_KEY + ["candidate"])
        per_target = "target_cm_s" in runs.columns
        c.unique(runs, rpath, RUN_KEY + (["target_cm_s"] if per_target else []))
        if per_target:
            target_sets = runs.groupby(RUN_KEY)["target_cm_s"].apply(lambda t: tuple(sorted(t)))
            if target_sets.nunique() > 1:
                c.fail("%s: runs have different targets: %s"
                       % (rpath, sorted(set(target_sets.tolist()))))
        if summary is not None and "target_cm_s" in summary.columns:
            c.unique(summary, summary_path, ["study", "learner", "target_cm_s"])
        runs_by_run = runs.drop_duplicates(subset=RUN_KEY)
        c.unique(servos, spath, RUN_KEY + ["trial", "servo"])

        # a trial index exactly for the evaluated candidates
        evaluated = as_bool(trials["evaluated"])
        if evaluated.isna().any():
            row = int(evaluated.isna().to_numpy().nonzero()[0][0])
            c.fail("%s:%d: column 'evaluated': %r is not a boolean"
                   % (tpath, row + 2, trials["evaluated"].iloc[row]))
        else:
            has_trial = trials["trial"].notna()
            mismatch = has_trial != evaluated.astype(bool)
            if mismatch.any():
                row = int(mismatch.to_numpy().nonzero()[0][0])
                c.fail("%s:%d: trial index %s but evaluated is %s (expected a trial index "
                       "exactly for evaluated candidates)"
                       % (tpath, row + 2, trials["trial"].iloc[row], trials["evaluated"].iloc[row]))
            reason = trials["rejected_reason"].fillna("").astype(str).str.strip()
            unexplained = ~evaluated.astype(bool) & (reason == "")
            if unexplained.any():
                row = int(unexplained.to_numpy().nonzero()[0][0])
                c.fail("%s:%d: rejected candidate without a rejected_reason" % (tpath, row + 2))

            # runs.csv agrees with trials.csv
            done = trials[evaluated.astype(bool)].groupby(RUN_KEY).size()
            proposed = trials.groupby(RUN_KEY).size()
            run_keys = set(map(tuple, runs[RUN_KEY].itertuples(index=False, name=None)))
            for key in proposed.index:
                if key not in run_keys:
                    c.fail("%s: no row for run %s of trials.csv" % (rpath, key))
            for i, row in runs_by_run.iterrows():
                key = tuple(row[k] for k in RUN_KEY)
                n = int(done.get(key, 0))
                if key not in proposed.index:
                    c.fail("%s:%d: run %s has no candidates in trials.csv" % (rpath, i + 2, key))
                elif int(row["trials"]) != n:
                    c.fail("%s:%d: trials = %s but trials.csv has %d evaluated candidates for %s"
                           % (rpath, i + 2, row["trials"], n, key))
                if args.trials_per_run is not None and n != args.trials_per_run:
                    c.fail("%s: run %s has %d evaluated trials (expected %d)"
                           % (tpath, key, n, args.trials_per_run))
            if args.runs is not None and len(runs_by_run) != args.runs:
                c.fail("%s: %d runs (expected %d)" % (rpath, len(runs_by_run), args.runs))

            # servos.csv: the same number of rows for every evaluated trial, and no others
            trial_keys = trials[evaluated.astype(bool)][RUN_KEY + ["trial"]].copy()
            trial_keys["trial"] = trial_keys["trial"].astype(float)
            servo_keys = servos[RUN_KEY + ["trial"]].copy()
            servo_keys["trial"] = servo_keys["trial"].astype(float)
            per_trial = servo_keys.groupby(RUN_KEY + ["trial"]).size()
            wanted = set(map(tuple, trial_keys.itertuples(index=False, name=None)))
            have = set(per_trial.index)
            for key in sorted(wanted - have, key=str)[:5]:
                c.fail("%s: no rows for evaluated trial %s" % (spath, key))
            for key in sorted(have - wanted, key=str)[:5]:
                c.fail("%s: rows for trial %s, which trials.csv does not have" % (spath, key))
            counts = set(per_trial.tolist())
            if len(counts) > 1:
                c.fail("%s: trials have different numbers of servo rows: %s"
                       % (spath, sorted(counts)))
            if args.servos_per_trial is not None and counts and counts != {args.servos_per_trial}:
                c.fail("%s: %s servo rows per trial (expected %d)"
                       % (spath, sorted(counts), args.servos_per_trial))

    if c.failures:
        for message in c.failures:
            print("check_csv.py: %s" % message, file=sys.stderr)
        return 1
    print("check_csv.py: %s: ok (trials.csv %d rows, runs.csv %d rows, servos.csv %d rows)"
          % (folder, len(trials), len(runs), len(servos)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

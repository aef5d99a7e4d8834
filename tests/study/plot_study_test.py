#!/usr/bin/python3
"""ctest driver for studies/plot_study.py and studies/check_csv.py on a synthetic study folder,
and checks of plot_study.py's Pareto front and bootstrap against hand-computed values.

Usage: python3 tests/study/plot_study_test.py --source REPO --tmp DIR
Exit code 0 when every check passes, 1 when one fails, 77 (skip) when matplotlib or pandas is
missing.
"""

import argparse
import importlib.util
import os
import shutil
import subprocess
import sys

try:
    import matplotlib  # noqa: F401
    import pandas  # noqa: F401
except ImportError as e:
    print("skipping: %s" % e)
    sys.exit(77)


def run(args, env):
    result = subprocess.run([sys.executable] + args, capture_output=True, text=True, env=env)
    return result.returncode, result.stdout, result.stderr


def load_plot_module(path):
    spec = importlib.util.spec_from_file_location("plot_study", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def check_pareto_front(plot, failures):
    # hand-made (life used, speed) points: lower life and higher speed are better
    life = [0.10, 0.20, 0.15, 0.30, 0.40, 0.20, 0.05, 0.40]
    speed = [30.0, 32.0, 29.0, 31.0, 35.0, 32.0, 25.0, 34.0]
    # by hand: 0.15/29 is dominated by 0.10/30, 0.30/31 by 0.20/32, 0.40/34 by 0.40/35, and
    # the second 0.20/32 repeats the first; the front by increasing life is points 6, 0, 1, 4
    front = plot.pareto_front(life, speed)
    if front != [6, 0, 1, 4]:
        failures.append("pareto_front of the hand-made points is %r (expected [6, 0, 1, 4])"
                        % front)
    # one point is its own front; a strictly improving chain is all front
    if plot.pareto_front([0.5], [20.0]) != [0]:
        failures.append("pareto_front of one point is not that point")
    if plot.pareto_front([0.3, 0.1, 0.2], [3.0, 1.0, 2.0]) != [1, 2, 0]:
        failures.append("pareto_front of a trade-off chain is not the whole chain by life")


def check_bootstrap(plot, failures):
    values = [31.2, 29.8, 33.5, 30.1, 32.7, 28.9, 34.0, 30.6, 31.9, 29.5]
    low, median, high = plot.bootstrap_median_ci(values)
    # the median of the ten values, by hand: (30.6 + 31.2) / 2
    if abs(median - 30.9) > 1e-12:
        failures.append("bootstrap_median_ci median %r (expected 30.9)" % median)
    if not (low <= median <= high) or not (low < high):
        failures.append("bootstrap interval [%r, %r] does not contain the median %r"
                        % (low, high, median))
    # resampled medians lie between the smallest and largest value
    if low < min(values) or high > max(values):
        failures.append("bootstrap interval [%r, %r] leaves the data's range" % (low, high))
    if plot.bootstrap_median_ci(values) != (low, median, high):
        failures.append("bootstrap_median_ci is not reproducible")
    # two values a < b: a resample's median is a, (a + b) / 2 or b with probability 1/4, 1/2,
    # 1/4, so the 2.5 % and 97.5 % quantiles of the medians are a and b
    if plot.bootstrap_median_ci([20.0, 10.0]) != (10.0, 15.0, 20.0):
        failures.append("bootstrap of [20, 10] is %r (expected (10, 15, 20))"
                        % (plot.bootstrap_median_ci([20.0, 10.0]),))
    # constant data: every resampled median is the constant; NaN is dropped
    if plot.bootstrap_median_ci([27.5, 27.5, 27.5, float("nan")]) != (27.5, 27.5, 27.5):
        failures.append("bootstrap of constant data is not the constant")


def check_colours(plot, failures):
    # every learner name and shipped label gets its own colour, whatever else the study holds
    names = plot.LEARNER_ORDER + ["my-learner", "zz-other"]
    order, colours = plot.learner_colours(names)
    if sorted(order) != sorted(names):
        failures.append("learner_colours lost or added learners: %s" % order)
    if len(set(colours.values())) != len(names):
        failures.append("two learners share a colour: %s" % colours)
    _, alone = plot.learner_colours(["deal-wear", "deal"])
    if alone["deal-wear"] != colours["deal-wear"]:
        failures.append("a learner's colour depends on the other learners of the study")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True)
    parser.add_argument("--tmp", required=True)
    args = parser.parse_args()
    shutil.rmtree(args.tmp, ignore_errors=True)
    os.makedirs(args.tmp)
    env = dict(os.environ, MPLBACKEND="Agg", MPLCONFIGDIR=os.path.join(args.tmp, "mplconfig"))
    plot = os.path.join(args.source, "studies", "plot_study.py")
    check = os.path.join(args.source, "studies", "check_csv.py")
    make = os.path.join(args.source, "tests", "study", "make_synthetic_study.py")
    failures = []

    # a synthetic study: 3 learners x 4 seeds x 12 trials, 12 servos
    study = os.path.join(args.tmp, "study")
    code, _, err = run([make, study, "--seeds", "4", "--trials", "12"], env)
    if code != 0:
        print("make_synthetic_study.py failed: %s" % err)
        return 1

    # its CSVs pass the column and consistency checks, with the right counts (runs.csv has a
    # row per run and target)
    code, out, err = run([check, study, "--runs", "12", "--trials-per-run", "12",
                          "--servos-per-trial", "12", "--require-summary"], env)
    if code != 0:
        failures.append("check_csv.py rejected the synthetic study: %s" % err)

    # every figure is written as SVG, PDF and PNG (the default formats)
    figures = os.path.join(args.tmp, "figures")
    code, out, err = run([plot, study, "--out", figures], env)
    if code != 0:
        failures.append("plot_study.py exited %d: %s" % (code, err))
    names = ["convergence", "speed_vs_trials", "speed_vs_life", "ecdf_trials_to_target",
             "ecdf_life_to_target", "wear_heatmap", "servo_life_heatmap"]
    magic = {"svg": None, "pdf": b"%PDF-", "png": b"\x89PNG\r\n\x1a\n"}
    for name in names:
        for ext, start in magic.items():
            path = os.path.join(figures, name + "." + ext)
            if not os.path.isfile(path) or os.path.getsize(path) == 0:
                failures.append("missing %s" % path)
                continue
            with open(path, "rb") as f:
                head = f.read(4096)
            if (start is not None and not head.startswith(start)) or (
                    start is None and b"<svg" not in head):
                failures.append("%s is not a %s file" % (path, ext.upper()))
    if sorted(out.split()) != sorted(os.path.join(figures, n + "." + e)
                                     for n in names for e in magic):
        failures.append("plot_study.py listed %r" % out)

    # the same input gives the same bytes in every format
    again = os.path.join(args.tmp, "figures_again")
    code, _, err = run([plot, study, "--out", again], env)
    if code != 0:
        failures.append("plot_study.py (second run) exited %d: %s" % (code, err))
    else:
        for name in names:
            for ext in magic:
                with open(os.path.join(figures, name + "." + ext), "rb") as a, \
                        open(os.path.join(again, name + "." + ext), "rb") as b:
                    if a.read() != b.read():
                        failures.append("%s.%s differs between two runs on the same input"
                                        % (name, ext))

    # --formats picks the formats, and an unknown one is bad input
    only_svg = os.path.join(args.tmp, "only_svg")
    code, out, err = run([plot, study, "--out", only_svg, "--formats", "svg"], env)
    if code != 0 or sorted(os.listdir(only_svg)) != sorted(n + ".svg" for n in names):
        failures.append("--formats svg: exit %d, wrote %r" % (
            code, sorted(os.listdir(only_svg)) if os.path.isdir(only_svg) else None))
    code, _, err = run([plot, study, "--out", only_svg, "--formats", "eps"], env)
    if code != 2 or "eps" not in err:
        failures.append("--formats eps: exit %d, %r" % (code, err))

    # the Pareto front and the bootstrap interval, called directly
    module = load_plot_module(plot)
    check_pareto_front(module, failures)
    check_colours(module, failures)
    check_bootstrap(module, failures)

    # a missing column in runs.csv, servos.csv or summary.csv exits 2 naming file and column
    for table, column in (("runs.csv", "target_cm_s"), ("servos.csv", "life_gear_fatigue"),
                          ("summary.csv", "a12_vs_deal")):
        folder = os.path.join(args.tmp, "no_" + column)
        shutil.copytree(study, folder)
        frame = pandas.read_csv(os.path.join(folder, table))
        frame.drop(columns=[column]).to_csv(os.path.join(folder, table), index=False)
        code, _, err = run([plot, folder, "--out", os.path.join(folder, "figures")], env)
        if code != 2 or table not in err or "'%s'" % column not in err:
            failures.append("plot_study.py without %s in %s: exit %d, %r"
                            % (column, table, code, err))

    # a folder without runs.csv is bad input (exit 2) naming the file
    broken = os.path.join(args.tmp, "no_runs")
    shutil.copytree(study, broken)
    os.remove(os.path.join(broken, "runs.csv"))
    code, _, err = run([plot, broken], env)
    if code != 2 or "runs.csv" not in err:
        failures.append("plot_study.py without runs.csv: exit %d, %r" % (code, err))

    # a trials.csv without a column fails check_csv.py naming the column
    dropped = os.path.join(args.tmp, "no_column")
    shutil.copytree(study, dropped)
    trials = pandas.read_csv(os.path.join(dropped, "trials.csv"))
    trials.drop(columns=["best_true_speed_cm_s"]).to_csv(os.path.join(dropped, "trials.csv"),
                                                         index=False)
    code, _, err = run([check, dropped], env)
    if code != 1 or "missing column 'best_true_speed_cm_s'" not in err:
        failures.append("check_csv.py without a column: exit %d, %r" % (code, err))
    code, _, err = run([plot, dropped], env)
    if code != 2 or "best_true_speed_cm_s" not in err:
        failures.append("plot_study.py without a column: exit %d, %r" % (code, err))

    # a rejected candidate given a trial index is caught
    bad = os.path.join(args.tmp, "rejected_with_trial")
    shutil.copytree(study, bad)
    trials = pandas.read_csv(os.path.join(bad, "trials.csv"))
    rejected = trials.index[trials["rejected_reason"].notna()][0]
    trials.loc[rejected, "trial"] = 99
    trials.to_csv(os.path.join(bad, "trials.csv"), index=False)
    code, _, err = run([check, bad], env)
    if code != 1 or "exactly for evaluated candidates" not in err:
        failures.append("check_csv.py with a rejected trial index: exit %d, %r" % (code, err))

    for message in failures:
        print("FAIL: " + message)
    if not failures:
        print("plot_study.py and check_csv.py: all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Draws the figures of a wearlab study's output folder, as SVG, PDF and PNG.

Usage: /usr/bin/python3 studies/plot_study.py DIR [--out FIGDIR] [--formats svg,pdf,png]

Reads DIR/trials.csv, DIR/runs.csv (one row per run and target, `target_cm_s`),
DIR/servos.csv and DIR/summary.csv (one row per learner and target) with the columns of
DESIGN.md, "A study's output folder", and writes to FIGDIR (default: DIR):

- convergence          best true speed of the incumbent against physical trials: median over
                       seeds with the percentile-bootstrap 95 % interval of that median (10000
                       resamples of the seeds, fixed generator seed), per learner, and the
                       spec's fixed targets as dashed horizontal lines;
- speed_vs_trials      the same curves with the interquartile band over seeds instead;
- speed_vs_life        best true speed against life used (max over servos): each run's end
                       point, each learner's Pareto front over those end points (higher speed
                       and lower life used are better; a point is on the front when no other
                       point of the learner is at least as good in both and better in one), and
                       the median trajectory over seeds, thin;
- ecdf_trials_to_target  one panel per target: ECDF over runs of the physical trials to reach
                       it; runs that never reach it count in the denominator but never step, so
                       a curve ends at the learner's success rate (COCO's convention); the
                       legend gives A12 against DEAL and the Holm-corrected Wilcoxon p-value
                       from summary.csv;
- ecdf_life_to_target  the same for the life used to reach each target;
- wear_heatmap         servo x mechanism, one panel per learner: median over runs of the life
                       each mechanism had used at the run's last trial (servos.csv life_*), on
                       one shared colour scale, logarithmic when the values span more than two
                       decades;
- servo_life_heatmap   total life used per servo at the end of a run, median over seeds,
                       learner x servo.

Quantiles are pandas'/numpy's default (linear interpolation, Hyndman & Fan type 7), the
definition src/study/statistics.h uses. Life used is the fraction of a servo's rated life
consumed so far (0 new, 1 worn out). A learner has the same colour in every figure (a fixed
order of the learner names of DESIGN.md, then any others alphabetically). The same input gives
the same bytes in every format (fixed bootstrap seed, svg.hashsalt, no dates in the metadata).

Prints the files it wrote, one per line, on stdout. Exit code 0 on success, 2 on bad input (a
missing file or column, a study without evaluated trials), 1 on an internal failure.
"""

import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

GENES = ["g%02d" % i for i in range(1, 21)]
TRIALS_COLUMNS = [
    "study", "learner", "seed", "candidate", "trial", "evaluated", "rejected_reason",
    "speed_cm_s", "best_speed_cm_s", "best_true_speed_cm_s", "fell", "energy_j",
    "life_used_max", "life_used_sum", "winding_peak_c",
] + GENES
RUNS_COLUMNS = [
    "study", "learner", "seed", "trials", "best_speed_cm_s", "best_true_speed_cm_s",
    "target_cm_s", "reached_target", "trials_to_target", "life_used_to_target",
    "life_used_final", "falls", "rejected",
]
MECHANISMS = [
    ("life_gear_wear", "gear wear"), ("life_gear_fatigue", "gear fatigue"),
    ("life_bearing", "bearing"), ("life_brush", "brush"), ("life_insulation", "insulation"),
]
SERVOS_COLUMNS = [
    "study", "learner", "seed", "trial", "servo", "joint_type", "winding_peak_c",
    "housing_peak_c", "energy_j",
] + [m for m, _ in MECHANISMS] + ["life_used"]
SUMMARY_COLUMNS = [
    "learner", "target_cm_s", "p_wilcoxon_holm", "a12_vs_deal", "p_wilcoxon_holm_life_to_target",
    "a12_vs_deal_life_to_target",
]

# learner names of DESIGN.md and the labels of the shipped specs, in the order that fixes their
# colours; eighteen distinct colours (matplotlib's tab10, then ColorBrewer's Dark2)
LEARNER_ORDER = [
    "deal", "ga", "hill-climbing", "cmaes", "one-plus-one-es", "policy-gradient",
    "bayesian-optimization", "random-search", "deal-wear", "deal-first-phase", "deal-no-screen",
]
PALETTE = [
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf", "#e7298a", "#d95f02", "#7570b3", "#1b9e77", "#66a61e", "#e6ab02",
    "#a6761d", "#666666",
]
SERVO_ORDER = ["leg%s%d" % (leg, j) for leg in ("LF", "RF", "LH", "RH") for j in (1, 2, 3)]
FORMATS = ("svg", "pdf", "png")

LIFE_LABEL = "life used, max over servos (fraction of rated life)"
BOOTSTRAP_RESAMPLES = 10000
BOOTSTRAP_SEED = 20261217


class BadInput(Exception):
    """A problem with the study folder (exit code 2)."""


def read_table(folder, name, columns):
    path = os.path.join(folder, name)
    if not os.path.isfile(path):
        raise BadInput("%s: file not found (expected the study's %s)" % (path, name))
    try:
        table = pd.read_csv(path)
    except Exception as e:  # pandas raises several types for unreadable CSV
        raise BadInput("%s: cannot parse as CSV: %s" % (path, e))
    missing = [c for c in columns if c not in table.columns]
    if missing:
        raise BadInput("%s:1: missing column%s %s" % (
            path, "s" if len(missing) > 1 else "", ", ".join("'%s'" % c for c in missing)))
    return table


def as_bool(series, path, column):
    """true/false, True/False, 1/0 (as pandas may have read them) as booleans."""
    if series.dtype == bool:
        return series
    mapping = {"true": True, "false": False, "1": True, "0": False, "1.0": True, "0.0": False}
    text = series.astype(str).str.strip().str.lower()
    bad = ~text.isin(list(mapping))
    if bad.any():
        row = int(np.flatnonzero(bad.to_numpy())[0])
        raise BadInput("%s:%d: column '%s': %r is not a boolean (expected true/false or 1/0)"
                       % (path, row + 2, column, series.iloc[row]))
    return text.map(mapping).astype(bool)


def learner_colours(learners):
    known = [l for l in LEARNER_ORDER if l in learners]
    others = sorted(l for l in learners if l not in LEARNER_ORDER)
    colours = {}
    for name in known:
        colours[name] = PALETTE[LEARNER_ORDER.index(name) % len(PALETTE)]
    for i, name in enumerate(others):
        colours[name] = PALETTE[(len(LEARNER_ORDER) + i) % len(PALETTE)]
    return known + others, colours


def quartiles(frame):
    """Median and interquartile range across the columns of `frame`, row by row."""
    return (frame.quantile(0.25, axis=1), frame.median(axis=1), frame.quantile(0.75, axis=1))


def bootstrap_median_ci(values, resamples=BOOTSTRAP_RESAMPLES, seed=BOOTSTRAP_SEED, level=0.95):
    """Median of the finite `values` and the percentile-bootstrap interval of that median.

    Draws `resamples` samples of the same size with replacement from a generator seeded with
    `seed` (so the same values always give the same interval) and returns (low, median, high),
    low and high the (1 - level)/2 and (1 + level)/2 quantiles (type 7) of the resampled
    medians. NaN for all three when no value is finite.
    """
    x = np.asarray(values, dtype=float)
    x = x[np.isfinite(x)]
    if len(x) == 0:
        return (math.nan, math.nan, math.nan)
    rng = np.random.default_rng(seed)
    draws = x[rng.integers(0, len(x), size=(resamples, len(x)))]
    medians = np.median(draws, axis=1)
    tail = (1.0 - level) / 2.0
    return (float(np.quantile(medians, tail)), float(np.median(x)),
            float(np.quantile(medians, 1.0 - tail)))


def pareto_front(life, speed):
    """Indices of the non-dominated points, by increasing life used.

    A point (life, speed) is dominated when another has life <= and speed >= with one of them
    strict; lower life and higher speed are better. Identical points appear once.
    """
    life = np.asarray(life, dtype=float)
    speed = np.asarray(speed, dtype=float)
    order = sorted(range(len(life)), key=lambda i: (life[i], -speed[i], i))
    front = []
    best = -math.inf
    for i in order:
        if speed[i] > best:
            front.append(i)
            best = speed[i]
    return front


def target_lines(ax, targets):
    for t in targets:
        ax.axhline(t, color="0.45", linestyle="--", linewidth=0.8, zorder=1)
        ax.annotate("%g cm/s" % t, xy=(1.0, t), xycoords=("axes fraction", "data"),
                    xytext=(2, 0), textcoords="offset points", va="center", fontsize=7,
                    color="0.35")


def speed_curves(trials, learner):
    rows = trials[trials["learner"] == learner]
    return rows.pivot_table(index="trial", columns="seed", values="best_true_speed_cm_s",
                            aggfunc="last")


def plot_convergence(trials, learners, colours, targets):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for learner in learners:
        curves = speed_curves(trials, learner)
        if curves.empty:
            continue
        bands = np.array([bootstrap_median_ci(curves.loc[t].to_numpy()) for t in curves.index])
        x = curves.index.to_numpy(dtype=float)
        ax.plot(x, bands[:, 1], color=colours[learner],
                label="%s (%d seeds)" % (learner, curves.shape[1]))
        ax.fill_between(x, bands[:, 0], bands[:, 2], color=colours[learner], alpha=0.2,
                        linewidth=0)
    target_lines(ax, targets)
    ax.set_xlabel("physical trials")
    ax.set_ylabel("best true speed (cm/s)")
    ax.set_title("Incumbent's noise-free speed: median over seeds, bootstrap 95 % interval",
                 fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    return fig


def plot_speed_vs_trials(trials, learners, colours, targets):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for learner in learners:
        curves = speed_curves(trials, learner)
        if curves.empty:
            continue
        low, mid, high = quartiles(curves)
        x = curves.index.to_numpy(dtype=float)
        ax.plot(x, mid.to_numpy(), color=colours[learner],
                label="%s (%d seeds)" % (learner, curves.shape[1]))
        ax.fill_between(x, low.to_numpy(), high.to_numpy(), color=colours[learner], alpha=0.2,
                        linewidth=0)
    target_lines(ax, targets)
    ax.set_xlabel("physical trials")
    ax.set_ylabel("best true speed (cm/s)")
    ax.set_title("Incumbent's noise-free speed: median and IQR over seeds", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    return fig


def plot_speed_vs_life(trials, run_ends, learners, colours, targets):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    life_max = float(trials["life_used_max"].max())
    grid = np.linspace(0.0, life_max if life_max > 0 else 1.0, 200)
    for learner in learners:
        rows = trials[trials["learner"] == learner]
        columns = []
        for _, run in rows.groupby("seed", sort=True):
            run = run.sort_values("trial")
            life = run["life_used_max"].cummax().to_numpy(dtype=float)
            speed = run["best_true_speed_cm_s"].to_numpy(dtype=float)
            # the incumbent's speed at each grid point: last trial with life <= g, within the run
            at = np.searchsorted(life, grid, side="right") - 1
            values = np.where(at >= 0, speed[np.clip(at, 0, len(speed) - 1)], np.nan)
            values[grid > life[-1]] = np.nan
            columns.append(values)
        if columns:
            curves = pd.DataFrame(np.column_stack(columns), index=grid)
            # where at least half of the runs are still going
            enough = curves.notna().sum(axis=1) >= max(1, math.ceil(curves.shape[1] / 2))
            ax.plot(curves.index[enough].to_numpy(), curves[enough].median(axis=1).to_numpy(),
                    color=colours[learner], linewidth=0.8, alpha=0.5)
        ends = run_ends[run_ends["learner"] == learner]
        if ends.empty:
            continue
        life = ends["life_used_final"].to_numpy(dtype=float)
        speed = ends["best_true_speed_cm_s"].to_numpy(dtype=float)
        ax.scatter(life, speed, color=colours[learner], s=16, marker="o", zorder=3, alpha=0.8)
        front = pareto_front(life, speed)
        ax.step(life[front], speed[front], where="post", color=colours[learner], linewidth=1.8,
                zorder=4, label="%s (%d runs, %d on the front)" % (learner, len(life), len(front)))
    target_lines(ax, targets)
    ax.set_xlabel(LIFE_LABEL)
    ax.set_ylabel("best true speed (cm/s)")
    ax.set_title("Speed against wear: run ends, Pareto fronts (bold), median paths (thin)",
                 fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    return fig


def comparison_label(summary, learner, target, p_column, a12_column):
    """' A12 0.31, p 0.02' from summary.csv for a learner other than DEAL, else ''."""
    row = summary[(summary["learner"] == learner) & np.isclose(summary["target_cm_s"], target)]
    if row.empty:
        return ""
    a12 = pd.to_numeric(row[a12_column], errors="coerce").iloc[0]
    p = pd.to_numeric(row[p_column], errors="coerce").iloc[0]
    if not (np.isfinite(a12) and np.isfinite(p)):
        return ""
    return ", A12 %.2f, p %.2g" % (a12, p)


def plot_ecdf(runs, summary, learners, colours, targets, column, extent_column, xlabel, title,
              p_column, a12_column):
    columns = min(len(targets), 4)
    lines = int(math.ceil(len(targets) / columns))
    fig, axes = plt.subplots(lines, columns, figsize=(3.4 * columns + 0.6, 3.2 * lines + 0.6),
                             sharey=True, squeeze=False)
    x_end = float(pd.to_numeric(runs[extent_column], errors="coerce").max())
    for k, target in enumerate(targets):
        ax = axes[k // columns][k % columns]
        at_target = runs[np.isclose(runs["target_cm_s"], target)]
        for learner in learners:
            rows = at_target[at_target["learner"] == learner]
            n = len(rows)
            if n == 0:
                continue
            values = pd.to_numeric(rows[column], errors="coerce").to_numpy(dtype=float)
            values = np.where(rows["reached_target"].to_numpy(), values, np.inf)
            finite = np.sort(values[np.isfinite(values)])
            fractions = np.arange(1, len(finite) + 1) / n
            x = np.concatenate([[0.0], finite, [max(x_end, finite[-1] if len(finite) else 0.0)]])
            y = np.concatenate([[0.0], fractions, [fractions[-1] if len(fractions) else 0.0]])
            ax.step(x, y, where="post", color=colours[learner],
                    label="%s %d/%d%s" % (learner, len(finite), n, comparison_label(
                        summary, learner, target, p_column, a12_column)))
        ax.set_title("target %g cm/s" % target, fontsize=9)
        ax.set_xlabel(xlabel, fontsize=8)
        ax.set_ylim(-0.02, 1.02)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="lower right", fontsize=6)
        if k % columns == 0:
            ax.set_ylabel("fraction of runs at target")
    for k in range(len(targets), lines * columns):
        axes[k // columns][k % columns].set_visible(False)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig


def last_servo_rows(servos):
    """Each run's rows of its last logged trial."""
    ordered = servos.sort_values(["learner", "seed", "trial"], kind="stable")
    return ordered.groupby(["learner", "seed", "servo"], sort=False).tail(1)


def servo_order(servos):
    present = set(servos["servo"])
    order = [s for s in SERVO_ORDER if s in present]
    return order + [s for s in pd.unique(servos["servo"]) if s not in order]


def annotate_cells(ax, table, vmax, norm=None):
    """Each finite cell's value, white on dark cells and black on light ones."""
    for i in range(table.shape[0]):
        for j in range(table.shape[1]):
            v = table[i, j]
            if np.isfinite(v):
                dark = norm(v) < 0.6 if norm is not None else v < 0.6 * vmax
                ax.text(j, i, "%.2g" % v, ha="center", va="center", fontsize=5.5,
                        color="white" if dark else "black")


def plot_wear_heatmap(servos, learners, colours):
    last = last_servo_rows(servos)
    servos_order = servo_order(servos)
    rows = [l for l in learners if l in set(last["learner"])]
    tables = {}
    for learner in rows:
        medians = last[last["learner"] == learner].groupby("servo")[[m for m, _ in MECHANISMS]]
        tables[learner] = medians.median().reindex(servos_order).to_numpy(dtype=float)
    positive = np.concatenate([t[np.isfinite(t) & (t > 0)] for t in tables.values()] + [[]])
    vmax = float(positive.max()) if len(positive) else 1.0
    # mechanisms can differ by orders of magnitude: a log scale when they span over two decades
    log_scale = len(positive) > 0 and vmax / float(positive.min()) > 100.0
    norm = (matplotlib.colors.LogNorm(vmin=max(float(positive.min()), vmax * 1e-6), vmax=vmax)
            if log_scale else matplotlib.colors.Normalize(vmin=0.0, vmax=vmax))
    cmap = matplotlib.colormaps["viridis"].copy()
    cmap.set_bad("0.85")  # zero on a log scale
    fig, axes = plt.subplots(1, len(rows), figsize=(max(6.0, 2.6 * len(rows) + 1.6),
                                                    0.3 * len(servos_order) + 2.6),
                             sharey=True, squeeze=False, layout="constrained")
    image = None
    for k, learner in enumerate(rows):
        ax = axes[0][k]
        image = ax.imshow(tables[learner], aspect="auto", cmap=cmap, norm=norm)
        annotate_cells(ax, tables[learner], vmax, norm)
        ax.set_xticks(range(len(MECHANISMS)))
        ax.set_xticklabels([label for _, label in MECHANISMS], rotation=60, ha="right",
                           fontsize=8)
        ax.set_yticks(range(len(servos_order)))
        ax.set_yticklabels(servos_order, fontsize=8)
        ax.set_title(learner, color=colours[learner], fontweight="bold", fontsize=9)
    axes[0][0].set_ylabel("servo")
    fig.suptitle("Life used per servo and mechanism at the end of a run\n(median over runs%s)"
                 % (", log colour scale, grey = 0" if log_scale else ""), fontsize=10)
    bar = fig.colorbar(image, ax=axes[0].tolist())
    bar.set_label("life used (fraction of rated life)")
    return fig


def plot_servo_heatmap(servos, learners, colours):
    last = last_servo_rows(servos)
    table = last.groupby(["learner", "servo"])["life_used"].median().unstack("servo")
    order = servo_order(servos)
    rows = [l for l in learners if l in table.index]
    table = table.reindex(index=rows, columns=order)
    fig, ax = plt.subplots(figsize=(max(6.0, 0.6 * len(order) + 2.5), 0.55 * len(rows) + 2.2))
    values = table.to_numpy(dtype=float)
    image = ax.imshow(values, aspect="auto", cmap="viridis")
    ax.set_xticks(range(len(order)))
    ax.set_xticklabels(order, rotation=60, ha="right")
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels(rows)
    for label, name in zip(ax.get_yticklabels(), rows):
        label.set_color(colours[name])
        label.set_fontweight("bold")
    annotate_cells(ax, values, np.nanmax(values) if np.isfinite(values).any() else 0.0)
    ax.set_xlabel("servo")
    ax.set_ylabel("learner")
    ax.set_title("Life used per servo at the end of a run (median over seeds)")
    bar = fig.colorbar(image, ax=ax)
    bar.set_label("life used (fraction of rated life)")
    fig.tight_layout()
    return fig


def numeric(table, path, column):
    values = pd.to_numeric(table[column], errors="coerce")
    bad = values.isna() & table[column].notna()
    if bad.any():
        row = int(np.flatnonzero(bad.to_numpy())[0])
        raise BadInput("%s:%d: column '%s': %r is not a number"
                       % (path, row + 2, column, table[column].iloc[row]))
    return values


def save(fig, path, fmt):
    if fmt == "svg":
        fig.savefig(path, format="svg", metadata={"Date": None})
    elif fmt == "pdf":
        fig.savefig(path, format="pdf", metadata={"CreationDate": None, "ModDate": None})
    else:
        fig.savefig(path, format="png", dpi=150, metadata={"Software": None})


def main(argv):
    parser = argparse.ArgumentParser(description="Draw the figures of a wearlab study folder.")
    parser.add_argument("study_dir", help="the study's output folder (trials.csv, runs.csv, ...)")
    parser.add_argument("--out", help="folder for the figures (default: the study folder)")
    parser.add_argument("--formats", default=",".join(FORMATS),
                        help="comma-separated, from: %s" % ", ".join(FORMATS))
    args = parser.parse_args(argv)
    formats = [f.strip() for f in args.formats.split(",") if f.strip()]
    for f in formats:
        if f not in FORMATS:
            raise BadInput("--formats: %r (expected some of %s)" % (f, ", ".join(FORMATS)))
    if not formats:
        raise BadInput("--formats: empty (expected some of %s)" % ", ".join(FORMATS))
    folder = args.study_dir
    out = args.out or folder

    trials = read_table(folder, "trials.csv", TRIALS_COLUMNS)
    runs = read_table(folder, "runs.csv", RUNS_COLUMNS)
    servos = read_table(folder, "servos.csv", SERVOS_COLUMNS)
    summary = read_table(folder, "summary.csv", SUMMARY_COLUMNS)
    trials_path = os.path.join(folder, "trials.csv")
    runs_path = os.path.join(folder, "runs.csv")
    servos_path = os.path.join(folder, "servos.csv")
    summary_path = os.path.join(folder, "summary.csv")
    trials["evaluated"] = as_bool(trials["evaluated"], trials_path, "evaluated")
    runs["reached_target"] = as_bool(runs["reached_target"], runs_path, "reached_target")
    evaluated = trials[trials["evaluated"] & trials["trial"].notna()].copy()
    if evaluated.empty:
        raise BadInput("%s: no evaluated trials (expected at least one row with a trial index)"
                       % trials_path)
    for c in ("trial", "best_true_speed_cm_s", "life_used_max"):
        evaluated[c] = numeric(evaluated, trials_path, c)
    for c in ("target_cm_s", "best_true_speed_cm_s", "life_used_final"):
        runs[c] = numeric(runs, runs_path, c)
    summary["target_cm_s"] = numeric(summary, summary_path, "target_cm_s")
    if len(servos) == 0:
        raise BadInput("%s: no rows (expected one per trial and servo)" % servos_path)
    for c in ["trial"] + [m for m, _ in MECHANISMS] + ["life_used"]:
        servos[c] = numeric(servos, servos_path, c)
    if runs["target_cm_s"].isna().any():
        row = int(np.flatnonzero(runs["target_cm_s"].isna().to_numpy())[0])
        raise BadInput("%s:%d: column 'target_cm_s' is empty (expected the target's speed)"
                       % (runs_path, row + 2))
    targets = sorted(set(runs["target_cm_s"].tolist()))
    # the target-independent columns, once per run
    run_ends = runs.drop_duplicates(subset=["study", "learner", "seed"])

    learners, colours = learner_colours(set(trials["learner"]) | set(runs["learner"]))
    os.makedirs(out, exist_ok=True)

    # reproducible files: fixed SVG ids, no dates
    plt.rcParams["svg.hashsalt"] = "wearlab"
    figures = [
        ("convergence", lambda: plot_convergence(evaluated, learners, colours, targets)),
        ("speed_vs_trials", lambda: plot_speed_vs_trials(evaluated, learners, colours, targets)),
        ("speed_vs_life", lambda: plot_speed_vs_life(evaluated, run_ends, learners, colours,
                                                     targets)),
        ("ecdf_trials_to_target", lambda: plot_ecdf(
            runs, summary, learners, colours, targets, "trials_to_target", "trials",
            "physical trials to target",
            "Trials to target (ECDF over runs; runs that never reach it do not step; "
            "A12 and Holm p vs DEAL)", "p_wilcoxon_holm", "a12_vs_deal")),
        ("ecdf_life_to_target", lambda: plot_ecdf(
            runs, summary, learners, colours, targets, "life_used_to_target", "life_used_final",
            "life used to target (max over servos)",
            "Life used to target (ECDF over runs; runs that never reach it do not step; "
            "A12 and Holm p vs DEAL)", "p_wilcoxon_holm_life_to_target",
            "a12_vs_deal_life_to_target")),
        ("wear_heatmap", lambda: plot_wear_heatmap(servos, learners, colours)),
        ("servo_life_heatmap", lambda: plot_servo_heatmap(servos, learners, colours)),
    ]
    for name, draw in figures:
        fig = draw()
        for f in formats:
            path = os.path.join(out, "%s.%s" % (name, f))
            save(fig, path, f)
            print(path)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except BadInput as e:
        print("plot_study.py: error: %s" % e, file=sys.stderr)
        sys.exit(2)
    except Exception as e:  # anything else is a defect of the script
        print("plot_study.py: internal error: %s: %s" % (type(e).__name__, e), file=sys.stderr)
        sys.exit(1)

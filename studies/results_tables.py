#!/usr/bin/python3
"""Writes the tables of a study's summary.csv as Markdown, and checks that a document's tables
are the ones the CSV gives (so that docs/results.md cannot drift from the study it reports).

Usage:
  /usr/bin/python3 studies/results_tables.py SUMMARY_CSV               # print the tables
  /usr/bin/python3 studies/results_tables.py SUMMARY_CSV --update DOC  # rewrite DOC's tables
  /usr/bin/python3 studies/results_tables.py SUMMARY_CSV --check DOC   # exit 1 if they differ

The tables sit in DOC between the lines `<!-- results-tables:begin -->` and
`<!-- results-tables:end -->`; everything else in DOC is left alone. With `--name NAME` the
lines are `<!-- results-tables:begin NAME -->` and `<!-- results-tables:end NAME -->`, so one
document can hold the tables of several studies.

Tables:
- per learner (target-independent): runs, median best true speed with its 95 % bootstrap
  interval, median life used at the end of the budget with its interval, the share of proposals
  rejected, and the paired comparison with the reference learner (Wilcoxon signed-rank p after
  Holm's correction, A12 = probability of being better than the reference);
- per learner and target: runs that reached it, median trials to it and its interval, aRT,
  median life used to it, and the paired comparisons for trials and life to the target.

Numbers are printed with fixed digits; "never" is an infinite median (fewer than half the runs
reached the target), "-" an empty cell (the reference learner's own comparisons).

Exit code 0 on success, 1 when --check finds a difference, 2 on bad input (a missing file, a
missing column, a document without the markers).
"""

import argparse
import csv
import math
import sys

def markers(name):
    """The lines around the tables of study `name` ('' for a document's only study)."""
    suffix = " " + name if name else ""
    return "<!-- results-tables:begin%s -->" % suffix, "<!-- results-tables:end%s -->" % suffix

LEARNER_COLUMNS = [
    "learner", "runs", "reference",
    "best_true_speed_cm_s_median", "best_true_speed_cm_s_ci_low", "best_true_speed_cm_s_ci_high",
    "life_used_final_median", "life_used_final_ci_low", "life_used_final_ci_high",
    "rejected_fraction", "p_wilcoxon_holm_best_speed", "a12_vs_deal_best_speed",
    "p_wilcoxon_holm_life_final", "a12_vs_deal_life_final",
]
TARGET_COLUMNS = [
    "learner", "target_cm_s", "runs", "reached_target",
    "trials_to_target_median", "trials_to_target_ci_low", "trials_to_target_ci_high",
    "trials_to_target_art", "life_used_to_target_median", "p_wilcoxon_holm", "a12_vs_deal",
    "p_wilcoxon_holm_life_to_target", "a12_vs_deal_life_to_target",
]


class BadInput(Exception):
    pass


def number(text, digits):
    """A cell as fixed-point text: '-' when empty, 'never' when infinite."""
    if text is None or text == "":
        return "-"
    value = float(text)
    if math.isnan(value):
        return "-"
    if math.isinf(value):
        return "never"
    return "%.*f" % (digits, value)


def percent(text, digits=3):
    """A life-used fraction in percent (the column header says [%])."""
    if text is None or text == "" or math.isinf(float(text)) or math.isnan(float(text)):
        return number(text, digits)
    return "%.*f" % (digits, 100.0 * float(text))


def interval(row, stem, digits, as_percent=False):
    show = percent if as_percent else number
    return "%s (%s–%s)" % (show(row[stem + "_median"], digits), show(row[stem + "_ci_low"], digits),
                           show(row[stem + "_ci_high"], digits))


def read_summary(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise BadInput("%s: cannot read (%s)" % (path, e.strerror))
    if not rows:
        raise BadInput("%s: no rows" % path)
    for column in set(LEARNER_COLUMNS + TARGET_COLUMNS):
        if column not in rows[0]:
            raise BadInput("%s:1: missing column '%s'" % (path, column))
    return rows


def tables(rows):
    """The Markdown tables of summary rows (in their file order)."""
    reference = rows[0]["reference"]
    learners = []
    for row in rows:
        if row["learner"] not in [r["learner"] for r in learners]:
            learners.append(row)
    out = []
    out.append("Per learner (reference: `%s`; p: Wilcoxon signed-rank, Holm-adjusted; A12 > 0.5: "
               "better than the reference):" % reference)
    out.append("")
    out.append("| learner | runs | best true speed [cm/s] | life used at the end [%] | rejected [%] | "
               "p speed | A12 speed | p life | A12 life |")
    out.append("|---|---|---|---|---|---|---|---|---|")
    for row in learners:
        out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            row["learner"], row["runs"], interval(row, "best_true_speed_cm_s", 2),
            interval(row, "life_used_final", 3, as_percent=True),
            percent(row["rejected_fraction"], 1), number(row["p_wilcoxon_holm_best_speed"], 3),
            number(row["a12_vs_deal_best_speed"], 2), number(row["p_wilcoxon_holm_life_final"], 3),
            number(row["a12_vs_deal_life_final"], 2)))
    out.append("")
    out.append("Per learner and target (trials and life used until the best true speed first "
               "reaches the target; aRT: COCO's average runtime):")
    out.append("")
    out.append("| learner | target [cm/s] | reached | trials to target | aRT [trials] | "
               "life used to target [%] | p trials | A12 trials | p life | A12 life |")
    out.append("|---|---|---|---|---|---|---|---|---|---|")
    for row in rows:
        out.append("| %s | %s | %s/%s | %s | %s | %s | %s | %s | %s | %s |" % (
            row["learner"], number(row["target_cm_s"], 0), row["reached_target"], row["runs"],
            interval(row, "trials_to_target", 1), number(row["trials_to_target_art"], 1),
            percent(row["life_used_to_target_median"], 3), number(row["p_wilcoxon_holm"], 3),
            number(row["a12_vs_deal"], 2), number(row["p_wilcoxon_holm_life_to_target"], 3),
            number(row["a12_vs_deal_life_to_target"], 2)))
    return "\n".join(out) + "\n"


def split_document(path, name):
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        raise BadInput("%s: cannot read (%s)" % (path, e.strerror))
    first, last = markers(name)
    begin = text.find(first + "\n")
    end = text.find(last + "\n")
    if begin < 0 or end < begin:
        raise BadInput("%s: expected the lines '%s' and '%s' around the tables" % (path, first, last))
    return text[:begin + len(first)] + "\n", text[begin + len(first):end].strip("\n") + "\n", text[end:]


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("summary")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--update", metavar="DOC")
    group.add_argument("--check", metavar="DOC")
    parser.add_argument("--name", default="", help="which tables of DOC (see the markers)")
    args = parser.parse_args(argv)
    try:
        made = tables(read_summary(args.summary))
        if args.update:
            head, _, tail = split_document(args.update, args.name)
            with open(args.update, "w") as f:
                f.write(head + made + tail)
            print(args.update)
        elif args.check:
            _, present, _ = split_document(args.check, args.name)
            if present != made:
                sys.stderr.write("%s: its tables differ from those of %s; run --update\n" %
                                 (args.check, args.summary))
                return 1
            print("%s: tables match %s" % (args.check, args.summary))
        else:
            sys.stdout.write(made)
    except BadInput as e:
        sys.stderr.write("results_tables: %s\n" % e)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

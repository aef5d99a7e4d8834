#!/usr/bin/python3
"""ctest driver for studies/results_tables.py on a synthetic study folder: the tables carry the
CSV's numbers, --update then --check round-trips, a changed number fails --check, and bad input
exits 2 naming the file.

Usage: python3 tests/study/results_tables_test.py --source REPO --tmp DIR
Exit code 0 when every check passes, 1 when one fails.
"""

import argparse
import csv
import os
import shutil
import subprocess
import sys


def run(args):
    result = subprocess.run([sys.executable] + args, capture_output=True, text=True)
    return result.returncode, result.stdout, result.stderr


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True)
    parser.add_argument("--tmp", required=True)
    args = parser.parse_args()
    script = os.path.join(args.source, "studies", "results_tables.py")
    shutil.rmtree(args.tmp, ignore_errors=True)
    os.makedirs(args.tmp)
    study = os.path.join(args.tmp, "study")
    code, _, err = run([os.path.join(args.source, "tests", "study", "make_synthetic_study.py"), study])
    if code != 0:
        print("make_synthetic_study.py failed: " + err)
        return 1
    summary = os.path.join(study, "summary.csv")
    failures = []

    # the ga row at 30 cm/s carries the CSV's numbers, formatted as documented
    code, tables, err = run([script, summary])
    if code != 0:
        failures.append("printing the tables failed: " + err)
    with open(summary, newline="") as f:
        row = next(r for r in csv.DictReader(f) if r["learner"] == "ga" and float(r["target_cm_s"]) == 30.0)
    expected = "| ga | 30 | %s/%s | %.1f (%.1f–%.1f) |" % (
        row["reached_target"], row["runs"], float(row["trials_to_target_median"]),
        float(row["trials_to_target_ci_low"]), float(row["trials_to_target_ci_high"]))
    if expected not in tables:
        failures.append("the ga row at 30 cm/s should start with %r" % expected)
    life = "%.3f (" % (100.0 * float(row["life_used_final_median"]))
    if life not in tables:
        failures.append("the final life used %r (in percent) is missing" % life)

    # --update writes between the markers and keeps the rest; --check then passes
    doc = os.path.join(args.tmp, "results.md")
    with open(doc, "w") as f:
        f.write("# Results\n\ntext before\n\n<!-- results-tables:begin -->\nold\n"
                "<!-- results-tables:end -->\n\ntext after\n")
    code, _, err = run([script, summary, "--update", doc])
    with open(doc) as f:
        text = f.read()
    if code != 0 or "text before" not in text or "text after" not in text or "old\n" in text:
        failures.append("--update did not replace only the tables: " + err)
    code, _, err = run([script, summary, "--check", doc])
    if code != 0:
        failures.append("--check after --update failed: " + err)

    # named tables: two studies in one document, each updated and checked on its own
    both = os.path.join(args.tmp, "both.md")
    with open(both, "w") as f:
        f.write("<!-- results-tables:begin a -->\n<!-- results-tables:end a -->\nmiddle\n"
                "<!-- results-tables:begin b -->\nold b\n<!-- results-tables:end b -->\n")
    run([script, summary, "--update", both, "--name", "a"])
    code_a, _, _ = run([script, summary, "--check", both, "--name", "a"])
    code_b, _, _ = run([script, summary, "--check", both, "--name", "b"])
    with open(both) as f:
        both_text = f.read()
    if code_a != 0 or code_b != 1 or "middle" not in both_text or "old b" not in both_text:
        failures.append("named tables: a %d (want 0), b %d (want 1), the rest kept: %s" %
                        (code_a, code_b, "middle" in both_text and "old b" in both_text))

    # a number changed by hand in the document fails the check
    with open(doc, "w") as f:
        f.write(text.replace(expected, expected.replace("| ga | 30 |", "| ga | 31 |")))
    code, _, _ = run([script, summary, "--check", doc])
    if code != 1:
        failures.append("--check should exit 1 on a changed table, got %d" % code)

    # bad input: no markers, a missing column
    with open(doc, "w") as f:
        f.write("# Results\n")
    code, _, err = run([script, summary, "--check", doc])
    if code != 2 or "results.md" not in err:
        failures.append("a document without markers should exit 2 naming it, got %d: %s" % (code, err))
    broken = os.path.join(args.tmp, "broken.csv")
    with open(summary) as f, open(broken, "w") as g:
        g.write(f.read().replace("a12_vs_deal_life_final", "a12_renamed"))
    code, _, err = run([script, broken])
    if code != 2 or "broken.csv:1: missing column 'a12_vs_deal_life_final'" not in err:
        failures.append("a missing column should exit 2 naming file and column, got %d: %s" % (code, err))

    for f in failures:
        print("FAIL: " + f)
    print("%d checks failed" % len(failures) if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

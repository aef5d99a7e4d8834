"""What the ctest drivers of bench/'s trace analyses share: their arguments, loading a script
as a module, writing a constructed trace, running the script and reporting failures."""
import argparse
import csv
import importlib.util
import json
import os
import subprocess
import sys

# the minimal lap log's columns (docs/lap-log-format.md), for logs the tests write
LOG_FIELDS = ["robot", "trial_id", "generation", "laps", "lap_distance_m", "speed_cm_s"] + [
    f"g{i:02d}" for i in range(1, 21)]


def arguments(wearlab=False):
    """--source REPO and --tmp DIR (created); with `wearlab`, --wearlab BINARY too."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True)
    parser.add_argument("--tmp", required=True)
    if wearlab:
        parser.add_argument("--wearlab", required=True)
    args = parser.parse_args()
    os.makedirs(args.tmp, exist_ok=True)
    return args


def load(source, name):
    """bench/NAME.py as a module, with bench/ on the path for its own imports; and its path."""
    bench = os.path.join(source, "bench")
    if bench not in sys.path:
        sys.path.insert(0, bench)
    path = os.path.join(bench, name + ".py")
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module, path


def write_csv(path, rows, fields):
    """Writes the dicts `rows` as CSV with the columns `fields` (other keys left out)."""
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)


def run(script, *args):
    """The script's exit code, stdout lines and stderr."""
    out = subprocess.run([sys.executable, script, *args], capture_output=True, text=True)
    return out.returncode, out.stdout.splitlines(), out.stderr


def trial_json(wearlab, *args):
    """The report of `wearlab trial ARGS --json`, or None when the command fails."""
    out = subprocess.run([wearlab, "trial", *args, "--json"], capture_output=True, text=True)
    return json.loads(out.stdout) if out.returncode == 0 else None


def check(failures, name, got, want, tol=1e-9):
    """Adds a failure to `failures` when `got` is farther than `tol` from `want`."""
    if abs(got - want) > tol:
        failures.append(f"{name}: got {got}, expected {want}")


def check_lines(failures, lines, wanted, prefix=""):
    """Adds a failure for each line of `wanted` that is not one of the printed `lines`."""
    for want in wanted:
        if want not in lines:
            failures.append(f"{prefix}no line {want!r} in {lines}")


def check_refused(failures, name, script, args, needle):
    """Runs the script with `args` and adds a failure unless it exits 2 with `needle` on
    stderr (bad input named)."""
    code, _, err = run(script, *args)
    if code != 2 or needle not in err:
        failures.append(f"{name}: exit {code}, stderr {err!r}")


def check_refuses_old_trace(failures, script, tmp, rows, prefix, column):
    """The script refuses the trace `rows` written without the columns starting with `prefix`
    (a trace of an older format), naming the first of them, `column`."""
    old = os.path.join(tmp, "old.csv")
    write_csv(old, rows, [k for k in rows[0] if not k.startswith(prefix)])
    check_refused(failures, "old trace", script, [old], f"no column {column}")


def finish(failures):
    """Prints each failure and returns the exit code: 0 when there is none, else 1."""
    for f in failures:
        print("FAIL", f)
    print("ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0

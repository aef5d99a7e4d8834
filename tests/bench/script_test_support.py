"""What the ctest drivers of bench/'s trace analyses share: their arguments, loading a script
as a module, writing a constructed trace, running the script and reporting failures."""
import argparse
import csv
import importlib.util
import os
import subprocess
import sys


def arguments():
    """--source REPO and --tmp DIR (created)."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True)
    parser.add_argument("--tmp", required=True)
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


def finish(failures):
    """Prints each failure and returns the exit code: 0 when there is none, else 1."""
    for f in failures:
        print("FAIL", f)
    print("ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0

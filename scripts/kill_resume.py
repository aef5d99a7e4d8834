#!/usr/bin/env python3
"""Kill test: a study killed with SIGKILL at N random moments and resumed each time must end
with CSVs byte-identical to an uninterrupted run of the same spec.

    scripts/kill_resume.py --wearlab build/src/cli/wearlab --spec SPEC --work DIR --kills 20 --seed 1

The moments are drawn from a generator seeded with --seed: each session is killed after a delay
uniform in (0, 2 T / (N + 1)) seconds, T the uninterrupted run's wall time, so the kills spread
over the whole study (start-up, trials, journal appends, the final writes). Exit 0 when all N
kills landed and every CSV is identical, 1 otherwise. Only the standard library is used.
"""
import argparse
import os
import random
import shutil
import signal
import subprocess
import sys
import time

CSV_FILES = ["trials.csv", "servos.csv", "runs.csv", "summary.csv"]


def study_command(args, out, resume):
    command = [args.wearlab, "study", args.spec, "--out", out, "--jobs", str(args.jobs), "--no-plot"]
    return command + (["--resume"] if resume else [])


def run_whole(args, out):
    start = time.monotonic()
    subprocess.run(study_command(args, out, False), check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    return time.monotonic() - start


def run_killed(args, out, whole_s, rng):
    """Sessions killed at random moments until N kills landed, then one to the end."""
    kills = 0
    sessions = 0
    while kills < args.kills:
        delay = rng.uniform(0.0, 2.0 * whole_s / (args.kills + 1))
        process = subprocess.Popen(study_command(args, out, sessions > 0), stdout=subprocess.DEVNULL,
                                   stderr=subprocess.PIPE)
        sessions += 1
        try:
            process.wait(timeout=delay)
        except subprocess.TimeoutExpired:
            process.send_signal(signal.SIGKILL)
            process.wait()
            kills += 1
            continue
        error = process.stderr.read().decode(errors="replace")
        if process.returncode != 0:
            sys.exit(f"kill_resume: session {sessions} failed (exit {process.returncode}):\n{error}")
        print(f"kill_resume: the study finished after {kills} of {args.kills} kills "
              "(a delay outlasted it); starting it again from an empty folder")
        shutil.rmtree(out)
        sessions = 0
    final = subprocess.run(study_command(args, out, True), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    if final.returncode != 0:
        sys.exit(f"kill_resume: the final resume failed (exit {final.returncode}):\n"
                 f"{final.stderr.decode(errors='replace')}")
    return kills, sessions + 1


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--wearlab", required=True, help="the wearlab binary")
    parser.add_argument("--spec", required=True, help="study spec (keep it small)")
    parser.add_argument("--work", required=True, help="scratch folder (emptied first)")
    parser.add_argument("--kills", type=int, default=20, help="SIGKILLs to deliver (default 20)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the kill moments (default 1)")
    parser.add_argument("--jobs", type=int, default=2, help="worker threads of each session (default 2)")
    args = parser.parse_args()
    if args.kills < 1:
        parser.error("--kills must be at least 1")

    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    whole = os.path.join(args.work, "whole")
    killed = os.path.join(args.work, "killed")
    whole_s = run_whole(args, whole)
    kills, sessions = run_killed(args, killed, whole_s, random.Random(args.seed))

    differing = []
    for name in CSV_FILES:
        with open(os.path.join(whole, name), "rb") as a, open(os.path.join(killed, name), "rb") as b:
            if a.read() != b.read():
                differing.append(name)
    print(f"kill_resume: uninterrupted run {whole_s:.1f} s; {kills} SIGKILLs over {sessions} sessions; "
          + ("every CSV byte-identical" if not differing else "DIFFERENT: " + ", ".join(differing)))
    return 0 if not differing and kills == args.kills else 1


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""ctest driver for bench/study_band.py: the lower legs' variants of the shipped robot measured
from the URDF's own numbers, a derived spec read back, the band's table and orders on
constructed medians, a two-variant band of a tiny study run through `wearlab study`, and its
refusals.

Usage: python3 tests/bench/study_band_test.py --source REPO --tmp DIR --wearlab BINARY
Exit code 0 when every check passes, 1 when one fails.
"""

import os
import re
import sys
import tomllib

from script_test_support import (arguments, check, check_lines, check_refused, finish, load, run,
                                 write_csv)

LOWER_LEG = re.compile(r'<link name="leg(LF|RF|LH|RH)3_link">.*?</link>', re.S)


def lower_leg_boxes(urdf_text):
    """leg -> (centre offset from the knee (x, y, z), box length along the knee-paw line) of
    each lower leg's collision box, or None where the link has no collision."""
    out = {}
    for m in LOWER_LEG.finditer(urdf_text):
        collision = re.search(r"<collision>.*?</collision>", m.group(0), re.S)
        if collision is None:
            out[m.group(1)] = None
            continue
        xyz = re.search(r'<origin xyz="([^"]+)"', collision.group(0)).group(1)
        size = re.search(r'<box size="([^"]+)"', collision.group(0)).group(1)
        out[m.group(1)] = (tuple(float(v) for v in xyz.split()), float(size.split()[2]))
    return out


def norm(v):
    return sum(c * c for c in v) ** 0.5


def main():
    args = arguments(wearlab=True)
    band, script = load(args.source, "study_band")
    failures = []
    with open(os.path.join(args.source, "robots/aibo_ers7/aibo_ers7.urdf")) as f:
        shipped = f.read()

    # `none`: the four lower legs lose their boxes; body, head and the four paw balls keep theirs
    none = band.lower_leg_urdf(shipped, "none")
    if set(lower_leg_boxes(none).values()) != {None}:
        failures.append(f"none: lower legs {lower_leg_boxes(none)}")
    if shipped.count("<collision>") != 10 or none.count("<collision>") != 6:
        failures.append(f"none: {none.count('<collision>')} collisions, expected 10 - 4")
    paw = '<sphere radius="0.0117165"/>'
    if none.count(paw) != shipped.count(paw):
        failures.append("none: the paw balls changed")

    # `long`: each box 10 mm longer, its near end where it was (5 mm from the knee, the
    # box's centre 25 mm out along the line less half its 40 mm), its line unchanged
    before, after = lower_leg_boxes(shipped), lower_leg_boxes(band.lower_leg_urdf(shipped, "long"))
    for leg in ("LF", "RF", "LH", "RH"):
        (c0, l0), (c1, l1) = before[leg], after[leg]
        check(failures, f"{leg} shipped near end", norm(c0) - l0 / 2, 0.005, 1e-6)
        check(failures, f"{leg} long length", l1, l0 + 0.010, 1e-12)
        check(failures, f"{leg} long near end", norm(c1) - l1 / 2, norm(c0) - l0 / 2, 1e-12)
        check(failures, f"{leg} long far end", norm(c1) + l1 / 2, 0.055, 1e-6)
        check(failures, f"{leg} long line", sum(a * b for a, b in zip(c0, c1)),
              norm(c0) * norm(c1), 1e-15)
    if band.lower_leg_urdf(shipped, "shipped") != shipped:
        failures.append("shipped: the text changed")
    try:
        band.lower_leg_urdf(shipped, "wide")
        failures.append("variant 'wide' accepted")
    except ValueError:
        pass

    # a servo table with one key's value replaced: that line's value alone changes, its comment
    # stays; a key on no line is refused
    with open(os.path.join(args.source, "robots/aibo_ers7/servos.toml")) as f:
        servos = f.read()
    edited = band.servo_table_with(servos, "fatigue_safety_factor", "1.5")
    changed = [(a, b) for a, b in zip(servos.splitlines(), edited.splitlines()) if a != b]
    if (len(changed) != 1 or tomllib.loads(edited)["common"]["fatigue_safety_factor"] != 1.5
            or changed[0][0].split("#")[1] != changed[0][1].split("#")[1]):
        failures.append(f"servo table edit {changed}")
    if tomllib.loads(edited)["common"]["fatigue_safety_factor_low"] != 1.0:
        failures.append("servo table edit moved the band's low end")
    try:
        band.servo_table_with(servos, "no_such_key", "1")
        failures.append("a servo key on no line accepted")
    except ValueError:
        pass

    # a derived spec: the name suffixed, the seeds replaced, [robot] set, the rest as it was;
    # a [robot] key the band does not set (servos here) is kept
    with open(os.path.join(args.source, "studies/quick.toml")) as f:
        quick = f.read()
    derived = tomllib.loads(band.derived_spec(quick + '\n[robot]\nservos = "s.toml"\n', "-x", 5,
                                              {"params": "/p.toml"}))
    original = tomllib.loads(quick)
    if (derived["study"]["name"], derived["study"]["seeds"]) != ("quick-x", 5):
        failures.append(f"derived study {derived['study']}")
    if derived["robot"] != {"servos": "s.toml", "params": "/p.toml"}:
        failures.append(f"derived robot {derived['robot']}")
    for table in ("target", "noise", "history", "learner"):
        if derived[table] != original[table]:
            failures.append(f"derived [{table}] {derived[table]}")
    if {k: v for k, v in derived["study"].items() if k not in ("name", "seeds")} != {
            k: v for k, v in original["study"].items() if k not in ("name", "seeds")}:
        failures.append("derived [study] lost a key")
    try:
        band.derived_spec("[study]\nseeds = 3\n", "-x", None, {})
        failures.append("a spec without a name accepted")
    except ValueError:
        pass

    # the table and the orders, on constructed medians: a and b swap places by speed at the
    # second variant, the order by wear holds, and at the band's least-damage end they swap
    def medians(speed, life, low, high, ground):
        return {"speed": speed, "life": life, "life_low": low, "life_high": high, "ground": ground}
    constructed = [{"a": medians(36.0, 0.02, 0.001, 0.5, 0.30),
                    "b": medians(35.0, 0.03, 0.002, 0.6, None)},
                   {"a": medians(34.0, 0.01, 0.003, 0.2, 0.10),
                    "b": medians(35.5, 0.02, 0.002, 0.4, 0.05)}]
    lines = band.band_report(["v=1", "v=2"], constructed)
    check_lines(failures, lines, (
        "| a | 36.00 / 34.00 | 0.0200 / 0.0100 | 0.30 / 0.10 |",
        "| b | 35.00 / 35.50 | 0.0300 / 0.0200 | — / 0.05 |",
        "order by speed (fastest first) at v=2: b 35.50, a 34.00",
        "order by speed (fastest first): not the same across the band",
        "order by wear (least first) at v=1: a 0.02, b 0.03",
        "order by wear (least first): the same across the band",
        "order by wear at the servo table's least-damage end (least first) at v=2: "
        "b 0.002, a 0.003",
        "order by wear at the servo table's least-damage end (least first): not the same across "
        "the band",
        "order by wear at the servo table's most-damage end (least first): the same across the "
        "band"))

    # a study folder's medians: summary.csv's first row per learner (life as a fraction there,
    # in % here), runs.csv's band once per run (its rows repeat per target) and the median
    # share over the trials that carry it
    study = os.path.join(args.tmp, "constructed")
    os.makedirs(study, exist_ok=True)
    fields = ["learner", "best_true_speed_cm_s_median", "life_used_final_median"]
    write_csv(os.path.join(study, "summary.csv"),
              [dict(zip(fields, row)) for row in (("a", "36", "0.0002"), ("a", "36", "0.0002"),
                                                  ("b", "35", "0.0003"))], fields)
    fields = ["learner", "seed", "life_used_max_low", "life_used_max_high"]
    write_csv(os.path.join(study, "runs.csv"),
              [dict(zip(fields, row)) for row in (
                  ("a", "1", "0.00001", "0.004"), ("a", "1", "0.00001", "0.004"),
                  ("a", "2", "0.00002", "0.006"), ("a", "3", "0.00009", "0.008"),
                  ("b", "1", "0.00003", "0.001"))], fields)
    write_csv(os.path.join(study, "trials.csv"),
              [{"learner": "a", "non_paw_contact_fraction": v} for v in ("0.1", "0.5", "0.2", "")],
              ["learner", "non_paw_contact_fraction"])
    got = band.learner_medians(study)
    if list(got) != ["a", "b"] or got["a"]["ground"] != 0.2 or got["b"]["ground"] is not None:
        failures.append(f"medians {got}")
    check(failures, "a's life used [%]", got["a"]["life"], 0.02)
    check(failures, "a's least-damage life used [%]", got["a"]["life_low"], 0.002, 1e-12)
    check(failures, "a's most-damage life used [%]", got["a"]["life_high"], 0.6, 1e-12)
    check(failures, "b's most-damage life used [%]", got["b"]["life_high"], 0.1, 1e-12)

    # a band of a tiny study through wearlab: two torque scales, hill-climbing, one seed, three
    # trials each; each variant's study finishes and its learner appears in the table
    tiny = os.path.join(args.tmp, "tiny.toml")
    with open(tiny, "w") as f:
        f.write('[study]\nname = "tiny"\nseed = 7\nseeds = 1\nbudget = 3\npopulation = 4\n'
                'start_gait = "thesis-gen002"\n\n[target]\nspeeds_cm_s = [20.0]\n\n'
                '[[learner]]\nname = "hill-climbing"\n')
    out = os.path.join(args.tmp, "band")
    code, lines, err = run(script, tiny, "--out", out, "--param", "torque_scale", "1,1.4",
                           "--wearlab", args.wearlab, "--jobs", "1")
    if code != 0:
        failures.append(f"tiny band: exit {code}: {err}")
    for value in ("1", "1.4"):
        if not os.path.exists(os.path.join(out, f"torque_scale-{value}", "summary.csv")):
            failures.append(f"tiny band: no summary.csv for torque_scale {value}")
    if not any(l.startswith("| hill-climbing | ") for l in lines):
        failures.append(f"tiny band: no hill-climbing row in {lines}")
    # read again, nothing run: the same lines, and a reused folder of the same spec is accepted
    code2, lines2, _ = run(script, tiny, "--out", out, "--param", "torque_scale", "1,1.4",
                           "--wearlab", "/nonexistent", "--reuse",
                           "1.4=" + os.path.join(out, "torque_scale-1.4"))
    if code2 != 0 or lines2 != lines:
        failures.append(f"tiny band read again: exit {code2}, {lines2} against {lines}")

    # a one-variant band of the servo table's safety factor, run through wearlab: the table
    # it wrote is the one the study read
    code, lines, err = run(script, tiny, "--out", out, "--servos-param", "fatigue_safety_factor",
                           "1.5", "--wearlab", args.wearlab, "--jobs", "1")
    spec = os.path.join(out, "fatigue_safety_factor-1.5", "spec.toml")
    if code != 0 or not os.path.exists(spec):
        failures.append(f"servo band: exit {code}: {err}")
    else:
        with open(spec) as f:
            table = tomllib.loads(f.read())["robot"]["servos"]
        with open(table) as f:
            if tomllib.loads(f.read())["common"]["fatigue_safety_factor"] != 1.5:
                failures.append(f"servo band: {table} is not the edited table")

    # refusals, each naming what was wrong
    check_refused(failures, "a servo key on no line", script,
                  [tiny, "--out", out, "--servos-param", "no_such_key", "1"], "'no_such_key'")
    check_refused(failures, "reused folder of another spec", script,
                  [os.path.join(args.source, "studies/quick.toml"), "--out", out,
                   "--param", "torque_scale", "1",
                   "--reuse", "1=" + os.path.join(out, "torque_scale-1")],
                  "is not the band's spec")
    check_refused(failures, "reuse of no variant", script,
                  [tiny, "--out", out, "--param", "torque_scale", "1", "--wearlab", "/nonexistent",
                   "--reuse", "2=" + os.path.join(out, "torque_scale-1")], "names no variant")
    check_refused(failures, "a value that is no number", script,
                  [tiny, "--out", out, "--param", "torque_scale", "1,strong"],
                  "'1,strong': expected comma-separated numbers")
    check_refused(failures, "an unknown lower-leg variant", script,
                  [tiny, "--out", out, "--lower-legs", "shipped,wide"], "'wide'")
    check_refused(failures, "a missing spec", script,
                  [os.path.join(args.tmp, "missing.toml"), "--out", out,
                   "--param", "torque_scale", "1"],
                  "missing.toml")
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""A study across a band of robots: runs one study spec on several variants of the robot (a
simulator parameter's values, a servo table key's values, or the lower legs' collision boxes)
with the same seeds, and prints, per learner, the median best true speed and the median life
used at the end on each variant; then each variant's order of the learners by speed, by wear,
and by wear at the servo table's own least-damage and most-damage band ends, and whether each
order holds across the band. A ranking that changes inside the band of an unmeasured number is not a
finding about the learners (docs/fidelity.md, "What the checks say together").

    /usr/bin/python3 bench/study_band.py studies/quick.toml --seeds 5 --out DIR \
        --param torque_scale 1,1.4,2
    /usr/bin/python3 bench/study_band.py studies/quick.toml --seeds 5 --out DIR \
        --servos-param fatigue_safety_factor 1.25,1.5
    /usr/bin/python3 bench/study_band.py studies/quick.toml --seeds 5 --out DIR \
        --lower-legs shipped,none,long

Each variant's study lands in DIR/VARIANT/ (its derived spec.toml beside it); a variant whose
study has finished (summary.csv present) is read, not run again, and an unfinished one is
resumed. --reuse VALUE=FOLDER (`--reuse shipped=DIR`, `--reuse 1.4=DIR`) reads a finished study
instead of running it; its spec.toml must be the band's spec but for the study's name and its
[robot] table (which robot it ran on is the caller's word).

The lower legs' boxes (robots/aibo_ers7/SOURCES.md, section 5, an assumption): `shipped` is the
robot as shipped, `none` removes the four lower legs' collision boxes (only paws, body and head
meet the ground), `long` lengthens each box by 10 mm toward its paw, its near end kept.
"""
import argparse
import csv
import os
import re
import statistics
import subprocess
import sys
import tomllib

from trace_csv import fail, numbers

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
URDF = os.path.join(REPO, "robots/aibo_ers7/aibo_ers7.urdf")
SERVOS = os.path.join(REPO, "robots/aibo_ers7/servos.toml")
LOWER_LEG_VARIANTS = ("shipped", "none", "long")
LONG_BOX_EXTRA_M = 0.010  # `long`: each lower-leg box this much longer toward the paw [m]
LOWER_LEG_LINK = re.compile(r'<link name="leg(?:LF|RF|LH|RH)3_link">.*?</link>', re.S)
COLLISION = re.compile(r"\s*<collision>.*?</collision>", re.S)


def edit_lower_legs(urdf_text, edit):
    """The URDF text with each of the four lower-leg links' text replaced by edit(text)."""
    links = list(LOWER_LEG_LINK.finditer(urdf_text))
    if len(links) != 4:
        raise ValueError(f"expected the 4 lower-leg links legXX3_link, found {len(links)}")
    out, at = [], 0
    for m in links:
        out += [urdf_text[at:m.start()], edit(m.group(0))]
        at = m.end()
    return "".join(out + [urdf_text[at:]])


def lengthen_box(collision_text, extra_m):
    """A lower leg's <collision> with its box `extra_m` longer along the knee-paw line (the
    box's z, which its origin's rotation lays along that line), its near end kept: the centre
    moves out along the line by extra_m / 2."""
    size = re.search(r'<box size="([^"]+)"/>', collision_text)
    origin = re.search(r'<origin xyz="([^"]+)"', collision_text)
    if not size or not origin:
        raise ValueError("a lower leg's collision is not a box with an origin")
    sx, sy, sz = (float(v) for v in size.group(1).split())
    x, y, z = (float(v) for v in origin.group(1).split())
    centre = (x * x + y * y + z * z) ** 0.5
    scale = (centre + extra_m / 2) / centre
    box = f'<box size="{sx:.12g} {sy:.12g} {sz + extra_m:.12g}"/>'
    text = collision_text.replace(size.group(0), box)
    return text.replace(origin.group(0),
                        f'<origin xyz="{x * scale:.12g} {y * scale:.12g} {z * scale:.12g}"')


def lower_leg_urdf(urdf_text, variant):
    """The robot description with the lower legs' collision boxes as `variant` has them."""
    if variant == "shipped":
        return urdf_text
    if variant == "none":
        return edit_lower_legs(urdf_text, lambda link: COLLISION.sub("", link, count=1))
    if variant == "long":
        return edit_lower_legs(urdf_text, lambda link: re.sub(
            r"<collision>.*?</collision>", lambda c: lengthen_box(c.group(0), LONG_BOX_EXTRA_M),
            link, count=1, flags=re.S))
    raise ValueError(f"lower-leg variant '{variant}'; "
                     f"expected one of {', '.join(LOWER_LEG_VARIANTS)}")


def toml_value(value):
    """A Python string, number or bool as TOML."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return repr(value)


def derived_spec(spec_text, name_suffix, seeds, robot):
    """The spec text with the study's name suffixed, its seeds replaced (when given) and its
    [robot] table replaced by `robot` (key -> value; the spec's own keys it does not name are
    kept). Refuses a spec whose [study] name or seeds are not plain `key = value` lines."""
    spec = tomllib.loads(spec_text)
    study = spec.get("study", {})
    if "name" not in study:
        raise ValueError("the spec has no [study] name")
    kept = {k: v for k, v in spec.get("robot", {}).items() if k not in robot}
    lines, table = [], None
    for line in spec_text.splitlines():
        header = re.match(r"\s*\[\[?\s*([A-Za-z_.]+)\s*\]\]?", line)
        if header:
            table = header.group(1)
        if table == "robot":
            continue
        if table == "study" and re.match(r"\s*name\s*=", line):
            line = f"name = {toml_value(study['name'] + name_suffix)}"
        elif table == "study" and seeds is not None and re.match(r"\s*seeds\s*=", line):
            line = f"seeds = {int(seeds)}"
        lines.append(line)
    if seeds is not None and "seeds" not in study:
        raise ValueError("the spec's [study] has no seeds line to replace")
    # [robot] goes first, before any table, so it cannot end up inside [[learner]]
    robot_table = ["[robot]"] + [f"{k} = {toml_value(v)}" for k, v in {**kept, **robot}.items()]
    first = next((i for i, l in enumerate(lines) if re.match(r"\s*\[", l)), len(lines))
    out = "\n".join(lines[:first] + robot_table + [""] + lines[first:]) + "\n"
    check = tomllib.loads(out)["study"]
    if check["name"] != study["name"] + name_suffix or (seeds is not None and
                                                       check["seeds"] != int(seeds)):
        raise ValueError("the derived spec's name or seeds did not take")
    return out


def servo_table_with(table_text, key, value):
    """The servo table's text with the one line `key = ...` given `value` (its comment kept)."""
    line = re.compile(rf"^(\s*{re.escape(key)}\s*=\s*)([^#\n]*?)([ \t]*(#.*)?)$", re.M)
    found = line.findall(table_text)
    if len(found) != 1:
        raise ValueError(f"servo table key '{key}': found on {len(found)} lines, expected 1")
    return line.sub(lambda m: m.group(1) + value + m.group(3), table_text)


def variants(args, work, spec_robot):
    """(value, label, [robot] table) for each variant of the band; writes the files they need.
    `spec_robot` is the spec's own [robot] table: its servo table is the one --servos-param
    edits and its robot description the one --lower-legs edits (relative paths are the
    repository's, as wearlab reads them)."""
    if args.param:
        name, values = args.param
        numbers(f"--param {name}", values)
        out = []
        for value in values.split(","):
            path = os.path.join(work, f"params-{name}-{value}.toml")
            with open(path, "w") as f:
                f.write(f"[simulator]\n{name} = {value}\n")
            out.append((value, f"{name}={value}", {"params": path}))
        return out
    if args.servos_param:
        key, values = args.servos_param
        source = os.path.join(REPO, spec_robot.get("servos", SERVOS))
        try:
            with open(source) as f:
                table = f.read()
            numbers(f"--servos-param {key}", values)
            tables = [(v, servo_table_with(table, key, v)) for v in values.split(",")]
        except (OSError, ValueError) as e:
            fail(f"--servos-param: {source}: {e}")
        out = []
        for value, text in tables:
            path = os.path.join(work, f"servos-{key}-{value}.toml")
            with open(path, "w") as f:
                f.write(text)
            out.append((value, f"{key}={value}", {"servos": path}))
        return out
    names = args.lower_legs.split(",")
    for variant in names:
        if variant not in LOWER_LEG_VARIANTS:
            fail(f"--lower-legs: '{variant}'; expected some of {', '.join(LOWER_LEG_VARIANTS)}")
    source = os.path.join(REPO, spec_robot.get("urdf", URDF))
    try:
        with open(source) as f:
            urdf = f.read()
        edited = {v: lower_leg_urdf(urdf, v) for v in names if v != "shipped"}
    except (OSError, ValueError) as e:
        fail(f"--lower-legs: {source}: {e}")
    out = []
    for variant in names:
        path = source
        if variant in edited:
            # the copy sits in its own folder beside a link to the meshes, which the URDF names
            # relative to its own folder
            folder = os.path.join(work, f"robot-lower-legs-{variant}")
            os.makedirs(folder, exist_ok=True)
            path = os.path.join(folder, os.path.basename(source))
            with open(path, "w") as f:
                f.write(edited[variant])
            meshes = os.path.join(folder, "meshes")
            if not os.path.exists(meshes):
                os.symlink(os.path.join(os.path.dirname(source), "meshes"), meshes)
        out.append((variant, f"lower-legs={variant}", {"urdf": path}))
    return out


def same_study(spec_a, spec_b):
    """Whether two spec texts ask for the same study but for its name and its robot."""
    def key(text):
        spec = tomllib.loads(text)
        spec.pop("robot", None)
        spec.get("study", {}).pop("name", None)
        return spec
    return key(spec_a) == key(spec_b)


def check_reused(folder, derived_text):
    """Refuses a reused study whose spec.toml differs from the band's but for name and robot."""
    path = os.path.join(folder, "spec.toml")
    try:
        with open(path) as f:
            reused = f.read()
        same = same_study(reused, derived_text)
    except (OSError, tomllib.TOMLDecodeError) as e:
        fail(f"--reuse {folder}: {e}")
    if not same:
        fail(f"--reuse {folder}: its spec.toml is not the band's spec (name and [robot] aside)")


def learner_medians(study_dir):
    """learner -> its medians over the study's runs, in summary.csv's order: `speed`, the best
    true speed [cm/s]; `life`, the life used at the end [%]; `life_low` and `life_high`, the same
    with the servo table's least-damage and most-damage band (runs.csv) [%]; `ground`, the share
    of walking frames with a lower leg, the body or the head on the ground, over the learner's
    walked trials (None without trials.csv's plausibility columns)."""
    summary = os.path.join(study_dir, "summary.csv")
    runs_path = os.path.join(study_dir, "runs.csv")
    for path in (summary, runs_path):
        if not os.path.exists(path):
            fail(f"{path}: missing; the study did not finish")
    out = {}
    with open(summary, newline="") as f:
        for row in csv.DictReader(f):
            if row["learner"] not in out:
                out[row["learner"]] = {"speed": float(row["best_true_speed_cm_s_median"]),
                                       "life": 100.0 * float(row["life_used_final_median"]),
                                       "ground": None}
    bands = {}
    with open(runs_path, newline="") as f:
        for row in csv.DictReader(f):  # a run's rows (one per target) repeat its final wear
            bands.setdefault(row["learner"], {})[row["seed"]] = (
                float(row["life_used_max_low"]), float(row["life_used_max_high"]))
    for learner, medians in out.items():
        runs = list(bands.get(learner, {}).values())
        if not runs:
            fail(f"{runs_path}: no run of learner {learner}")
        medians["life_low"] = 100.0 * statistics.median(low for low, _ in runs)
        medians["life_high"] = 100.0 * statistics.median(high for _, high in runs)
    trials = os.path.join(study_dir, "trials.csv")
    if os.path.exists(trials):
        shares = {}
        with open(trials, newline="") as f:
            for row in csv.DictReader(f):
                value = row.get("non_paw_contact_fraction", "")
                if value and row["learner"] in out:
                    shares.setdefault(row["learner"], []).append(float(value))
        for learner, values in shares.items():
            out[learner]["ground"] = statistics.median(values)
    return out


# the orders the report gives: (what, field, largest first, the medians' format)
ORDERS = (("speed (fastest first)", "speed", True, ".2f"),
          ("wear (least first)", "life", False, ".3g"),
          ("wear at the servo table's least-damage end (least first)", "life_low", False, ".3g"),
          ("wear at the servo table's most-damage end (least first)", "life_high", False, ".3g"))


def order(medians, field, reverse):
    """The learners sorted by medians[learner][field] (largest first with reverse)."""
    return sorted(medians, key=lambda learner: medians[learner][field], reverse=reverse)


def band_report(labels, medians):
    """The printed lines: the medians table, each variant's orders (with the medians) and
    whether each order holds across the band."""
    learners = list(medians[0])
    for m, label in zip(medians, labels):
        if list(m) != learners:
            fail(f"variant {label} has the learners {list(m)}, not {learners}")
    head = " / ".join(labels)
    lines = [f"| learner | best true speed [cm/s], {head} | life used at the end [%], {head} "
             f"| lower leg, body or head on the ground [median share of frames], {head} |",
             "|---|---|---|---|"]
    for learner in learners:
        speed = " / ".join(f"{m[learner]['speed']:.2f}" for m in medians)
        life = " / ".join(f"{m[learner]['life']:.4f}" for m in medians)
        ground = " / ".join("—" if m[learner]["ground"] is None else f"{m[learner]['ground']:.2f}"
                            for m in medians)
        lines.append(f"| {learner} | {speed} | {life} | {ground} |")
    for what, field, reverse, form in ORDERS:
        lines.append("")
        orders = [order(m, field, reverse) for m in medians]
        for label, o, m in zip(labels, orders, medians):
            ranked = ", ".join(f"{learner} {m[learner][field]:{form}}" for learner in o)
            lines.append(f"order by {what} at {label}: {ranked}")
        held = all(o == orders[0] for o in orders)
        lines.append(f"order by {what}: {'the same' if held else 'not the same'} "
                     f"across the band")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("spec", help="a study spec (TOML)")
    ap.add_argument("--out", required=True, help="folder for the variants' studies")
    band = ap.add_mutually_exclusive_group(required=True)
    band.add_argument("--param", nargs=2, metavar=("NAME", "VALUES"),
                      help="a simulator parameter (docs/calibration.md) and comma-separated values")
    band.add_argument("--servos-param", nargs=2, metavar=("KEY", "VALUES"),
                      help="a servo table key (robots/aibo_ers7/servos.toml) and comma-separated "
                           "values")
    band.add_argument("--lower-legs", help=f"comma-separated: {', '.join(LOWER_LEG_VARIANTS)}")
    ap.add_argument("--seeds", type=int, help="seeds per learner (default: the spec's)")
    ap.add_argument("--reuse", action="append", default=[], metavar="VALUE=FOLDER",
                    help="read this finished study as the variant of that value "
                         "(the same spec and seeds)")
    ap.add_argument("--wearlab", default=os.path.join(REPO, "build/src/cli/wearlab"))
    ap.add_argument("--jobs", type=int, default=2, help="the studies' worker threads")
    args = ap.parse_args()
    try:
        with open(args.spec) as f:
            spec_text = f.read()
        spec_robot = tomllib.loads(spec_text).get("robot", {})
    except (OSError, tomllib.TOMLDecodeError) as e:
        fail(f"{args.spec}: {e}")
    if args.seeds is not None and args.seeds < 1:
        fail(f"--seeds {args.seeds}; expected >= 1")
    os.makedirs(args.out, exist_ok=True)
    reuse = {}
    for item in args.reuse:
        label, sep, folder = item.partition("=")
        if not sep or not folder:
            fail(f"--reuse '{item}'; expected VALUE=FOLDER")
        reuse[label] = folder
    labels, medians = [], []
    for value, label, robot in variants(args, args.out, spec_robot):
        suffix = "-" + label.replace("=", "-")
        try:
            text = derived_spec(spec_text, suffix, args.seeds, robot)
        except (ValueError, KeyError, tomllib.TOMLDecodeError) as e:
            fail(f"{args.spec}: {e}")
        folder = reuse.pop(value, None)
        if folder is not None:
            check_reused(folder, text)
        else:
            folder = os.path.join(args.out, label.replace("=", "-"))
            spec_path = folder + ".toml"
            with open(spec_path, "w") as f:
                f.write(text)
            if not os.path.exists(os.path.join(folder, "summary.csv")):
                command = [args.wearlab, "study", spec_path, "--out", folder,
                           "--jobs", str(args.jobs), "--no-plot"]
                if os.path.isdir(folder):
                    command.append("--resume")
                print(f"study_band.py: {' '.join(command)}", file=sys.stderr)
                try:
                    code = subprocess.run(command, stdout=subprocess.DEVNULL).returncode
                except OSError as e:
                    fail(f"--wearlab {args.wearlab}: {e}")
                if code != 0:
                    fail(f"the study of variant {label} failed ({folder})")
        labels.append(label)
        medians.append(learner_medians(folder))
    if reuse:
        fail(f"--reuse names no variant of the band: {', '.join(reuse)}")
    print("\n".join(band_report(labels, medians)))


if __name__ == "__main__":
    main()

"""Tests of the Python module `wearlab` (python/wearlab_module.cc), run by ctest through
run_pytest.py with /usr/bin/python3. Truth is the `wearlab` command's own JSON and CSVs."""
import csv
import json
import math
import os
import shutil
import struct
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import wearlab

BINARY = os.environ.get("WEARLAB_BINARY", "")
# wall-clock, so it differs between any two runs of the same trial
WALL_CLOCK_KEYS = {"realtime_factor"}

TINY_SPEC = """
[study]
name = "python-tiny"
seed = 7
seeds = 1
budget = 4
population = 2
start_spread = 0.15
rest_s = 0.0

[[learner]]
name = "random-search"
"""


def cli_json(*args):
    """The `wearlab` command's --json output, parsed."""
    if not BINARY or not os.path.exists(BINARY):
        pytest.skip("the wearlab command is not built (WEARLAB_BINARY)")
    out = subprocess.run([BINARY, *args, "--json"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def bits(value, drop=frozenset()):
    """value with every float replaced by its IEEE-754 bit pattern (so == compares bit for bit)."""
    if isinstance(value, dict):
        return {k: bits(v, drop) for k, v in value.items() if k not in drop}
    if isinstance(value, list):
        return [bits(v, drop) for v in value]
    if isinstance(value, float):
        return ("f64", struct.pack("<d", value).hex())
    return value


@pytest.fixture
def tmp_dir():
    base = os.environ.get("WEARLAB_TEST_TMP") or None
    if base:
        os.makedirs(base, exist_ok=True)
    path = tempfile.mkdtemp(prefix="python-", dir=base)
    yield path
    shutil.rmtree(path, ignore_errors=True)


def read_trials(path):
    with open(os.path.join(path, "trials.csv"), newline="") as f:
        return list(csv.DictReader(f))


def test_trial_matches_cli_json_bit_for_bit():
    # every field of wearlab.trial equals `wearlab trial --json` bit for bit (wall-clock aside)
    cli = cli_json("trial", "--preset", "thesis-gen047", "--seed", "11")
    py = wearlab.trial(preset="thesis-gen047", seed=11)
    assert set(py) == set(cli)
    assert bits(py, WALL_CLOCK_KEYS) == bits(cli, WALL_CLOCK_KEYS)
    assert py["servos"][0]["servo"] == "legLF1"


def test_protocol_settings_match_the_cli_options():
    # laps, box gap, turn rate and physics step are `wearlab trial`'s options: the same bits
    args = ("--laps", "1", "--box-gap-m", "1.8", "--turn-rad-per-cycle", "0.35",
            "--time-step-s", "0.002")
    cli = cli_json("trial", "--preset", "thesis-gen050", *args)
    py = wearlab.trial(preset="thesis-gen050", laps=1, box_gap_m=1.8, turn_rad_per_cycle=0.35,
                       time_step_s=0.002)
    assert bits(py, WALL_CLOCK_KEYS) == bits(cli, WALL_CLOCK_KEYS)
    # one lap of the 1.8 m gap less the start gap, the stop reading and the chest sensor's offset
    assert py["lap_distances_m"] == pytest.approx([1.8 - 0.2 - 0.25 - 0.109136], abs=1e-12)
    with pytest.raises(ValueError, match="whole number of physics steps of 0.003 s"):
        wearlab.trial(time_step_s=0.003)


def test_course_and_steering_settings_match_the_cli_options():
    # start gap, lap time limit, turn efficiency and steering trim are `wearlab trial`'s
    # options too: the same bits
    args = ("--start-gap-m", "0.3", "--lap-time-limit-s", "25", "--turn-efficiency", "0.8",
            "--steering-trim", "0.01")
    cli = cli_json("trial", "--preset", "thesis-gen002", *args)
    py = wearlab.trial(preset="thesis-gen002", start_gap_m=0.3, lap_time_limit_s=25,
                       turn_efficiency=0.8, steering_trim=0.01)
    assert bits(py, WALL_CLOCK_KEYS) == bits(cli, WALL_CLOCK_KEYS)
    # lap 1 starts 0.1 m nearer the far box: 2.2 - 0.3 - 0.25 - 0.109136
    assert py["lap_distances_m"][0] == pytest.approx(2.2 - 0.3 - 0.25 - 0.109136, abs=1e-12)
    with pytest.raises(ValueError, match="turn_efficiency"):
        wearlab.trial(turn_efficiency=0.0)


def test_vision_false_is_the_no_vision_option():
    # vision=False walks the protocol blind, as `wearlab trial --no-vision` does: the same bits,
    # and a trial other than the seeing one (the turn ends by dead reckoning)
    cli = cli_json("trial", "--preset", "thesis-gen002", "--laps", "2", "--no-vision")
    py = wearlab.trial(preset="thesis-gen002", laps=2, vision=False)
    assert bits(py, WALL_CLOCK_KEYS) == bits(cli, WALL_CLOCK_KEYS)
    seeing = wearlab.trial(preset="thesis-gen002", laps=2)
    assert py["sim_time_s"] != seeing["sim_time_s"]


def test_trace_arrays_cover_the_trial():
    # trace=True adds per-frame arrays whose last time is the simulated time and whose shapes
    # match twelve servos and four paws; life used per servo grows to the result's
    py = wearlab.trial(preset="thesis-gen002", trace=True)
    t = py["trace"]
    n = t["time_s"].shape[0]
    assert n > 100
    assert t["joint_rad"].shape == (n, 12) and t["torque_nm"].shape == (n, 12)
    assert t["base_pose"].shape == (n, 7) and t["paw_contact"].shape == (n, 4)
    assert t["paw_contact"].dtype == np.bool_
    assert np.all(np.diff(t["time_s"]) > 0)
    assert abs(t["time_s"][-1] - py["sim_time_s"]) < 0.05
    # the hottest traced winding is the trial's winding peak
    assert abs(t["winding_c"].max() - py["winding_peak_c"]) < 0.5
    assert t["servos"][0] == "legLF1"
    # life used per servo only grows and ends at each servo's life used in the result
    assert t["life_used"].shape == (n, 12)
    assert np.all(np.diff(t["life_used"], axis=0) >= 0)
    assert list(t["life_used"][-1]) == [s["life_used"] for s in py["servos"]]
    # paws and centre of mass: standing still before the walk (1.0-1.4 s), the four paws carry
    # the robot's weight (1.628 kg) and the centre of mass lies over the paws' rectangle
    assert t["paw_stance"].shape == (n, 4) and t["paw_stance"].dtype == np.bool_
    assert t["paw_position_m"].shape == (n, 4, 3) and t["paw_normal_force_n"].shape == (n, 4)
    assert t["com_m"].shape == (n, 3) and t["paw_slip_m"].shape == (n, 4)
    assert len(t["phase"]) == n and t["phase"][0] == "stand" and "turn" in t["phase"]
    still = (t["time_s"] >= 1.0) & (t["time_s"] <= 1.4)
    weight_n = t["paw_normal_force_n"][still].sum(axis=1)
    assert abs(weight_n.mean() - 1.628 * 9.81) < 0.02 * 1.628 * 9.81
    paws_xy = t["paw_position_m"][still][:, :, :2]
    com_xy = t["com_m"][still][:, :2]
    assert np.all(com_xy > paws_xy.min(axis=1)) and np.all(com_xy < paws_xy.max(axis=1))
    # momentum: over every frame the centre of mass's vertical velocity changes by the ground's
    # normal impulses less gravity's, over the robot's mass (Newton's second law, vertically)
    assert t["ground_impulse_n_s"].shape == (n, 5) and t["com_velocity_m_s"].shape == (n, 3)
    assert t["ground_pressure_centre_m"].shape == (n, 5, 2)
    assert t["angular_momentum_kg_m2_s"].shape == (n, 3)
    # the servos' torque-limited shares per frame average to the trial's clipped share
    assert t["torque_limited_share"].shape == (n, 12)
    assert abs(t["torque_limited_share"].mean() - py["plausibility"]["torque_limited_fraction"]) < 1e-9
    assert t["commanded_height_m"].shape == (n,) and t["commanded_pitch_rad"].shape == (n,)
    dt = np.diff(t["time_s"])
    dvz = np.diff(t["com_velocity_m_s"][:, 2])
    predicted = t["ground_impulse_n_s"][1:].sum(axis=1) / 1.628 - 9.81 * dt
    assert np.max(np.abs(dvz - predicted)) < 0.01 * 9.81 * dt.max()
    # horizontally only the ground's friction acts, so it alone changes the momentum
    assert t["ground_friction_n_s"].shape == (n, 5, 2)
    dvxy = np.diff(t["com_velocity_m_s"][:, :2], axis=0)
    assert np.max(np.abs(dvxy - t["ground_friction_n_s"][1:].sum(axis=1) / 1.628)) < 1e-3


def test_servo_and_life_match_cli_json():
    # wearlab.servo and wearlab.life give `wearlab servo --json` and `wearlab life --json`
    cli = cli_json("servo", "--torque-nm", "0.4", "--speed-rad-s", "2", "--duration-s", "30",
                   "--joint", "J2")
    py = wearlab.servo(torque_nm=0.4, speed_rad_s=2.0, duration_s=30.0, joint="J2",
                       trajectory=True)
    traj = py.pop("trajectory")
    assert bits(py) == bits(cli)
    assert traj["time_s"][0] == 0.0 and traj["time_s"][-1] == pytest.approx(30.0)
    assert traj["winding_c"].max() == pytest.approx(cli["winding_peak_c"], abs=1e-9)
    cli_life = cli_json("life", "--preset", "thesis-gen002", "--trials", "1")
    py_life = wearlab.life(preset="thesis-gen002", trials=1)
    assert bits(py_life) == bits(cli_life)


@pytest.mark.parametrize("genes, named", [
    ({**wearlab.preset_genes("thesis-gen002"), "g07": float("nan")}, "g07"),
    ({k: v for k, v in wearlab.preset_genes("thesis-gen002").items() if k != "g13"}, "g13"),
    ({**wearlab.preset_genes("thesis-gen002"), "g04": "fast"}, "g04"),
    ({**wearlab.preset_genes("thesis-gen002"), "g21": 1.0}, "g21"),
    (list(wearlab.preset_genes("thesis-gen002").values())[:19], "expected 20 values"),
])
def test_bad_genes_raise_value_error_naming_the_gene(genes, named):
    # a bad gene is a ValueError whose message names it, before any trial
    with pytest.raises(ValueError, match=named):
        wearlab.trial(genes=genes)


def test_cli_errors_keep_their_messages():
    # C++ bad-input errors arrive as ValueError with the command's message
    with pytest.raises(ValueError, match="unknown|expected one of"):
        wearlab.trial(preset="no-such-gait")
    with pytest.raises(ValueError, match="--ambient-c 120"):
        wearlab.servo(torque_nm=0.1, speed_rad_s=1.0, duration_s=1.0, ambient_c=120.0)


def test_threads_give_the_same_results_as_serial():
    # trials run in Python threads (the GIL released) equal the same trials run one by one;
    # genes given as a dict equal the preset they copy
    jobs = [dict(preset="thesis-gen002", seed=3),
            dict(genes=wearlab.preset_genes("thesis-gen002"), seed=4)]
    serial = [wearlab.trial(**j) for j in jobs]
    with ThreadPoolExecutor(max_workers=2) as pool:
        threaded = list(pool.map(lambda j: wearlab.trial(**j), jobs))
    assert [bits(r, WALL_CLOCK_KEYS) for r in threaded] == [bits(r, WALL_CLOCK_KEYS) for r in serial]
    assert serial[0]["speed_cm_s"] != serial[1]["speed_cm_s"]


class Nudger:
    """A user's ask/tell optimiser: steps one gene at a time from the best gait told so far."""

    def __init__(self, lower, upper, seed):
        self.lower, self.upper = np.asarray(lower), np.asarray(upper)
        self.rng = np.random.default_rng(seed)
        self.best, self.best_value = None, -math.inf
        self.asked, self.told, self.started = [], [], None

    def start(self, population, values):
        self.started = (len(population), list(values))
        for genes, value in zip(population, values):
            self.tell(genes, value)

    def ask(self):
        g = self.best.copy()
        i = self.rng.integers(len(g))
        g[i] += 0.05 * (self.upper[i] - self.lower[i]) * self.rng.choice([-1.0, 1.0])
        self.asked.append(g)
        return list(g)

    def tell(self, genes, value):
        self.told.append((np.array(genes), value))
        if value > self.best_value:
            self.best, self.best_value = np.array(genes), value


def test_python_learner_runs_in_a_study_beside_wearlab_learners(tmp_dir):
    # a Python ask/tell learner's trials appear in trials.csv as learner 'python', walked on the
    # same initial population, with the speeds it was told, and the study's progress reaches the
    # callback
    made, lines = [], []

    def factory(lower, upper, seed):
        made.append(Nudger(lower, upper, seed))
        return made[-1]

    out = os.path.join(tmp_dir, "study")
    result = wearlab.run_with(factory, TINY_SPEC, out, name="python", progress=lines.append)
    assert result["complete"]
    assert len(made) == 1 and lines
    rows = read_trials(out)
    ours = [r for r in rows if r["learner"] == "python"]
    theirs = [r for r in rows if r["learner"] == "random-search"]
    assert [r["trial"] for r in ours] == ["1", "2", "3", "4"]
    assert [r["origin"] for r in ours] == ["initial", "initial", "python", "python"]
    gene_ids = wearlab.gene_ids()
    genes = lambda r: np.array([float(r[g]) for g in gene_ids])
    # paired: the same initial population as the study's own learner
    for a, b in zip(ours[:2], theirs[:2]):
        assert np.array_equal(genes(a), genes(b))
    nudger = made[0]
    assert nudger.started[0] == 2
    for row, asked in zip(ours[2:], nudger.asked):
        assert np.allclose(genes(row), asked, rtol=1e-15, atol=0)
    told = [v for _, v in nudger.told]
    assert np.allclose(told, [float(r["speed_cm_s"]) for r in ours], rtol=1e-15, atol=0)
    runs = list(csv.DictReader(open(os.path.join(out, "runs.csv"))))
    assert {r["learner"] for r in runs} == {"random-search", "python"}
    with open(os.path.join(out, "spec.toml")) as f:
        assert "wearlab.run_with added learner 'python'" in f.read()


def test_learner_asks_what_the_study_asked(tmp_dir):
    # wearlab.Learner built from a spec and told the study's speeds proposes the study's gaits
    out = os.path.join(tmp_dir, "study")
    result = wearlab.study(TINY_SPEC, out, jobs=1)
    assert result["complete"] and "random-search" in result["table"]
    rows = read_trials(out)
    spec_path = os.path.join(tmp_dir, "tiny.toml")
    with open(spec_path, "w") as f:
        f.write(TINY_SPEC)
    learner = wearlab.Learner("random-search", spec=spec_path, seed=1)
    for row in rows:
        genes = learner.ask()
        expected = np.array([float(row[g]) for g in wearlab.gene_ids()])
        assert np.allclose(genes, expected, rtol=1e-15, atol=0)
        learner.tell(genes, float(row["speed_cm_s"]))
    assert learner.told == 4 and learner.name == "random-search"
    with pytest.raises(ValueError, match="last ask"):
        learner.tell(np.zeros(20), 1.0)
    with pytest.raises(ValueError, match="no-such-learner"):
        wearlab.Learner("no-such-learner")

#!/usr/bin/python3
"""wearlab from Python, as notebook cells (`# %%`; VS Code, Jupyter via jupytext, or plain
`/usr/bin/python3 studies/notebook_example.py` from the source tree after a build).

One trial, a plot of its trace, a small study that puts a Python optimiser beside wearlab's
random search on the same seeds, noise and wear accounting, and a figure of that study.
docs/python.md describes the module.
"""
# %%
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "build", "python"))  # or PYTHONPATH=build/python

import matplotlib

if "ipykernel" not in sys.modules:
    matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import wearlab

OUT = os.environ.get("WEARLAB_NOTEBOOK_OUT", os.path.join("wearlab-out", "notebook"))
os.makedirs(OUT, exist_ok=True)

# %% One trial: the thesis's generation-2 gait with noisy trial conditions (seed 1)
result = wearlab.trial(preset="thesis-gen002", seed=1, trace=True)
print(f"{result['speed_cm_s']:.2f} cm/s, {result['laps_completed']} laps, {result['end_reason']}")
print(f"robot life used: {result['life_used_max']:.3e} (max over servos)")

# %% The trace: joint torque and winding temperature of the front-left leg against time
trace = result["trace"]
fig, (ax_torque, ax_temp) = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
for s, name in enumerate(trace["servos"][:3]):
    ax_torque.plot(trace["time_s"], trace["torque_nm"][:, s], lw=0.6, label=name)
    ax_temp.plot(trace["time_s"], trace["winding_c"][:, s], label=name)
ax_torque.set_ylabel("joint torque [N·m]")
ax_temp.set_ylabel("winding [°C]")
ax_temp.set_xlabel("time [s]")
ax_torque.legend(loc="upper right", fontsize="small")
fig.tight_layout()
fig.savefig(os.path.join(OUT, "trace.png"), dpi=120)

# %% A small study: a Python (1+1) hill climber beside wearlab's random search
SPEC = """
[study]
name = "notebook"
seed = 2026
seeds = 2
budget = 8
population = 2
rest_s = 30.0

[[learner]]
name = "random-search"
"""


class OnePlusOne:
    """Keeps the best gait told; asks for it with Gaussian steps of 5 % of each gene's range."""

    def __init__(self, lower, upper, seed):
        self.width = np.asarray(upper) - np.asarray(lower)
        self.rng = np.random.default_rng(seed)
        self.best, self.best_speed = None, -np.inf

    def start(self, population, speeds_cm_s):
        for genes, speed in zip(population, speeds_cm_s):
            self.tell(genes, speed)

    def ask(self):
        return self.best + 0.05 * self.width * self.rng.standard_normal(len(self.best))

    def tell(self, genes, speed_cm_s):
        if speed_cm_s > self.best_speed:
            self.best, self.best_speed = np.array(genes), speed_cm_s


study_dir = os.path.join(OUT, "study")
outcome = wearlab.run_with(OnePlusOne, SPEC, study_dir, name="python-1+1", jobs=2,
                           resume=os.path.exists(os.path.join(study_dir, "runs")),
                           progress=print)
print(outcome["table"])

# %% A figure: best noise-free speed against physical trials, per learner and seed
trials = pd.read_csv(os.path.join(study_dir, "trials.csv"))
walked = trials[trials["evaluated"]]
fig, ax = plt.subplots(figsize=(7, 4))
for (learner, seed), run in walked.groupby(["learner", "seed"]):
    ax.step(run["trial"], run["best_true_speed_cm_s"], where="post",
            color="C0" if learner == "random-search" else "C1",
            label=learner if seed == 1 else None)
ax.set_xlabel("physical trial")
ax.set_ylabel("best true speed [cm/s]")
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(OUT, "convergence.png"), dpi=120)
print("figures in", OUT)

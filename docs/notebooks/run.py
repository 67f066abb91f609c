#!/usr/bin/env python3
"""Builds and runs the example notebook `docs/notebooks/ftarm-example.ipynb` headlessly with
nbclient (matplotlib's inline backend: no display needed), writing it back with its outputs and figures, so that the
committed notebook is the one that ran. `--check` runs it without writing (CI: any error in a
cell fails). Needs `pip install nbclient nbformat ipykernel matplotlib` and ftarm installed.

Usage: python docs/notebooks/run.py [--check]
"""

import argparse
import os
import sys

import nbformat
from nbclient import NotebookClient

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PATH = os.path.join(HERE, "ftarm-example.ipynb")

CELLS = [
    ("md", """# ftarm from Python: fault tolerance of a redundant arm

K = min_f ᶠσm (eq. 3 of Ben-Gharbia, Maciejewski and Roberts, ICRA 2015) is the smallest
singular value of the Jacobian left after the worst single locked joint. This notebook loads a
URDF, computes K over a batch of configurations, runs the self-motion of eq. 8, compares
presets and runs a study with a progress bar. Angles are radians, lengths metres."""),
    ("code", """import os, time
import numpy as np
import matplotlib.pyplot as plt
%matplotlib inline
import ftarm
print("ftarm", ftarm.__version__)"""),
    ("md", "## Load a URDF\n\nThe chain of revolute joints from the root to the tip, as exact DH rows."),
    ("code", """urdf = os.path.join(ROOT, "crates", "ftarm", "tests", "data", "urdf", "panda.urdf")
robot = ftarm.Robot.from_urdf(urdf)
print(robot, robot.joint_names)
print("limits (rad):\\n", robot.limits.round(3))"""),
    ("md", "## K over a batch, with a histogram\n\nThe fast kernel runs with the GIL released; `measures` gives every fσm too."),
    ("code", """rng = np.random.default_rng(1)
lo, hi = robot.limits.T
Q = lo + (hi - lo) * rng.uniform(size=(100_000, robot.dof))
t = time.perf_counter()
m = robot.measures(Q)
print(f"{len(Q)} configurations in {time.perf_counter() - t:.2f} s")
fig, ax = plt.subplots(1, 2, figsize=(10, 3.5))
ax[0].hist(m["k"], bins=80)
ax[0].set_xlabel("K (L = 1 m)"); ax[0].set_ylabel("configurations"); ax[0].set_title("K over the joint ranges")
ax[1].bar(np.arange(1, robot.dof + 1), np.bincount(m["worst"], minlength=robot.dof) / len(Q))
ax[1].set_xlabel("worst joint F"); ax[1].set_ylabel("share"); ax[1].set_title("which failure sets K")
fig.tight_layout()"""),
    ("md", "Your own Jacobians (from Pinocchio, MuJoCo, Drake, …) go through `ftarm.k_of_jacobian`:"),
    ("code", """J = robot.jacobian(Q[:5])           # (5, 6, 7), linear rows on top
print(ftarm.k_of_jacobian(J), robot.k(Q[:5]))"""),
    ("md", "## Self-motion (eq. 8)\n\nThe stepper moves along the self-motion manifold, raising ρK + I while the pose holds."),
    ("code", """q0 = Q[np.argmin(m["k"][:1000])]
run = robot.selfmotion(q0, rho=1.0, max_steps=400)
print("steps", run["steps"], "finish:", run["finish"], "largest pose drift", run["max_pose_error"])
fig, ax = plt.subplots(figsize=(6, 3.2))
ax.plot(run["k"], label="K"); ax.plot(run["isotropy"], label="I")
ax.set_xlabel("accepted step"); ax.legend(); ax.set_title("K and I along the self-motion")
fig.tight_layout()"""),
    ("md", "## Presets compared\n\nThe same random sampling for every arm, on the reference SVD path (`ftarm compare`)."),
    ("code", """rows = ftarm.compare(["pa10", "optimized", "panda", "iiwa7"], configs=2000, starts=4)
for name, med, p90, zero in zip(rows["name"], rows["k_median"], rows["k_p90"], rows["structural_zero"]):
    print(f"{name:28s} median K {med:.4f}  p90 {p90:.4f}  structural zero: {zero}")
fig, ax = plt.subplots(figsize=(6, 3.2))
ax.bar(rows["name"], rows["k_median"])
ax.set_ylabel("median K (L = 1 m)"); ax.tick_params(axis="x", rotation=20)
fig.tight_layout()"""),
    ("md", "## A study with a progress bar\n\nEvery study takes `progress(done, total)`; Ctrl-C stops it."),
    ("code", """def bar(done, total, width=40):
    filled = width * done // max(total, 1)
    print(f"\\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total}", end="", flush=True)

table = ftarm.trajectory(ftarm.Robot.preset("optimized"), step=0.5, starts=8, progress=bar)
print()
points = table["points"]
fig, ax = plt.subplots(figsize=(6, 3.2))
ax.plot(points["offset"], points["k"], "o-")
ax.set_xlabel("offset along x (m)"); ax.set_ylabel("max K"); ax.set_title("Fig. 4: K along a line")
fig.tight_layout()"""),
]


def build():
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    setup = nbformat.v4.new_code_cell(f"ROOT = {ROOT!r}  # the repository (set by docs/notebooks/run.py)")
    cells = [setup]
    for kind, text in CELLS:
        cells.append(nbformat.v4.new_markdown_cell(text) if kind == "md" else nbformat.v4.new_code_cell(text))
    nb.cells = cells
    return nb


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--check", action="store_true", help="run without writing the notebook")
    a = p.parse_args()
    nb = build()
    NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": HERE}}).execute()
    if not a.check:
        # The ROOT cell names this machine's checkout: written as a relative path instead.
        nb.cells[0].source = 'ROOT = os.path.join("..", "..")  # the repository, from docs/notebooks'
        nb.cells[0].outputs = []
        nb.cells[0].source = "import os\n" + nb.cells[0].source
        nbformat.write(nb, PATH)
        print("wrote", PATH)
    print("notebook ran:", sum(c.cell_type == "code" for c in nb.cells), "code cells")


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Side-by-side benchmark of K = min_f fσm (eq. 3 of Ben-Gharbia et al., ICRA 2015) on the
Table III arm: numpy (vectorised batch), Robotics Toolbox (jacob0 + numpy SVD), Pinocchio
(Jacobian + numpy SVD), `ftarm bench` and the ftarm Python package (ftarm-py: `robot.k(Q)` on
the whole array, and what a Python loop pays per `robot.measure(q)` / `robot.k(q)` call), all
on one set of random configurations.

Run through bench/run.sh, which makes the virtual environment. Every peer runs on one thread
(BLAS/OpenMP threads are pinned to 1 before numpy is imported); ftarm also reports its
all-threads figure.
"""

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ[var] = "1"

import numpy as np  # noqa: E402

# Table III (standard DH): alpha (deg), a (m), d (m); the home is eq. 18's design configuration.
ALPHA_DEG = [-90, 90, -90, 90, -90, 90, 0]
A = [0, 2, 0, 2, 0, 0, 0]
D = [0, 0, 0, 0, 0, 0, 1.1]
HOME_DEG = [0, 23, 132, 316, 307, 273, 114]
N = 7


def failure_k(jacobians):
    """K for a stack of 6×7 Jacobians: the smallest σ₆ over the seven 6×6 failure Jacobians."""
    m = jacobians.shape[0]
    sub = np.empty((m, N, 6, 6))
    for f in range(N):
        sub[:, f] = np.delete(jacobians, f, axis=2)
    sigma = np.linalg.svd(sub, compute_uv=False)  # (m, 7, 6), descending
    return sigma[:, :, 5].min(axis=1)


def numpy_jacobians(thetas):
    """Vectorised standard-DH FK and geometric Jacobians, linear rows on top: (m, 6, 7)."""
    m = thetas.shape[0]
    rot = np.broadcast_to(np.eye(3), (m, 3, 3)).copy()
    pos = np.zeros((m, 3))
    axes = np.empty((m, N, 3))
    points = np.empty((m, N, 3))
    for k in range(N):
        axes[:, k] = rot[:, :, 2]
        points[:, k] = pos
        ct, st = np.cos(thetas[:, k]), np.sin(thetas[:, k])
        ca, sa = np.cos(np.radians(ALPHA_DEG[k])), np.sin(np.radians(ALPHA_DEG[k]))
        t = np.zeros((m, 3, 3))
        t[:, 0, 0], t[:, 0, 1], t[:, 0, 2] = ct, -st * ca, st * sa
        t[:, 1, 0], t[:, 1, 1], t[:, 1, 2] = st, ct * ca, -ct * sa
        t[:, 2, 1], t[:, 2, 2] = sa, ca
        trans = np.stack([A[k] * ct, A[k] * st, np.full(m, float(D[k]))], axis=1)
        pos = pos + np.einsum("mij,mj->mi", rot, trans)
        rot = rot @ t
    lever = pos[:, None, :] - points
    j = np.empty((m, 6, N))
    j[:, :3, :] = np.cross(axes, lever).transpose(0, 2, 1)
    j[:, 3:, :] = axes.transpose(0, 2, 1)
    return j


CLOCK = time.perf_counter


def stacked_k(jacobians, batch=10000):
    """K of many Jacobians with numpy's stacked SVD, in batches (the peers' best use of numpy)."""
    out = np.empty(len(jacobians))
    for i in range(0, len(jacobians), batch):
        out[i : i + batch] = failure_k(jacobians[i : i + batch])
    return out


def run_numpy(thetas, batch=10000):
    out = np.empty(len(thetas))
    start = CLOCK()
    for i in range(0, len(thetas), batch):
        out[i : i + batch] = failure_k(numpy_jacobians(thetas[i : i + batch]))
    return out, CLOCK() - start


def run_rtb(thetas):
    import roboticstoolbox as rtb

    links = [rtb.RevoluteDH(d=D[k], a=A[k], alpha=np.radians(ALPHA_DEG[k])) for k in range(N)]
    robot = rtb.DHRobot(links, name="table3")
    jac = np.empty((len(thetas), 6, N))
    start = CLOCK()
    for i, q in enumerate(thetas):
        jac[i] = robot.jacob0(q)
    out = stacked_k(jac)
    return out, CLOCK() - start


def run_pinocchio(thetas):
    import pinocchio as pin

    model = pin.Model()
    parent = 0
    placement = pin.SE3.Identity()
    for k in range(N):
        parent = model.addJoint(parent, pin.JointModelRZ(), placement, f"joint{k + 1}")
        # Frame k = frame k−1 · Rz(θ_k) · Tz(d_k) · Tx(a_k) · Rx(α_k); joint k+1 turns about its z.
        alpha = np.radians(ALPHA_DEG[k])
        ca, sa = np.cos(alpha), np.sin(alpha)
        rx = np.array([[1, 0, 0], [0, ca, -sa], [0, sa, ca]])
        placement = pin.SE3(rx, np.array([A[k], 0.0, D[k]]))
    frame = model.addFrame(pin.Frame("tool", parent, 0, placement, pin.FrameType.OP_FRAME))
    data = model.createData()
    jac = np.empty((len(thetas), 6, N))
    start = CLOCK()
    for i, q in enumerate(thetas):
        jac[i] = pin.computeFrameJacobian(model, data, q, frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
    out = stacked_k(jac)
    return out, CLOCK() - start


def run_ftarm(binary, thetas, threads, clock):
    with tempfile.TemporaryDirectory() as tmp:
        cfg = os.path.join(tmp, "configurations.txt")
        kout = os.path.join(tmp, "k.txt")
        np.savetxt(cfg, thetas, fmt="%.17e")
        cmd = [binary, "bench", "--json", "--input", cfg, "--k-out", kout, "--clock", clock]
        if threads:
            cmd += ["--threads", str(threads)]
        report = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        return report, np.loadtxt(kout)


def run_ftarm_py(thetas, threads, loop_configurations=20_000):
    """ftarm-py from Python: the batch K on one thread and on every core (wall clock, the
    GIL released), and Python loops of one-configuration calls (the per-call overhead)."""
    import ftarm

    robot = ftarm.Robot.preset("optimized")
    robot.k(thetas[:1000], threads=1)  # warm up
    start = CLOCK()
    k1 = robot.k(thetas, threads=1)
    t1 = CLOCK() - start
    start = time.perf_counter()
    kall = robot.k(thetas, threads=threads or None)
    tall = time.perf_counter() - start
    assert np.array_equal(k1, kall)
    rows = thetas[:loop_configurations]
    start = CLOCK()
    for q in rows:
        robot.measure(q)
    t_measure = CLOCK() - start
    start = CLOCK()
    for q in rows:
        robot.k(q)
    t_k = CLOCK() - start
    return k1, {
        "ftarm-py robot.k(Q), 1 thread": len(thetas) / t1,
        f"ftarm-py robot.k(Q), {'all' if not threads else threads} threads (wall)": len(thetas) / tall,
        "ftarm-py robot.k(q) in a Python loop": len(rows) / t_k,
        "ftarm-py robot.measure(q) in a Python loop (reference + ∇)": len(rows) / t_measure,
    }


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--ftarm", required=True, help="path to the ftarm binary")
    p.add_argument("--configurations", type=int, default=100_000)
    p.add_argument("--rtb-configurations", type=int, default=5_000)
    p.add_argument("--pinocchio-configurations", type=int, default=20_000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--threads", type=int, default=0, help="ftarm's all-threads figure (0: every core)")
    p.add_argument("--markdown", help="also write the table as Markdown to this file")
    p.add_argument("--clock", choices=["wall", "cpu"], default="wall",
                   help="wall time, or process/thread CPU time (steadier on a loaded machine); "
                        "ftarm's all-threads figure is always wall time")
    a = p.parse_args()
    global CLOCK
    CLOCK = time.process_time if a.clock == "cpu" else time.perf_counter

    rng = np.random.default_rng(a.seed)
    thetas = rng.uniform(-np.pi, np.pi, size=(a.configurations, N))
    thetas[0] = np.radians(HOME_DEG)

    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"{a.configurations} configurations of the Table III arm (seed {a.seed}) on {cpu_name()}, "
          f"{os.cpu_count()} logical CPUs, load average {load:.2f}, {a.clock} clock", flush=True)
    k_np, t_np = run_numpy(thetas)
    print(f"  numpy done ({t_np:.2f} s)", flush=True)
    m_rtb = min(a.rtb_configurations, a.configurations)
    k_rtb, t_rtb = run_rtb(thetas[:m_rtb])
    print(f"  roboticstoolbox done ({t_rtb:.2f} s)", flush=True)
    m_pin = min(a.pinocchio_configurations, a.configurations)
    k_pin, t_pin = run_pinocchio(thetas[:m_pin])
    print(f"  pinocchio done ({t_pin:.2f} s)", flush=True)
    report, k_ft = run_ftarm(a.ftarm, thetas, a.threads, a.clock)
    print("  ftarm done", flush=True)
    try:
        k_py, py_rows = run_ftarm_py(thetas, a.threads)
        print("  ftarm-py done", flush=True)
    except ImportError as e:
        k_py, py_rows = None, {}
        print(f"  ftarm-py not installed ({e}); bench/run.sh builds it", flush=True)

    # Agreement on K: every peer against ftarm's fast kernel (and numpy) on the same configurations.
    checks = {
        "numpy": np.abs(k_np - k_ft).max(),
        "roboticstoolbox": np.abs(k_rtb - k_ft[:m_rtb]).max(),
        "pinocchio": np.abs(k_pin - k_ft[:m_pin]).max(),
    }
    if k_py is not None:
        checks["ftarm-py"] = np.abs(k_py - k_ft).max()
    home_k = k_ft[0]

    rates = {
        "numpy (vectorised batch)": a.configurations / t_np,
        "roboticstoolbox jacob0 + numpy stacked SVD": m_rtb / t_rtb,
        "pinocchio Jacobian + numpy stacked SVD": m_pin / t_pin,
    }
    peers = list(rates.items())
    ftarm_rows = [
        ("ftarm reference (nalgebra SVDs)", report["reference_k_single"]),
        ("ftarm fast K, 1 thread", report["k_eval_single"]),
        (f"ftarm fast K, {report['threads']} threads", report["k_eval_all_threads"]),
        ("ftarm K > 0.2 test, 1 thread", report["threshold_single"]),
        ("ftarm measures + ∇K + ∇I, 1 thread", report["grad_single"]),
        ("ftarm stepper step, 1 thread", report["stepper_step_single"]),
    ] + list(py_rows.items())
    short = ["numpy", "RTB", "Pinocchio"]
    header = "| implementation | evals/s | µs/eval | " + " | ".join(f"× {s}" for s in short) + " |"
    lines = [header, "|" + "---|" * (3 + len(short))]
    for name, r in peers + ftarm_rows:
        ratios = " | ".join(f"{r / pr:.1f}" for _, pr in peers)
        lines.append(f"| {name} | {r:,.0f} | {1e6 / r:.3f} | {ratios} |")
    agree = all(v <= 1e-9 for v in checks.values())
    summary = [
        "",
        "max |K − K_ftarm| (on each peer's configurations): "
        + ", ".join(f"{k} {v:.1e}" for k, v in checks.items())
        + ("  → all agree to 1e-9" if agree else "  → DISAGREEMENT above 1e-9"),
        f"K at the design configuration (eq. 18): {home_k:.6f} (the paper prints 0.3672; 0.366752 is ftarm's own reference SVD value)",
        f"ftarm fallbacks to the exact SVD per configuration: {report['fallbacks_per_configuration']:.4f}",
        f"peers timed on {a.configurations} (numpy), {m_rtb} (RTB), {m_pin} (Pinocchio) configurations; "
        f"ftarm on all {report['configurations']}; {a.clock} clock, load average {load:.2f}",
    ]
    text = "\n".join(lines + summary)
    print()
    print(text)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(text + "\n")
    return 0 if agree else 1


if __name__ == "__main__":
    sys.exit(main())

"""Parity with the CLI: to_urdf, compare, volume (through the core's study layer), manifold,
the length scale, joint names, base and tool frames, pickling. Where the CLI binary is
available ($FTARM_CLI) the Python result is checked against its output value for value;
independent checks (FK of every manifold point, the URDF read back, hand-derived frames) run
in any case."""

import json
import os
import pickle
import subprocess
import tempfile

import numpy as np
import pytest

import ftarm

DATA = os.path.join(os.path.dirname(__file__), "..", "..", "ftarm", "tests", "data", "urdf")


def test_joint_names_base_and_tool():
    robot = ftarm.Robot.from_urdf(os.path.join(DATA, "panda.urdf"))
    assert robot.joint_names == [f"panda_joint{i}" for i in range(1, 8)]
    assert ftarm.Robot.preset("optimized").joint_names == [f"joint {i}" for i in range(1, 8)]
    r = ftarm.Robot.from_dh([0.3, -0.2, 1.0], [0.5, 0.4, 0.3], [0.1, 0.0, 0.2], tool=[0.1, 0.2, 0.3])
    assert np.array_equal(r.base, np.eye(4))
    tool = np.eye(4)
    tool[:3, 3] = [0.1, 0.2, 0.3]
    assert np.array_equal(r.tool, tool)
    # The pose is base · Π A_i · tool (checked with the frames the attributes give).
    q = np.array([0.4, -1.1, 2.0])
    t = r.base.copy()
    for alpha, a, d, th in zip([0.3, -0.2, 1.0], [0.5, 0.4, 0.3], [0.1, 0.0, 0.2], q):
        ct, st, ca, sa = np.cos(th), np.sin(th), np.cos(alpha), np.sin(alpha)
        t = t @ np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d], [0, 0, 0, 1]])
    assert np.abs(t @ r.tool - r.fkine(q)).max() < 1e-15
    assert robot.limits.shape == (7, 2) and robot.length_scale == 1.0


def test_pickle_round_trip_is_equal_and_gives_the_same_bits():
    q = np.random.default_rng(1).uniform(-2, 2, (300, 7))
    for robot in [
        ftarm.Robot.preset("panda"),
        ftarm.Robot.from_urdf(os.path.join(DATA, "panda.urdf")),
        ftarm.Robot.preset("optimized").with_length_scale("auto"),
    ]:
        copy = pickle.loads(pickle.dumps(robot))
        assert copy == robot and hash(copy) == hash(robot)
        assert copy.to_json() == robot.to_json() and copy.joint_names == robot.joint_names
        assert np.array_equal(copy.k(q), robot.k(q))
        assert np.array_equal(copy.jacobian(q), robot.jacobian(q))
        assert np.array_equal(copy.limits, robot.limits)
    assert ftarm.Robot.preset("panda") != ftarm.Robot.preset("optimized")
    assert ftarm.Robot.preset("panda") != "panda"


def test_a_robot_crosses_to_a_process_pool():
    import concurrent.futures
    import multiprocessing

    robot = ftarm.Robot.preset("optimized")
    q = np.random.default_rng(2).uniform(-np.pi, np.pi, (4, 200, 7))
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(2, mp_context=ctx) as pool:
        ks = list(pool.map(robot.k, q))
    for k, qi in zip(ks, q):
        assert np.array_equal(k, robot.k(qi))


def test_to_urdf_reads_back_to_the_same_kinematics(tmp_path):
    for name in ["optimized", "panda", "modified", "iiwa7"]:
        robot = ftarm.Robot.preset(name)
        text = robot.to_urdf()
        back = ftarm.Robot.from_urdf(text)
        assert back.dof == robot.dof
        q = np.random.default_rng(3).uniform(-np.pi, np.pi, (100, robot.dof))
        # URDF stores the frames to 17 significant digits; the chain is rebuilt from them.
        assert np.abs(back.fkine(q) - robot.fkine(q)).max() < 1e-12, name
        assert np.abs(back.jacobian(q) - robot.jacobian(q)).max() < 1e-12, name
    path = tmp_path / "arm.urdf"
    assert robot.to_urdf(path) == path.read_text()
    assert robot.to_urdf(str(path)) == path.read_text()
    with pytest.raises(ValueError, match="path"):
        robot.to_urdf(tmp_path)


def test_to_urdf_equals_the_cli_export(cli):
    binary = os.environ["FTARM_CLI"]
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "a.urdf")
        subprocess.run([binary, "export", "--robot", "panda", "--format", "urdf", "--out", out], check=True)
        with open(out) as f:
            assert f.read() == ftarm.Robot.preset("panda").to_urdf()


def test_with_length_scale():
    robot = ftarm.Robot.preset("optimized")
    q = np.random.default_rng(4).uniform(-np.pi, np.pi, (50, 7))
    scaled = robot.with_length_scale(2)
    assert scaled.length_scale == 2.0
    assert np.array_equal(scaled.jacobian(q)[:, :3], robot.jacobian(q)[:, :3] / 2)
    auto = robot.with_length_scale("auto")
    # auto = Σ √(aᵢ² + dᵢ²) + |tool| = 2 + 2 + 1.1 m for Table III.
    assert auto.length_scale == pytest.approx(5.1, abs=1e-12)
    assert robot.length_scale == 1.0  # the original is unchanged
    for bad in [0, -1.0, float("nan"), "far"]:
        with pytest.raises(ValueError, match="length_scale"):
            robot.with_length_scale(bad)
    for bad in [True, None, [1.0]]:
        with pytest.raises(TypeError, match="length_scale"):
            robot.with_length_scale(bad)


def test_compare_rows_are_consistent_and_pa10_is_structurally_zero():
    seen = []
    rows = ftarm.compare(["pa10", ftarm.Robot.preset("optimized")], configs=200, starts=2, progress=lambda d, t: seen.append((d, t)))
    assert list(rows["name"]) == ["PA-10", "Optimized (Table III)"]
    assert list(rows["structural_zero"]) == [True, False]
    qs = np.stack([rows[k] for k in ["k_min", "k_p25", "k_median", "k_p75", "k_p90", "k_p99", "k_max"]], 1)
    assert (np.diff(qs, axis=1) >= 0).all()
    assert np.allclose(np.nansum(rows["worst_joint_share"], axis=1), 1.0, atol=1e-12)
    assert seen and seen[-1][0] == seen[-1][1]
    # best_k is the larger of a short optimize run and the ascent from the best sample, so at
    # least the largest K sampled; Table III's optimum is eq. 18's 0.3668 (below 0.372).
    assert (rows["best_k"] >= rows["k_max"]).all() and rows["best_k"][1] < 0.372
    scaled = ftarm.compare(["optimized"], configs=50, starts=1, length_scale=2.0)
    assert scaled["length_scale"][0] == 2.0
    with pytest.raises(ValueError, match=r"robots\[1\]: 'nope' is not a preset"):
        ftarm.compare(["pa10", "nope"])
    with pytest.raises(ValueError, match="robots"):
        ftarm.compare("pa10")
    with pytest.raises(ValueError, match="configs"):
        ftarm.compare(["pa10"], configs=1)


def test_compare_equals_the_cli(cli):
    got = ftarm.compare(["pa10", "optimized"], configs=100, starts=2, length_scale="auto")
    want = cli("compare", "--robot", "pa10", "--robot", "optimized", "--configs", "100", "--starts", "2", "--length-scale", "auto")["robots"]
    for i, row in enumerate(want):
        for key in ["k_min", "k_median", "k_max", "fraction_above", "best_k", "length_scale", "structural_zero"]:
            assert got[key][i] == row[key], key
        assert np.array_equal(got["worst_joint_share"][i][: row["dof"]], row["worst_joint_share"])


def test_volume_equals_the_cli_result_file(cli):
    seen = []
    got = ftarm.volume(ftarm.Robot.preset("optimized"), resolution=3, orientations=2, ik_starts=1, progress=lambda d, t: seen.append(t))
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "v.json")
        cli("volume", "--robot", "optimized", "--resolution", "3", "--orientations", "2", "--ik-starts", "1", "--result", path)
        with open(path) as f:
            want = json.load(f)["body"]["volume"]
    assert got["radius"] == want["radius"] and got["resolution"] == 3
    for key in ["evaluated", "reachable", "ft_global", "ft_local"]:
        assert list(got["cells"][key]) == [c[key] for c in want["cells"]], key
    assert np.array_equal(got["cells"]["position"], [c["position"] for c in want["cells"]])
    assert seen


def test_volume_cells_count_what_they_should():
    got = ftarm.volume(ftarm.Robot.preset("optimized"), resolution=2, orientations=3, ik_starts=1, mode="global")
    cells = got["cells"]
    assert (cells["evaluated"] == 3).all()
    assert (cells["ft_global"] <= cells["reachable"]).all() and (cells["reachable"] <= 3).all()
    assert got["global"] and not got["local"]
    with pytest.raises(ValueError, match="resolution"):
        ftarm.volume(ftarm.Robot.preset("optimized"), resolution=1)
    with pytest.raises(ValueError, match="mode"):
        ftarm.volume(ftarm.Robot.preset("optimized"), mode="all")


def test_manifold_points_hold_the_pose_and_carry_their_measures():
    robot = ftarm.Robot.preset("optimized")
    m = robot.manifold(step=0.05)
    assert m["nullity"] == 1 and m["length_scale"] == 1.0
    c = m["components"][0]
    q = c["q"]
    assert q.shape[1] == 7 and len(q) > 20
    pose = robot.fkine(robot.home)
    assert np.abs(robot.fkine(q) - pose).max() < 1e-8  # the corrector's tolerance
    ref = robot.measures(q)
    assert (np.abs(c["k"] - ref["k"]) <= 1e-10 * ref["k"] + 1e-12).all()
    assert (np.abs(c["fsigma"] - ref["fsigma"]) <= 1e-10 * ref["fsigma"] + 1e-12).all()
    steps = np.angle(np.exp(1j * np.diff(q, axis=0)))  # joint angles are kept modulo 2π
    assert (np.diff(c["s"]) > 0).all() and (np.linalg.norm(steps, axis=1) <= 0.05 + 1e-9).all()
    assert c["k_max"] >= c["k"].max() and c["best"]["k"] == c["k_max"]
    assert c["k_max"] >= 0.366752 - 1e-6  # eq. 18's K lies on this manifold
    locked = robot.manifold(locked=[0, 1])
    assert np.array_equal(np.unique(locked["components"][0]["q"][:, :2], axis=0), robot.home[None, :2])
    with pytest.raises(ValueError, match="step"):
        robot.manifold(step=1.0)
    with pytest.raises(ValueError, match="task"):
        robot.manifold(task="orientation")


def test_manifold_equals_the_cli(cli):
    robot = ftarm.Robot.preset("optimized")
    got = robot.manifold()
    want = cli("manifold", "--robot", "optimized")
    assert got["nullity"] == want["nullity"] and len(got["components"]) == len(want["components"])
    for g, w in zip(got["components"], want["components"]):
        assert g["closed"] == w["closed"] and len(g["s"]) == w["points"]
        assert g["k_max"] == w["k_max"] and g["length"] == w["length"]


def test_help_shows_every_default_and_the_docstrings_are_current():
    import pydoc

    text = pydoc.render_doc(ftarm, renderer=pydoc.plaintext)
    assert "Ellipsis" not in text
    for name in ftarm.PRESETS:
        assert f'"{name}"' in ftarm.Robot.preset.__doc__, name
    for ctor in ["preset", "from_urdf", "from_json", "from_dh", "from_rtb"]:
        assert f"Robot.{ctor}" in ftarm.Robot.__doc__, ctor
    assert "locked=()" in ftarm.Robot.selfmotion.__text_signature__
    assert "from_=-6.0" in ftarm.trajectory.__text_signature__

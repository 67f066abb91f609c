"""Robot.measure is bit-equal to `ftarm measure --json` (the same core path) on the presets
and on random arms of both DH conventions, n = 2…12."""

import json

import numpy as np
import pytest

import ftarm
from conftest import deg_text, random_arm_json

KEYS = ["singular_values", "sigma_fail", "k", "isotropy", "sigma_ave", "bound", "grad_k", "grad_i"]


def assert_bit_equal(m, ref):
    for key in KEYS:
        got = np.asarray(getattr(m, key), dtype=float)
        want = np.asarray(ref[key], dtype=float)
        assert got.shape == want.shape, key
        assert np.array_equal(got, want), f"{key}: {got} != {want}"
    assert m.worst_joint == ref["worst_joint"]
    assert np.array_equal(m.jacobian, np.array(ref["jacobian"]))
    assert np.array_equal(m.position, np.array(ref["pose"]["position"]))
    assert np.array_equal(m.rotation, np.array(ref["pose"]["rotation"]))
    assert np.array_equal(m.pose[:3, :3], m.rotation) and np.array_equal(m.pose[:3, 3], m.position)


@pytest.mark.parametrize("name", ftarm.PRESETS)
def test_presets_equal_the_cli(cli, name):
    robot = ftarm.Robot.preset(name)
    rng = np.random.default_rng(11)
    # The home configuration, then random ones (degrees for the CLI, radians here).
    ref = cli("measure", "--robot", name)
    assert_bit_equal(robot.measure(), ref)
    for _ in range(4):
        deg = rng.uniform(-180, 180, robot.dof)
        ref = cli("measure", "--robot", name, "--theta-deg", deg_text(deg), "--allow-outside-limits")
        assert_bit_equal(robot.measure(np.radians(deg)), ref)


def test_table_iii_at_eq_18():
    m = ftarm.Robot.preset("optimized").measure()
    assert abs(m.k - 0.366752) < 1e-6  # the paper prints 0.3672
    assert m.worst_joint == 2
    assert m.bound == pytest.approx(m.singular_values[0] * np.sqrt(1 / 7), rel=1e-15)


@pytest.mark.parametrize("convention", ["standard", "modified"])
def test_random_arms_equal_the_cli(cli, tmp_path, convention):
    rng = np.random.default_rng(5 if convention == "standard" else 6)
    for n in [2, 5, 6, 7, 8, 12]:
        spec = random_arm_json(rng, n, convention)
        path = tmp_path / f"arm{n}.json"
        path.write_text(json.dumps(spec))
        robot = ftarm.Robot.from_json(str(path))
        same = ftarm.Robot.from_json(path)  # os.PathLike too
        deg = rng.uniform(-180, 180, n)
        ref = cli("measure", "--robot", str(path), "--theta-deg", deg_text(deg))
        assert_bit_equal(robot.measure(np.radians(deg)), ref)
        assert same.measure(np.radians(deg)).k == ref["k"]
        # The JSON text itself gives the same robot.
        assert ftarm.Robot.from_json(json.dumps(spec)).measure(np.radians(deg)).k == ref["k"]


def test_to_json_round_trips():
    robot = ftarm.Robot.preset("optimized")
    again = ftarm.Robot.from_json(robot.to_json())
    assert again.to_json() == robot.to_json()
    assert np.array_equal(again.home, robot.home)
    assert again.measure().k == robot.measure().k


def test_the_package_docstring_example_runs():
    import doctest

    result = doctest.testmod(ftarm)
    assert result.attempted >= 4 and result.failed == 0

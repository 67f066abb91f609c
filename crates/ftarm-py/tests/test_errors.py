"""Bad input raises a Python exception with the core's message naming what is wrong; a Rust
panic becomes ftarm.PanicException and the interpreter goes on."""

import json

import numpy as np
import pytest

import ftarm


@pytest.fixture(scope="module")
def robot():
    return ftarm.Robot.preset("optimized")


def test_wrong_shapes_name_the_expected_shape(robot):
    with pytest.raises(ValueError, match=r"q: must have shape \(N, 7\) or \(7,\).*got shape \(10, 6\)"):
        robot.k(np.zeros((10, 6)))
    with pytest.raises(ValueError, match=r"got shape \(5,\)"):
        robot.k(np.zeros(5))
    with pytest.raises(ValueError, match=r"got shape \(2, 3, 7\)"):
        robot.k_above(np.zeros((2, 3, 7)), 0.2)
    with pytest.raises(ValueError, match=r"q: must have shape \(N, 7\) for"):
        robot.measure_batch(np.zeros(7))
    with pytest.raises(ValueError, match=r"q: must have shape \(7,\)"):
        robot.measure(np.zeros((1, 7)))


def test_non_numbers_and_nan_are_refused(robot):
    with pytest.raises(ValueError, match=r"q\[1, 2\]: NaN is not finite"):
        q = np.zeros((3, 7))
        q[1, 2] = np.nan
        robot.k(q)
    with pytest.raises(ValueError, match=r"q\[3\]: inf is not finite"):
        robot.measure(np.array([0, 0, 0, np.inf, 0, 0, 0]))
    with pytest.raises(TypeError, match=r"^q: expected real numbers \(int or float\) as joint angles \(rad\), got dtype <U1"):
        robot.k(np.array([["a"] * 7]))
    if np.lib.NumpyVersion(np.__version__) >= "1.24.0":  # older numpy made a ragged list an object array
        with pytest.raises(ValueError, match=r"^q: expected an array of real numbers as joint angles \(rad\): setting an array element with a sequence"):
            robot.k([[0.0] * 7, [0.0] * 6])
    with pytest.raises(ValueError, match="gamma: must be a finite number"):
        robot.k_above(np.zeros((1, 7)), float("nan"))


def test_unknown_presets_and_bad_json(tmp_path):
    with pytest.raises(ValueError, match=r"preset 'pa11': unknown; the presets are pa10, modified, optimized"):
        ftarm.Robot.preset("pa11")
    with pytest.raises(ValueError, match="robot JSON: joints: invalid robot JSON: EOF while parsing"):
        ftarm.Robot.from_json('{"name": "x", "joints": [')
    bad = json.loads(ftarm.Robot.preset("pa10").to_json())
    bad["joints"][2]["a"] = 1e9
    with pytest.raises(ValueError, match=r"joints\[2\] \(joint 3\)\.a: \|1000000000\| m exceeds"):
        ftarm.Robot.from_json(json.dumps(bad))
    bad = json.loads(ftarm.Robot.preset("pa10").to_json())
    bad["wheels"] = 4
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(bad))
    with pytest.raises(ValueError, match=r"bad\.json: wheels: invalid robot JSON: unknown field `wheels`"):
        ftarm.Robot.from_json(path)
    with pytest.raises(FileNotFoundError) as e:
        ftarm.Robot.from_json(tmp_path / "missing.json")
    assert e.value.filename.endswith("missing.json")


def test_bad_dh_columns():
    with pytest.raises(ValueError, match=r"a: has 6 entries but alpha has 7"):
        ftarm.Robot.from_dh(np.zeros(7), np.zeros(6), np.zeros(7))
    with pytest.raises(ValueError, match=r"convention: must be 'standard' or 'modified', got 'craig'"):
        ftarm.Robot.from_dh(np.zeros(7), np.zeros(7), np.zeros(7), convention="craig")
    with pytest.raises(ValueError, match=r"d\[1\]: NaN is not finite"):
        ftarm.Robot.from_dh(np.zeros(7), np.zeros(7), [0, np.nan, 0, 0, 0, 0, 0])
    with pytest.raises(ValueError, match=r"joints: a robot needs 2 to 32 joints, got 1"):
        ftarm.Robot.from_dh([0.0], [1.0], [0.0])
    with pytest.raises(ValueError, match=r"limits_deg: minimum .* must be below maximum"):
        ftarm.Robot.from_dh(np.zeros(3), np.ones(3), np.zeros(3), limits=[None, (1.0, -1.0), None])
    with pytest.raises(ValueError, match=r"tool: must have 3 coordinates, got 2"):
        ftarm.Robot.from_dh(np.zeros(3), np.ones(3), np.zeros(3), tool=[0, 1])


def test_bad_options(robot):
    with pytest.raises(ValueError, match=r"threads: must be between 1 and 1024"):
        robot.k(np.zeros((2, 7)), threads=0)
    with pytest.raises(ValueError, match=r"^threads: must be between 1 and 1024 \(or None for every core\), got -1"):
        robot.k(np.zeros((2, 7)), threads=-1)
    with pytest.raises(TypeError, match=r"^threads: expected an integer, got bool \(True\)"):
        robot.k(np.zeros((2, 7)), threads=True)
    with pytest.raises(ValueError, match=r"locked: joint 8 does not exist \(the robot has 7 joints\)"):
        robot.selfmotion(locked=[7])
    with pytest.raises(ValueError, match=r"locked: joint indices are 0-based and ≥ 0, got -1"):
        robot.selfmotion(locked=[-1])
    with pytest.raises(ValueError, match=r"rho: must be a number in \[0, 1e6\], got -1"):
        robot.selfmotion(rho=-1.0)
    with pytest.raises(ValueError, match=r"^starts: must be between 1 and 65536, got 0"):
        ftarm.optimize(robot, starts=0)
    with pytest.raises(ValueError, match=r"^orientations: must be between 1 and 1024"):
        ftarm.workspace(robot, orientations=0)
    with pytest.raises(ValueError, match=r"^mode: must be 'global', 'local' or 'both', got 'all'"):
        ftarm.workspace(robot, mode="all")
    with pytest.raises(ValueError, match=r"^axis: must be 'x', 'y' or 'z'"):
        ftarm.trajectory(robot, axis="w")
    with pytest.raises(ValueError, match=r"^from_: must be ≤ to"):
        ftarm.trajectory(robot, from_=1.0, to=0.0)
    with pytest.raises(ValueError, match=r"^a_values: every a must lie in \(0, 100\] m"):
        ftarm.design_search(part="sigma", a_values=[0.0])
    with pytest.raises(ValueError, match=r"^design: must have shape \(7,\)"):
        ftarm.workspace(robot, design=np.zeros(6))
    with pytest.raises(ValueError, match=r"^resolution: must be between 2 and 256"):
        ftarm.workspace_slice(robot, resolution=1)


@pytest.mark.parametrize("where", ["gil", "worker"])
def test_a_panic_is_an_exception_not_an_abort(where):
    with pytest.raises(ftarm.PanicException, match="deliberate panic"):
        ftarm._ftarm._panic_for_tests(where)
    # The interpreter and the module still work.
    assert ftarm.Robot.preset("optimized").k(np.zeros((2, 7))).shape == (2,)

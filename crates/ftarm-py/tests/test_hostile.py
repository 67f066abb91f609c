"""Hostile input (issue 25): only real numbers are angles (TypeError naming the argument and
the dtype), counts are non-negative integers (ValueError naming the keyword; bools and
non-integers are a TypeError), and a from_json / from_urdf argument that is neither the text
nor an existing file says so."""

import datetime

import numpy as np
import pytest

import ftarm

ROBOT = ftarm.Robot.preset("optimized")
Q7 = np.zeros(7)

# Every entry point that takes one configuration or an (N, n) array of them, as
# (label, argument name in messages, call with that argument).
ANGLE_TAKERS = [
    ("k", "q", lambda q: ROBOT.k(q)),
    ("k_above", "q", lambda q: ROBOT.k_above(q, 0.2)),
    ("measure_batch", "q", lambda q: ROBOT.measure_batch(q)),  # the dtype is checked before the shape
    ("measure", "q", lambda q: ROBOT.measure(q)),
    ("gradients", "q", lambda q: ROBOT.gradients(q)),
    ("jacobian", "q", lambda q: ROBOT.jacobian(q)),
    ("selfmotion", "q", lambda q: ROBOT.selfmotion(q, max_steps=1)),
    ("workspace", "design", lambda q: ftarm.workspace(ROBOT, design=q, positions=1, orientations=1)),
    ("trajectory", "design", lambda q: ftarm.trajectory(ROBOT, design=q, from_=0.0, to=0.0)),
    ("workspace_slice", "design", lambda q: ftarm.workspace_slice(ROBOT, design=q, resolution=2, orientations=1)),
    ("fkine", "q", lambda q: ROBOT.fkine(q)),
    ("measures", "q", lambda q: ROBOT.measures(q)),
    ("manifold", "q", lambda q: ROBOT.manifold(q, max_points=10)),
    ("volume", "design", lambda q: ftarm.volume(ROBOT, design=q, resolution=2, orientations=1)),
]

NOT_REAL = [
    ("numeric strings", np.array(["0"] * 7), "<U1"),
    ("bytes", np.array([b"0"] * 7), "|S1"),
    ("complex", np.zeros(7, dtype=complex), "complex128"),
    ("bool", np.zeros(7, dtype=bool), "bool"),
    ("datetime64", np.array(["2026-01-01"] * 7, dtype="datetime64[D]"), "datetime64[D]"),
    ("timedelta64", np.zeros(7, dtype="timedelta64[s]"), "timedelta64[s]"),
    ("object", np.zeros(7, dtype=object), "object"),
    ("structured", np.zeros(7, dtype=[("x", float)]), "[('x', '<f8')]"),
]


@pytest.mark.parametrize("label,what,call", ANGLE_TAKERS, ids=[t[0] for t in ANGLE_TAKERS])
@pytest.mark.parametrize("kind,q,dtype", NOT_REAL, ids=[n[0] for n in NOT_REAL])
def test_non_real_dtypes_are_a_type_error_naming_argument_and_dtype(label, what, call, kind, q, dtype):
    message = f"{what}: expected real numbers (int or float) as joint angles (rad), got dtype {dtype}"
    with pytest.raises(TypeError) as e:
        call(q)
    assert message in str(e.value)


@pytest.mark.parametrize("label,what,call", ANGLE_TAKERS, ids=[t[0] for t in ANGLE_TAKERS])
def test_lists_of_text_bools_and_dates_are_refused(label, what, call):
    with pytest.raises(TypeError, match=rf"^{what}: expected real numbers \(int or float\) as joint angles \(rad\), got dtype <U"):
        call(["0.5"] * 7)
    # numpy would read [True, 0, …] as the integers [1, 0, …]: the bool is refused by position.
    with pytest.raises(TypeError, match=rf"^{what}\[3\]: expected a real number \(int or float\), got bool \(True\)"):
        call([0, 0, 0, True, 0, 0, 0])
    with pytest.raises(TypeError, match=rf"^{what}\[0\]: expected a real number \(int or float\), got bool_? \(np.True_\)|^{what}\[0\]: expected a real number \(int or float\), got bool_? \(True\)"):
        call([np.True_, 0.0, 0, 0, 0, 0, 0])
    with pytest.raises(TypeError, match=rf"^{what}: expected real numbers \(int or float\) as joint angles \(rad\), got dtype object"):
        call([datetime.datetime(2026, 1, 1)] * 7)
    with pytest.raises(TypeError, match=rf"^{what}: expected real numbers \(int or float\) as joint angles \(rad\), got dtype <U"):
        call("0,0,0,0,0,0,0")


def test_bools_inside_a_batch_list_are_located():
    with pytest.raises(TypeError, match=r"^q\[1, 2\]: expected a real number \(int or float\), got bool \(False\)"):
        ROBOT.k([[0.0] * 7, [0, 0, False, 0, 0, 0, 0]])
    with pytest.raises(TypeError, match=r"^q\[1\]: expected real numbers \(int or float\), got an array of dtype bool"):
        ROBOT.k([np.zeros(7), np.zeros(7, dtype=bool)])


def test_masked_arrays_are_used_only_when_nothing_is_masked():
    q = np.random.default_rng(4).uniform(-3, 3, (5, 7))
    plain = ROBOT.k(q)
    assert np.array_equal(ROBOT.k(np.ma.masked_array(q, mask=False)), plain)
    assert ROBOT.measure(np.ma.masked_array(q[0])).k == ROBOT.measure(q[0]).k
    mask = np.zeros_like(q, dtype=bool)
    mask[2, 3] = True
    with pytest.raises(TypeError, match=r"^q: a masked array with 1 masked entry \(ftarm does not skip entries\): pass q.filled\(value\), or drop the masked rows first"):
        ROBOT.k(np.ma.masked_array(q, mask=mask))
    mask[4, 0] = True
    with pytest.raises(TypeError, match=r"^q: a masked array with 2 masked entries"):
        ROBOT.measure_batch(np.ma.masked_array(q, mask=mask))
    with pytest.raises(TypeError, match=r"^design: a masked array with 7 masked entries"):
        ftarm.workspace(ROBOT, design=np.ma.masked_all(7))


def test_integer_and_other_real_dtypes_are_accepted_and_converted():
    q = np.array([[0, 1, 2, -1, 0, 1, 2]])
    ref = ROBOT.k(q.astype(float))
    for dtype in [np.int8, np.int64, np.uint8, np.float16, np.float32]:
        assert np.array_equal(ROBOT.k(q.astype(dtype)), ROBOT.k(q.astype(dtype).astype(float)))
    assert np.array_equal(ROBOT.k(q.tolist()), ref)
    assert ROBOT.measure(tuple(q[0].tolist())).k == ROBOT.measure(q[0].astype(float)).k


def test_dh_columns_and_other_number_arrays_refuse_non_real_dtypes():
    with pytest.raises(TypeError, match=r"^alpha: expected real numbers \(int or float\), got dtype <U1"):
        ftarm.Robot.from_dh(["0"] * 3, np.ones(3), np.zeros(3))
    with pytest.raises(TypeError, match=r"^d: expected real numbers \(int or float\), got dtype complex128"):
        ftarm.Robot.from_dh(np.zeros(3), np.ones(3), np.zeros(3, dtype=complex))
    with pytest.raises(TypeError, match=r"^tool\[0\]: expected a real number \(int or float\), got bool \(True\)"):
        ftarm.Robot.from_dh(np.zeros(3), np.ones(3), np.zeros(3), tool=[True, 0, 0])
    with pytest.raises(TypeError, match=r"^home: expected real numbers \(int or float\), got dtype bool"):
        ftarm.Robot.from_dh(np.zeros(3), np.ones(3), np.zeros(3), home=np.zeros(3, dtype=bool))
    with pytest.raises(TypeError, match=r"^limits\[1\]\[0\]: expected a real number \(int or float\), got bool \(True\)"):
        ftarm.Robot.from_dh(np.zeros(3), np.ones(3), np.zeros(3), limits=[None, (True, 2.0), None])
    with pytest.raises(TypeError, match=r"^a_values: expected real numbers \(int or float\), got dtype object"):
        ftarm.design_search(part="sigma", configs=10, a_values=np.array([1.0, None]))


COUNTS = [
    ("threads", lambda v: ROBOT.k(Q7, threads=v)),
    ("threads", lambda v: ROBOT.k_above(Q7, 0.2, threads=v)),
    ("threads", lambda v: ROBOT.measure_batch([Q7], threads=v)),
    ("max_steps", lambda v: ROBOT.selfmotion(max_steps=v)),
    ("starts", lambda v: ftarm.optimize(ROBOT, starts=v)),
    ("max_steps", lambda v: ftarm.optimize(ROBOT, max_steps=v)),
    ("refine", lambda v: ftarm.optimize(ROBOT, refine=v)),
    ("seed", lambda v: ftarm.optimize(ROBOT, seed=v)),
    ("threads", lambda v: ftarm.optimize(ROBOT, threads=v)),
    ("positions", lambda v: ftarm.workspace(ROBOT, positions=v)),
    ("orientations", lambda v: ftarm.workspace(ROBOT, orientations=v)),
    ("position_starts", lambda v: ftarm.workspace(ROBOT, position_starts=v)),
    ("confirmations", lambda v: ftarm.workspace(ROBOT, confirmations=v)),
    ("ik_starts", lambda v: ftarm.workspace(ROBOT, ik_starts=v)),
    ("seed", lambda v: ftarm.workspace(ROBOT, seed=v)),
    ("threads", lambda v: ftarm.workspace(ROBOT, threads=v)),
    ("configs", lambda v: ftarm.design_search(configs=v)),
    ("starts", lambda v: ftarm.design_search(starts=v)),
    ("refine", lambda v: ftarm.design_search(refine=v)),
    ("max_steps", lambda v: ftarm.design_search(max_steps=v)),
    ("seed", lambda v: ftarm.design_search(seed=v)),
    ("threads", lambda v: ftarm.design_search(threads=v)),
    ("starts", lambda v: ftarm.trajectory(ROBOT, starts=v)),
    ("seed", lambda v: ftarm.trajectory(ROBOT, seed=v)),
    ("threads", lambda v: ftarm.trajectory(ROBOT, threads=v)),
    ("resolution", lambda v: ftarm.workspace_slice(ROBOT, resolution=v)),
    ("orientations", lambda v: ftarm.workspace_slice(ROBOT, orientations=v)),
    ("ik_starts", lambda v: ftarm.workspace_slice(ROBOT, ik_starts=v)),
    ("seed", lambda v: ftarm.workspace_slice(ROBOT, seed=v)),
    ("threads", lambda v: ftarm.workspace_slice(ROBOT, threads=v)),
    ("threads", lambda v: ROBOT.measures([Q7], threads=v)),
    ("threads", lambda v: ROBOT.jacobian([Q7], threads=v)),
    ("threads", lambda v: ROBOT.fkine([Q7], threads=v)),
    ("threads", lambda v: ftarm.k_of_jacobian(np.zeros((6, 7)), threads=v)),
    ("threads", lambda v: ftarm.measures_of_jacobian(np.zeros((6, 7)), threads=v)),
    ("configs", lambda v: ftarm.compare(["pa10"], configs=v)),
    ("starts", lambda v: ftarm.compare(["pa10"], starts=v)),
    ("seed", lambda v: ftarm.compare(["pa10"], seed=v)),
    ("threads", lambda v: ftarm.compare(["pa10"], threads=v)),
    ("resolution", lambda v: ftarm.volume(ROBOT, resolution=v)),
    ("orientations", lambda v: ftarm.volume(ROBOT, orientations=v)),
    ("ik_starts", lambda v: ftarm.volume(ROBOT, ik_starts=v)),
    ("seed", lambda v: ftarm.volume(ROBOT, seed=v)),
    ("threads", lambda v: ftarm.volume(ROBOT, threads=v)),
    ("starts", lambda v: ROBOT.manifold(starts=v)),
    ("max_points", lambda v: ROBOT.manifold(max_points=v)),
    ("max_components", lambda v: ROBOT.manifold(max_components=v)),
    ("seed", lambda v: ROBOT.manifold(seed=v)),
    ("threads", lambda v: ROBOT.manifold(threads=v)),
]
COUNT_IDS = [f"{i}-{name}" for i, (name, _) in enumerate(COUNTS)]


def negative_message(name, value):
    if name == "threads":
        return f"threads: must be between 1 and 1024 (or None for every core), got {value}"
    if name == "seed":
        return f"seed: must be from 0 to 2^64 − 1, got {value}"
    return f"{name}: must be ≥ 0, got {value}"


@pytest.mark.parametrize("name,call", COUNTS, ids=COUNT_IDS)
def test_negative_counts_are_a_value_error_naming_the_keyword(name, call):
    for value in [-1, -(2**70)]:
        with pytest.raises(ValueError) as e:
            call(value)
        assert str(e.value) == negative_message(name, value)


@pytest.mark.parametrize("name,call", COUNTS, ids=COUNT_IDS)
def test_bools_and_non_integers_are_not_counts(name, call):
    for value, shown in [(True, "bool (True)"), (np.False_, "bool"), (2.0, "float (2.0)"),
                         ("3", "str ('3')"), (None, "NoneType (None)")]:
        if value is None and name == "threads":
            continue  # threads=None is every core
        with pytest.raises(TypeError) as e:
            call(value)
        assert str(e.value).startswith(f"{name}: expected an integer, got {shown}")


@pytest.mark.parametrize("name,call", COUNTS, ids=COUNT_IDS)
def test_counts_too_large_for_the_machine_are_a_value_error(name, call):
    big = 2**64
    with pytest.raises(ValueError) as e:
        call(big)
    if name in ("threads", "seed"):
        assert str(e.value) == negative_message(name, big)
    else:
        assert str(e.value) == f"{name}: {big} is too large"


def test_numpy_integers_are_counts():
    assert ROBOT.k(np.zeros((3, 7)), threads=np.int64(2)).shape == (3,)
    r = ftarm.optimize(ROBOT, starts=np.uint8(2), refine=np.int32(1), max_steps=np.int16(20), seed=np.uint64(2**63))
    assert r["starts"]["index"].shape == (2,)
    assert ROBOT.selfmotion(max_steps=np.int64(3))["steps"] <= 3


def test_locked_joints_are_integers():
    with pytest.raises(TypeError, match=r"^locked\[1\]: expected an integer, got bool \(True\)"):
        ROBOT.selfmotion(locked=[0, True])
    with pytest.raises(TypeError, match=r"^locked\[0\]: expected an integer, got float \(1.0\)"):
        ROBOT.selfmotion(locked=[1.0])
    with pytest.raises(TypeError, match=r"^locked: expected a sequence of joint indices, got str \('12'\)"):
        ROBOT.selfmotion(locked="12")
    with pytest.raises(TypeError, match=r"^locked: expected a sequence of joint indices, got int \(3\)"):
        ROBOT.selfmotion(locked=3)
    with pytest.raises(ValueError, match=r"^locked: joint indices are 0-based and ≥ 0, got -5"):
        ROBOT.selfmotion(locked=(2, -5))
    with pytest.raises(ValueError, match=rf"^locked\[0\]: {2**64} is too large"):
        ROBOT.selfmotion(locked=[2**64])
    r = ROBOT.selfmotion(locked=np.array([0, 6]), max_steps=5)
    assert r["q"][0] == ROBOT.home[0] and r["q"][6] == ROBOT.home[6]


def test_from_json_text_that_is_neither_json_nor_a_file(tmp_path, monkeypatch):
    neither = "is neither robot JSON text (which starts with '{') nor the path of a file that exists"
    for text in ["not json", "", "   ", "[1, 2]", "robots/missing.json"]:
        with pytest.raises(ValueError) as e:
            ftarm.Robot.from_json(text)
        assert str(e.value) == f'path_or_text: "{text}" {neither}'
    with pytest.raises(ValueError, match=r'^path_or_text: "x{60}"… is neither'):
        ftarm.Robot.from_json("x" * 1000)
    # An os.PathLike is a path for sure: missing, it is a FileNotFoundError naming it.
    with pytest.raises(FileNotFoundError) as e:
        ftarm.Robot.from_json(tmp_path / "missing.json")
    assert e.value.filename.endswith("missing.json")
    # A file that exists is read, and its parse error names it, given as str or Path.
    bad = tmp_path / "bad.json"
    bad.write_text("not json either")
    for arg in [bad, str(bad)]:
        with pytest.raises(ValueError, match=r"bad\.json: .*invalid robot JSON"):
            ftarm.Robot.from_json(arg)
    good = tmp_path / "good.json"
    good.write_text(ROBOT.to_json())
    monkeypatch.chdir(tmp_path)
    assert ftarm.Robot.from_json("good.json").k(ROBOT.home) == ROBOT.k(ROBOT.home)


def test_from_urdf_text_that_is_neither_urdf_nor_a_file(tmp_path):
    with pytest.raises(ValueError, match=r"""^path_or_text: "not urdf" is neither URDF text \(which starts with '<'\) nor the path of a file that exists"""):
        ftarm.Robot.from_urdf("not urdf")
    with pytest.raises(FileNotFoundError):
        ftarm.Robot.from_urdf(tmp_path / "missing.urdf")


def test_selfmotion_refuses_a_start_outside_the_joint_limits():
    panda = ftarm.Robot.preset("panda")
    q = np.radians([170.0, 0, 0, -90, 0, 90, 45])
    with pytest.raises(ValueError, match=r"^q: joint 1 at 170° is outside its limits \[-166\.0031°, 166\.0031°\] \(allow_outside_limits=True"):
        panda.selfmotion(q, max_steps=1)
    out = panda.selfmotion(q, max_steps=1, allow_outside_limits=True)
    assert out["q"].shape == (7,)
    # 400° is 40° by a turn, inside the ±166° limit: accepted and moved.
    turned = panda.selfmotion(np.radians([400.0, 0, 0, -90, 0, 90, 45]), max_steps=0)
    assert turned["q"][0] == pytest.approx(np.radians(40.0), abs=1e-12)


def test_rho_is_bounded():
    with pytest.raises(ValueError, match=r"^rho: must be a number in \[0, 1e6\], got 1e308"):
        ROBOT.selfmotion(rho=1e308)

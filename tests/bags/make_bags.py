"""Writes the ROS 2 bags (MCAP) that ftarm's bag tests read, with a real ROS 2 bag writer
(`rosbags`, pure Python: `python3 -m venv V && V/bin/pip install rosbags numpy`), and beside
each bag `expected.json`: what the bag holds, written by Python's `repr` of the same float64
values (so a reader can compare bit for bit).

    V/bin/python tests/bags/make_bags.py OUT_DIR

The bags:
- `panda_run`: a Panda's seven arm joints and two finger joints in one message at 100 Hz,
  50 messages, header stamps set, uncompressed (ROS 2's default).
- `panda_run_zstd`: the same messages in zstd-compressed chunks (`--storage-preset-profile`
  style compression).
- `split_rates`: the arm joints at 100 Hz and the fingers in their own messages at 25 Hz on
  the same topic (zero-order hold), plus a second topic of other joint states.
- `zero_stamps`: header stamps left zero (the log times are the times).
"""

import json
import math
import shutil
import sys
from pathlib import Path

import numpy as np
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.rosbag2.writer import CompressionFormat, CompressionMode
from rosbags.typesys import Stores, get_typestore

TS = get_typestore(Stores.ROS2_JAZZY)
JOINT_STATE = TS.types["sensor_msgs/msg/JointState"]
HEADER = TS.types["std_msgs/msg/Header"]
TIME = TS.types["builtin_interfaces/msg/Time"]
ARM = [f"panda_joint{i}" for i in range(1, 8)]
FINGERS = ["panda_finger_joint1", "panda_finger_joint2"]
START_NS = 1_700_000_000_123_456_789


def arm_position(k):
    """Joint i at sample k (rad), inside the Panda's limits: 0.3 sin(0.1 k + i) + offset."""
    offsets = [0.0, 0.2, 0.0, -1.5, 0.0, 1.6, 0.7]
    return [0.3 * math.sin(0.1 * k + i) + offsets[i] for i in range(7)]


def message(stamp_ns, names, positions):
    return JOINT_STATE(
        header=HEADER(stamp=TIME(sec=stamp_ns // 10**9, nanosec=stamp_ns % 10**9), frame_id="base"),
        name=names,
        position=np.array(positions, dtype=np.float64),
        velocity=np.zeros(0),
        effort=np.zeros(0),
    )


def write(out, name, messages, compress=False):
    """messages: (topic, log_ns, JointState); returns the bag folder."""
    path = out / name
    if path.exists():
        shutil.rmtree(path)
    w = Writer(path, version=9, storage_plugin=StoragePlugin.MCAP)
    if compress:
        w.set_compression(CompressionMode.STORAGE, CompressionFormat.ZSTD)
    w.open()
    conns = {}
    for topic, log_ns, msg in messages:
        if topic not in conns:
            conns[topic] = w.add_connection(topic, JOINT_STATE.__msgtype__, typestore=TS)
        w.write(conns[topic], log_ns, TS.serialize_cdr(msg, JOINT_STATE.__msgtype__))
    w.close()
    return path


def expect(path, samples):
    """samples: (t_ns, {name: position}) in order."""
    doc = {
        "samples": [
            {"t_ns": t, "position": {n: repr(p) for n, p in pos.items()}} for t, pos in samples
        ]
    }
    (path / "expected.json").write_text(json.dumps(doc, indent=1) + "\n")


def main(out):
    out.mkdir(parents=True, exist_ok=True)
    period = 10_000_000
    run = []
    samples = []
    for k in range(50):
        t = START_NS + k * period
        arm = arm_position(k)
        fingers = [0.04, 0.04]
        run.append(("/joint_states", t, message(t, ARM + FINGERS, arm + fingers)))
        samples.append((t, dict(zip(ARM + FINGERS, arm + fingers))))
    expect(write(out, "panda_run", run), samples)
    expect(write(out, "panda_run_zstd", run, compress=True), samples)

    split = []
    samples = []
    held = {}
    for k in range(40):
        t = START_NS + k * period
        arm = arm_position(k)
        split.append(("/joint_states", t, message(t, ARM, arm)))
        held.update(zip(ARM, arm))
        samples.append((t, dict(held)))
        split.append(("/other/joint_states", t, message(t, ["wheel"], [0.5 * k])))
        if k % 4 == 2:
            f = 0.01 * k
            split.append(("/joint_states", t + 1, message(t + 1, FINGERS, [f, f])))
            held.update(zip(FINGERS, [f, f]))
            samples.append((t + 1, dict(held)))
    expect(write(out, "split_rates", split), samples)

    zero = []
    samples = []
    for k in range(20):
        t = START_NS + k * period
        arm = arm_position(k)
        zero.append(("/joint_states", t, message(0, ARM, arm)))
        samples.append((t, dict(zip(ARM, arm))))
    expect(write(out, "zero_stamps", zero), samples)


if __name__ == "__main__":
    main(Path(sys.argv[1]))

#!/usr/bin/env python3
"""Writes ftarm's URDF test files from the commercial presets' published DH tables
(assets/robots/*.json), each in the style real files of that arm use (see
../shared/notes/commercial-arms.md §10): joint axes other than z (negative included), link
frames turned about the joint axes, rpy rounded to 4 decimals, fixed joints before the first and
after the last joint, side branches, unknown elements, '/' in names, continuous joints with no
limits. No third-party file is copied: every number comes from the preset JSON and this script.

The files are committed; rerun `python3 make_test_urdfs.py` in this folder after changing a
preset. Pure Python (no numpy)."""

import json
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
ASSETS = os.path.join(HERE, "..", "..", "..", "..", "..", "assets", "robots")


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def inv(t):
    r = [[t[j][i] for j in range(3)] for i in range(3)]
    p = [-sum(r[i][k] * t[k][3] for k in range(3)) for i in range(3)]
    return [r[0] + [p[0]], r[1] + [p[1]], r[2] + [p[2]], [0, 0, 0, 1]]


def rot(axis, angle):
    x, y, z = axis
    c, s, v = math.cos(angle), math.sin(angle), 1 - math.cos(angle)
    return [
        [c + x * x * v, x * y * v - z * s, x * z * v + y * s, 0],
        [y * x * v + z * s, c + y * y * v, y * z * v - x * s, 0],
        [z * x * v - y * s, z * y * v + x * s, c + z * z * v, 0],
        [0, 0, 0, 1],
    ]


def trans(x, y, z):
    return [[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]]


def rpy_of(t):
    pitch = math.atan2(-t[2][0], math.hypot(t[0][0], t[1][0]))
    if math.hypot(t[0][0], t[1][0]) < 1e-12:
        return 0.0, pitch, math.atan2(-t[0][1], t[1][1])
    return math.atan2(t[2][1], t[2][2]), pitch, math.atan2(t[1][0], t[0][0])


def rpy_matrix(r, p, y):
    return matmul(rot((0, 0, 1), y), matmul(rot((0, 1, 0), p), rot((1, 0, 0), r)))


def num(x, digits=None):
    if digits is not None:
        x = round(x, digits)
    if abs(x) < 1e-15:
        x = 0.0
    return repr(float(x))


def origin(t, digits=None):
    r, p, y = rpy_of(t)
    xyz = " ".join(num(t[i][3], digits) for i in range(3))
    return f'<origin xyz="{xyz}" rpy="{num(r, digits)} {num(p, digits)} {num(y, digits)}"/>'


# A rotation S with S·z = a for each axis style a: the URDF joint frame J·S⁻¹ has J·z along a.
STYLE = {
    (0, 0, 1): [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
    (0, 1, 0): rot((1, 0, 0), -math.pi / 2),
    (0, -1, 0): rot((1, 0, 0), math.pi / 2),
    (1, 0, 0): rot((0, 1, 0), math.pi / 2),
    (0, 0, -1): rot((1, 0, 0), math.pi),
}


def dh_joint_frames(spec):
    """Each joint's frame at q = 0 (z along its axis), frame 0 and the tool frame, in the world."""
    base = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    b = spec.get("base")
    if b:
        r, p, y = (math.radians(v) for v in b.get("rpy_deg", [0, 0, 0]))
        base = matmul(trans(*b.get("position", [0, 0, 0])), rpy_matrix(r, p, y))
    f = base
    frames = []
    for j in spec["joints"]:
        al, a, d = math.radians(j["alpha_deg"]), j["a"], j["d"]
        off = math.radians(j.get("theta_offset_deg", 0.0))
        if spec.get("convention", "standard") == "standard":
            jf = matmul(f, rot((0, 0, 1), off))
            frames.append(jf)
            f = matmul(jf, matmul(trans(0, 0, d), matmul(trans(a, 0, 0), rot((1, 0, 0), al))))
        else:
            jf = matmul(f, matmul(rot((1, 0, 0), al), matmul(trans(a, 0, 0), rot((0, 0, 1), off))))
            frames.append(jf)
            f = matmul(jf, trans(0, 0, d))
    tool = spec.get("tool", {}).get("position", [0, 0, 0])
    return frames, matmul(f, trans(*tool))


def limit(j, style):
    lim = j.get("limits_deg")
    if lim is None:
        return "continuous", '<limit effort="39" velocity="1.39"/>' if style.get("effort_only") else ""
    lo, hi = (math.radians(v) for v in lim)
    return "revolute", f'<limit lower="{num(lo)}" upper="{num(hi)}" effort="87" velocity="2.175"/>'


def arm(spec, prefix, style, rng):
    """Links and joints of one arm; returns (xml lines, base link, tip link)."""
    frames, tip = dh_joint_frames(spec)
    n = len(frames)
    axes = style.get("axes", [(0, 0, 1)] * n)
    digits = style.get("digits")
    link = lambda i: f"{prefix}link{i}" if style.get("names") != "sawyer" else f"{prefix}l{i}"
    lines = []
    base_link = f"{prefix}link0"
    lines.append(f'  <link name="{base_link}"><visual><geometry><cylinder radius="0.06" length="0.1"/></geometry></visual></link>')
    # URDF joint frames: z-axis frame · S⁻¹ (so the file's axis a maps to the joint axis), turned
    # about the axis by an arbitrary angle β (the next origin absorbs it).
    prev = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    prev_link = base_link
    for i in range(n):
        a = axes[i]
        beta = rng.uniform(-math.pi, math.pi) if style.get("turn") else 0.0
        jf = matmul(matmul(frames[i], rot((0, 0, 1), beta)), inv(STYLE[a]))
        kind, lim = limit(spec["joints"][i], style)
        child = f"{prefix}link{i + 1}"
        name = f"{prefix}joint{i + 1}"
        extra = ' <dynamics damping="0.5"/><safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="2"/>' if style.get("unknown") else ""
        rel = matmul(inv(prev), jf)
        lines.append(f'  <joint name="{name}" type="{kind}"><parent link="{prev_link}"/><child link="{child}"/>{origin(rel, digits)}<axis xyz="{a[0]} {a[1]} {a[2]}"/>{lim}{extra}</joint>')
        lines.append(f'  <link name="{child}"><visual><geometry><mesh filename="package://{prefix.strip("/_") or "arm"}/meshes/link{i + 1}.dae"/></geometry></visual></link>')
        prev, prev_link = jf, child
    # The tip: a fixed flange (and more fixed frames after it when asked).
    t = tip
    flange = f"{prefix}flange"
    lines.append(f'  <joint name="{prefix}flange_joint" type="fixed"><parent link="{prev_link}"/><child link="{flange}"/>{origin(matmul(inv(prev), t), digits)}</joint>')
    lines.append(f'  <link name="{flange}"/>')
    return lines, base_link, flange, prev_link


def write(name, lines, robot_name, attrs=""):
    text = "\n".join([f'<?xml version="1.0"?>', f"<!-- ftarm test file written by make_test_urdfs.py from assets/robots ({name}); not a vendor file -->", f'<robot name="{robot_name}"{attrs}>'] + lines + ["</robot>", ""])
    with open(os.path.join(HERE, name), "w") as f:
        f.write(text)


def load(key):
    with open(os.path.join(ASSETS, key + ".json")) as f:
        return json.load(f)


def main():
    rng = random.Random(2015)
    # Franka style: every axis z, plain origins.
    lines, _, _, _ = arm(load("panda"), "panda_", {}, rng)
    write("panda.urdf", lines, "panda")
    # FR3 with a world link before the arm, a hand after the flange with a TCP and two
    # prismatic fingers (outside the chain) and a camera on link 3.
    spec = load("fr3")
    lines, base, flange, _ = arm(spec, "fr3_", {"unknown": True}, rng)
    lines = ['  <link name="world"/>', f'  <joint name="world_joint" type="fixed"><parent link="world"/><child link="{base}"/><origin xyz="0.5 -0.2 0.8" rpy="0 0 1.2"/></joint>'] + lines
    lines += [f'  <joint name="fr3_hand_joint" type="fixed"><parent link="{flange}"/><child link="fr3_hand"/><origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/></joint>', '  <link name="fr3_hand"/>',
              '  <joint name="fr3_hand_tcp_joint" type="fixed"><parent link="fr3_hand"/><child link="fr3_hand_tcp"/><origin xyz="0 0 0.1034" rpy="0 0 0"/></joint>', '  <link name="fr3_hand_tcp"/>']
    for side, y in (("left", 1), ("right", -1)):
        lines += [f'  <joint name="fr3_finger_joint_{side}" type="prismatic"><parent link="fr3_hand"/><child link="fr3_{side}finger"/><origin xyz="0 0 0.0584" rpy="0 0 0"/><axis xyz="0 {y} 0"/><limit lower="0" upper="0.04" effort="100" velocity="0.2"/>' + ('<mimic joint="fr3_finger_joint_left"/>' if side == "right" else "") + "</joint>", f'  <link name="fr3_{side}finger"/>']
    lines += ['  <joint name="fr3_camera_joint" type="fixed"><parent link="fr3_link3"/><child link="fr3_camera"/><origin xyz="0.05 0 0.1" rpy="0 1.5707963267948966 0"/></joint>', '  <link name="fr3_camera"/>']
    write("fr3.urdf", lines, "fr3")
    # lbr_description style: axes z, +y, z, -y, z, +y, z.
    lbr = [(0, 0, 1), (0, 1, 0), (0, 0, 1), (0, -1, 0), (0, 0, 1), (0, 1, 0), (0, 0, 1)]
    lines, _, _, _ = arm(load("iiwa7"), "lbr_", {"axes": lbr}, rng)
    write("iiwa7.urdf", lines, "iiwa7")
    # Drake style: link frames turned about their axes, two fixed children of the flange, a
    # <frame> element and drake: attributes.
    lines, _, flange, _ = arm(load("iiwa14"), "iiwa_", {"turn": True}, rng)
    lines += [f'  <joint name="iiwa_joint_ee_kuka" type="fixed"><parent link="{flange}"/><child link="iiwa_link_ee_kuka"/><origin xyz="0 0 0.045" rpy="0 0 0"/></joint>', '  <link name="iiwa_link_ee_kuka"/>',
              f'  <joint name="iiwa_tool0_joint" type="fixed"><parent link="{flange}"/><child link="iiwa_link_ee"/><origin xyz="0 0 0" rpy="0 -1.5707963267948966 0"/></joint>', '  <link name="iiwa_link_ee"/>',
              '  <frame name="iiwa_frame_ee" link="iiwa_link_ee" xyz="0 0 0" rpy="0 0 0"/>']
    lines = [l.replace("<joint ", '<joint drake:acceleration="8.57" ', 1) if 'type="revolute"' in l else l for l in lines]
    write("iiwa14.urdf", lines, "iiwa14", ' xmlns:drake="http://drake.mit.edu"')
    # Kinova Gen3 style: rpy and xyz rounded to 4 decimals, continuous joints with effort and
    # velocity but no lower/upper, robot version="1.0", axes along x for some joints.
    g3 = [(0, 0, 1), (1, 0, 0), (0, 0, 1), (1, 0, 0), (0, 0, 1), (1, 0, 0), (0, 0, 1)]
    lines, _, _, _ = arm(load("gen3"), "", {"digits": 4, "effort_only": True, "axes": g3, "turn": True}, rng)
    write("gen3.urdf", lines, "GEN3_URDF_V12", ' version="1.0"')
    # Jaco2 style: three two-joint fingers (revolute) off the last link, so the longest chain of
    # revolute joints ends in a finger: the arm needs --tip.
    lines, _, flange, last = arm(load("jaco2_7dof"), "j2s7s300_", {}, rng)
    for k in range(1, 4):
        lines += [f'  <joint name="j2s7s300_joint_finger_{k}" type="revolute"><parent link="{last}"/><child link="j2s7s300_link_finger_{k}"/><origin xyz="0.003 0.03 -0.11" rpy="-1.57 0.43 -1.67"/><axis xyz="0 0 1"/><limit lower="0" upper="1.51" effort="2" velocity="1"/></joint>', f'  <link name="j2s7s300_link_finger_{k}"/>',
                  f'  <joint name="j2s7s300_joint_finger_tip_{k}" type="revolute"><parent link="j2s7s300_link_finger_{k}"/><child link="j2s7s300_link_finger_tip_{k}"/><origin xyz="0.044 -0.003 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="0" upper="2" effort="2" velocity="1"/></joint>', f'  <link name="j2s7s300_link_finger_tip_{k}"/>']
    write("jaco2_7dof.urdf", lines, "j2s7s300")
    # Sawyer style: a revolute head_pan branch off link 1, fixed frames on the way, turned
    # link frames.
    lines, _, flange, _ = arm(load("sawyer"), "right_", {"turn": True}, rng)
    lines += ['  <joint name="head_pan" type="revolute"><parent link="right_link1"/><child link="head"/><origin xyz="0 0 0.2965" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-5.09" upper="0.91" effort="8" velocity="1.8"/></joint>', '  <link name="head"/>',
              '  <joint name="right_arm_itb" type="fixed"><parent link="right_link2"/><child link="right_arm_itb"/><origin xyz="-0.055 0 0.2" rpy="0 -1.5708 0"/></joint>', '  <link name="right_arm_itb"/>']
    write("sawyer.urdf", lines, "sawyer")
    # Baxter style: both arms on a torso (mirrored mounts, yaw ±π/4), so two tips tie.
    spec = load("baxter_left")
    lines = ['  <link name="torso"/>']
    for side, y, yaw in (("left", 0.219645, 0.7854), ("right", -0.219645, -0.7854)):
        mount = matmul(trans(0.024645, y, 0.118588), rot((0, 0, 1), yaw))
        arm_lines, base, _, _ = arm(spec, f"{side}_", {}, rng)
        arm_lines = [l for l in arm_lines if f'name="{base}"' not in l or "<joint" in l]
        lines += [f'  <joint name="{side}_torso_arm_mount" type="fixed"><parent link="torso"/><child link="{base}"/>{origin(mount)}</joint>', f'  <link name="{base}"/>'] + arm_lines
    write("baxter.urdf", lines, "baxter")
    # xArm style: ros2_control, transmission and gazebo blocks to be ignored.
    lines, _, _, _ = arm(load("xarm7"), "", {"unknown": True}, rng)
    lines += ['  <ros2_control name="UFRobotSystemHardware" type="system"><hardware><plugin>uf_robot_hardware/UFRobotSystemHardware</plugin></hardware><joint name="joint1"><command_interface name="position"/></joint></ros2_control>',
              '  <transmission name="tran1"><type>transmission_interface/SimpleTransmission</type><joint name="joint1"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint></transmission>',
              '  <gazebo reference="link1"><material>Gazebo/White</material></gazebo>']
    write("xarm7.urdf", lines, "xarm7")
    # Barrett style: '/' in every name and axes along -z on the even joints.
    wam = [(0, 0, 1), (0, 0, -1), (0, 0, 1), (0, 0, -1), (0, 0, 1), (0, 0, -1), (0, 0, 1)]
    lines, _, _, _ = arm(load("wam7"), "wam/", {"axes": wam}, rng)
    write("wam7.urdf", lines, "wam7")


if __name__ == "__main__":
    main()

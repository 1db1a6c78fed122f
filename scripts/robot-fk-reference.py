#!/usr/bin/env python3
"""Effector positions of the real robots in tests/robots/real, computed with pinocchio.

tests/robots.rs compares babble's forward kinematics against the file this writes,
tests/robots/real/fk-reference.json, to 1e-9 m. For each robot and effector link listed in
ROBOTS, the joints babble commands by default (every revolute, continuous and prismatic joint
that is no mimic joint, in file order) are set to zero and to a few values drawn within their
limits (seeded, so the file comes out the same each time), and pinocchio gives the effector
link's origin in the root link's frame.

pinocchio's URDF reader is called with mimic=False, so mimic joints are joints of their own
there: this script sets each one's value from its master (multiplier * master + offset, URDF's
defaults 1 and 0, following chains of mimics), read from the URDF's <mimic> elements.
Joints that are neither commanded nor mimic joints (floating, planar) stay at pinocchio's
neutral value, the zero pose babble draws them in.

To regenerate (pinocchio is on PyPI as `pin`):

    pip install pin
    python3 scripts/robot-fk-reference.py

Options: --dir DIR reads the URDF files from DIR and --out FILE writes there (default:
tests/robots/real and DIR/fk-reference.json); BABBLE_FK_REFERENCE=FILE makes the test read
FILE, its URDF files beside it.
"""

import argparse
import json
import math
import os
import random
import xml.etree.ElementTree as ElementTree

import pinocchio as pin

# (URDF file, effector link): the end of an arm, a finger or a foot.
ROBOTS = [
    ("../../../assets/robots/ur5.urdf", "tool0"),
    ("../../../assets/robots/panda.urdf", "panda_hand_tcp"),
    # Behind panda_finger_joint2, which mimics panda_finger_joint1.
    ("../../../assets/robots/panda.urdf", "panda_rightfinger"),
    ("solo12.urdf", "FL_FOOT"),
    ("romeo.urdf", "r_gripper"),
    # Behind RFinger12 and RFinger13, which mimic RHand.
    ("romeo.urdf", "RFinger13Link"),
    ("romeo.urdf", "l_sole"),
    ("simple_humanoid.urdf", "r_wrist"),
    ("simple_humanoid.urdf", "l_ankle"),
    ("double_pendulum.urdf", "link2"),
]

RANDOM_CONFIGURATIONS = 3
MOVABLE = ("revolute", "continuous", "prismatic")


def urdf_joints(path):
    """The URDF's joints in file order: (name, type, (lower, upper) or None, mimic or None)."""
    robot = ElementTree.parse(path).getroot()
    joints = []
    for joint in robot.findall("joint"):
        limit = joint.find("limit")
        limits = None
        if limit is not None:
            lower = float(limit.get("lower", "0"))
            upper = float(limit.get("upper", "0"))
            if lower < upper:
                limits = (lower, upper)
        mimic = joint.find("mimic")
        if mimic is not None:
            mimic = (
                mimic.get("joint"),
                float(mimic.get("multiplier", "1")),
                float(mimic.get("offset", "0")),
            )
        joints.append((joint.get("name"), joint.get("type"), limits, mimic))
    return joints


def draw(rng, kind, limits):
    if kind != "continuous" and limits is not None:
        return rng.uniform(*limits)
    if kind == "prismatic":
        return rng.uniform(-0.1, 0.1)
    return rng.uniform(-math.pi, math.pi)


def values_with_mimics(joints, commanded):
    """Every movable joint's value: the commanded ones, and the mimics from their masters."""
    mimics = {name: mimic for name, kind, _, mimic in joints if kind in MOVABLE and mimic}
    values = dict(commanded)

    def value(name, seen=()):
        if name in values:
            return values[name]
        if name not in mimics or name in seen:
            raise ValueError(f"joint {name} is neither commanded nor a mimic joint")
        master, multiplier, offset = mimics[name]
        values[name] = multiplier * value(master, seen + (name,)) + offset
        return values[name]

    for name in mimics:
        value(name)
    return values


def position(model, data, frame, values):
    q = pin.neutral(model)
    for joint_id in range(1, model.njoints):
        name = model.names[joint_id]
        joint = model.joints[joint_id]
        if name not in values:
            continue
        v = values[name]
        if joint.nq == 1:
            q[joint.idx_q] = v
        elif joint.nq == 2:
            # A continuous joint: (cos, sin) of its angle.
            q[joint.idx_q] = math.cos(v)
            q[joint.idx_q + 1] = math.sin(v)
        else:
            raise ValueError(f"joint {name} has {joint.nq} configuration values")
    pin.framesForwardKinematics(model, data, q)
    return [float(x) for x in data.oMf[frame].translation]


def reference(directory, file, link):
    path = os.path.join(directory, file)
    model = pin.buildModelFromUrdf(path, mimic=False)
    data = model.createData()
    frame = model.getFrameId(link, pin.BODY)
    if frame >= model.nframes:
        raise ValueError(f"{file} has no link {link}")
    joints = urdf_joints(path)
    commanded = [(n, k, lim) for n, k, lim, mimic in joints if k in MOVABLE and mimic is None]
    rng = random.Random(f"{file}:{link}")
    postures = [[0.0] * len(commanded)]
    for _ in range(RANDOM_CONFIGURATIONS):
        postures.append([draw(rng, kind, limits) for _, kind, limits in commanded])
    configurations = []
    for q in postures:
        values = values_with_mimics(joints, zip([n for n, _, _ in commanded], q))
        configurations.append({"q": q, "position_m": position(model, data, frame, values)})
    mimics = [
        {"joint": n, "master": m[0], "multiplier": m[1], "offset": m[2]}
        for n, k, _, m in joints
        if k in MOVABLE and m
    ]
    return {
        "file": file,
        "effector_link": link,
        "joints": [n for n, _, _ in commanded],
        "mimic_joints": mimics,
        "configurations": configurations,
    }


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dir", default=os.path.join(here, "..", "tests", "robots", "real"))
    parser.add_argument("--out")
    parser.add_argument("--robot", action="append", metavar="FILE:LINK",
                        help="robots and links other than the committed ones")
    args = parser.parse_args()
    robots = [tuple(r.split(":", 1)) for r in args.robot] if args.robot else ROBOTS
    out = args.out or os.path.join(args.dir, "fk-reference.json")
    document = {
        "about": "Effector link origins (metres, root link frame) computed with pinocchio "
        f"{pin.__version__} by scripts/robot-fk-reference.py; see that script to regenerate.",
        "robots": [reference(args.dir, file, link) for file, link in robots],
    }
    with open(out, "w", encoding="utf-8") as f:
        json.dump(document, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()

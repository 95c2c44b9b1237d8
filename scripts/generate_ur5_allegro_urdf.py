#!/usr/bin/env python3
"""Writes scenes/robots/ur5_allegro_right.urdf and ur5_allegro_left.urdf: the project's UR5
(scripts/generate_ur5_hand_urdf.py, same links, joints and limits) with a 16-joint Allegro hand
at the flange in place of the simple hand.

Hand kinematics: the public Allegro description (shared/data/allegro, SimLab's
allegro_hand_description v3/v4, right and left): every joint's origin, axis and limits as
there, joint and link names as there (joint_0.0 ... joint_15.0, link_0.0 ... link_15.0 and the
four *_tip frames). Its `base_link` is called `palm` here (the arm owns `base_link`).
tests/core/test_hands_model.cpp checks joint axes and fingertip positions against the real
description over random configurations.

Mount [C]: palm <- tool0 is a turn of +pi/2 about tool0's z and 0.095 m along it, so the
bottom of the Allegro palm (0.095 m below its base frame) sits on the flange and the palm
faces tool0's +y, as the simple hand's palm does.

Limits: the Allegro description's position limits; it gives no velocity or effort, so
[C] 3 rad/s and 0.7 N m (the Allegro v4 data sheet's order of magnitude).

Collision geometry [C], primitives chosen for cost: the palm is the description's box; each
finger's three phalanges are capsules along the link (radius 11 mm, 12 mm for the distal one,
which also covers the 12 mm tip sphere of the description); the thumb base (link_12.0) is the
description's box; the small abduction links (link_0.0, 4.0, 8.0) and link_13.0 have none: the
palm and the next capsule cover them. 13 bodies per hand (the description has 21).

`tcp` is the grasp frame [C]: 0.05 m in front of the palm surface, at the middle of the
palm's height, x along the fingers, z out of the palm (an object grasped with the palm is
centred about here).

Run from the repository root:  python3 scripts/generate_ur5_allegro_urdf.py
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import generate_ur5_hand_urdf as ur5  # noqa: E402

PI = math.pi
DARK = ("dark", "0.2 0.2 0.22 1")
WHITE = ("white", "0.9 0.9 0.9 1")

# Finger joint data of the right hand (shared/data/allegro/allegro_hand_description_right.urdf)
FINGER_LIMITS = [(-0.47, 0.47), (-0.196, 1.61), (-0.174, 1.709), (-0.227, 1.618)]
THUMB_LIMITS = [(0.263, 1.396), (-0.105, 1.163), (-0.189, 1.644), (-0.162, 1.719)]
PHALANGES = [0.054, 0.0384, 0.0267]   # joint 1 -> 2 -> 3 -> tip [m]
THUMB_PHALANGES = [0.0177, 0.0514, 0.0423]  # joint 13 -> 14 -> 15 -> tip [m]


def hand(side):
    """(links, revolute joints, fixed joints) of one Allegro hand; side 'right' or 'left'."""
    m = 1.0 if side == "right" else -1.0  # the left hand is the right one mirrored in y
    links, joints, fixed = [], [], []
    links.append(("palm", [("box", (0.0408, 0.1130, 0.095), (-0.0093, 0, -0.0475), (0, 0, 0), DARK)]))
    bases = [(0, (0, m * 0.0435, -0.001542), (-m * 0.08726646255, 0, 0)),
             (4, (0, 0, 0.0007), (0, 0, 0)),
             (8, (0, -m * 0.0435, -0.001542), (m * 0.08726646255, 0, 0))]
    for first, xyz, rpy in bases:
        names = [f"link_{first + k}.0" for k in range(4)]
        joints.append((f"joint_{first}.0", "palm", names[0], xyz, rpy, (0, 0, 1), *FINGER_LIMITS[0]))
        links.append((names[0], []))
        offsets = [0.0164, PHALANGES[0], PHALANGES[1]]
        for k in range(1, 4):
            joints.append((f"joint_{first + k}.0", names[k - 1], names[k], (0, 0, offsets[k - 1]), (0, 0, 0), (0, 1, 0),
                           *FINGER_LIMITS[k]))
            length = PHALANGES[k - 1]
            radius = 0.012 if k == 3 else 0.011
            links.append((names[k], [("capsule", (radius, length), (0, 0, length / 2), (0, 0, 0), WHITE if k == 3 else DARK)]))
        tip = f"link_{first + 3}.0_tip"
        links.append((tip, []))
        fixed.append((f"joint_{first + 3}.0_tip", names[3], tip, (0, 0, PHALANGES[2]), (0, 0, 0)))
    # thumb
    joints.append(("joint_12.0", "palm", "link_12.0", (-0.0182, m * 0.019333, -0.045987), (0, -1.65806278845, -m * 1.5707963259),
                   (-m, 0, 0), *THUMB_LIMITS[0]))
    links.append(("link_12.0", [("box", (0.0358, 0.034, 0.0455), (-0.0179, m * 0.009, 0.0145), (0, 0, 0), DARK)]))
    joints.append(("joint_13.0", "link_12.0", "link_13.0", (-0.027, m * 0.005, 0.0399), (0, 0, 0), (0, 0, m), *THUMB_LIMITS[1]))
    links.append(("link_13.0", []))
    joints.append(("joint_14.0", "link_13.0", "link_14.0", (0, 0, THUMB_PHALANGES[0]), (0, 0, 0), (0, 1, 0), *THUMB_LIMITS[2]))
    links.append(("link_14.0", [("capsule", (0.011, THUMB_PHALANGES[1]), (0, 0, THUMB_PHALANGES[1] / 2), (0, 0, 0), DARK)]))
    joints.append(("joint_15.0", "link_14.0", "link_15.0", (0, 0, THUMB_PHALANGES[1]), (0, 0, 0), (0, 1, 0), *THUMB_LIMITS[3]))
    links.append(("link_15.0", [("capsule", (0.012, THUMB_PHALANGES[2]), (0, 0, THUMB_PHALANGES[2] / 2), (0, 0, 0), WHITE)]))
    links.append(("link_15.0_tip", []))
    fixed.append(("joint_15.0_tip", "link_15.0", "link_15.0_tip", (0, 0, THUMB_PHALANGES[2]), (0, 0, 0)))
    # the grasp frame: x along the fingers (palm +z), z out of the palm (palm +x, the side the fingers flex to)
    links.append(("tcp", []))
    fixed.append(("palm_tcp", "palm", "tcp", (0.0111 + 0.05, 0, -0.0475), (PI, -PI / 2, 0)))
    return links, joints, fixed


def geometry(shape, dims):
    if shape == "capsule":
        # URDF has no capsule: a cylinder named "sinergia:capsule", which the project's loader reads as one
        return f'<cylinder radius="{dims[0]}" length="{dims[1]}"/>'
    return ur5.geometry(shape, dims)


def write(side):
    arm_links = [(n, s) for n, s in ur5.LINKS if n not in ("palm", "fingers", "tcp")]
    arm_fixed = [f for f in ur5.FIXED if f[2] in ("flange", "tool0")]
    links, joints, fixed = hand(side)
    fixed.insert(0, ("tool0_palm", "tool0", "palm", (0, 0, 0.095), (0, 0, PI / 2)))
    name = f"ur5_allegro_{side}"
    out = ['<?xml version="1.0"?>',
           "<!-- Generated by scripts/generate_ur5_allegro_urdf.py; edit that script, not this file. -->",
           f'<robot name="{name}">']
    for link, shapes in arm_links + links:
        out.append(f'  <link name="{link}">')
        for shape, dims, xyz, rpy, colour in shapes:
            origin = f'<origin xyz="{ur5.fmt(xyz)}" rpy="{ur5.fmt(rpy)}"/>'
            tag = ' name="sinergia:capsule"' if shape == "capsule" else ""
            out.append(f"    <visual{tag}>{origin}<geometry>{geometry(shape, dims)}</geometry>"
                       f'<material name="{colour[0]}"><color rgba="{colour[1]}"/></material></visual>')
            out.append(f"    <collision{tag}>{origin}<geometry>{geometry(shape, dims)}</geometry></collision>")
        out.append("  </link>")
    for jname, parent, child, xyz, rpy, lower, upper in ur5.REVOLUTE:
        out.append(f'  <joint name="{jname}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
                   f'<origin xyz="{ur5.fmt(xyz)}" rpy="{ur5.fmt(rpy)}"/><axis xyz="0 0 1"/>'
                   f'<limit lower="{ur5.fmt([lower])}" upper="{ur5.fmt([upper])}" effort="150" velocity="{ur5.fmt([PI])}"/></joint>')
    for jname, parent, child, xyz, rpy in arm_fixed:
        out.append(f'  <joint name="{jname}" type="fixed"><parent link="{parent}"/><child link="{child}"/>'
                   f'<origin xyz="{ur5.fmt(xyz)}" rpy="{ur5.fmt(rpy)}"/></joint>')
    for jname, parent, child, xyz, rpy, axis, lower, upper in joints:
        out.append(f'  <joint name="{jname}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
                   f'<origin xyz="{ur5.fmt(xyz)}" rpy="{ur5.fmt(rpy)}"/><axis xyz="{ur5.fmt(axis)}"/>'
                   f'<limit lower="{lower}" upper="{upper}" effort="0.7" velocity="3.0"/></joint>')
    for jname, parent, child, xyz, rpy in fixed:
        out.append(f'  <joint name="{jname}" type="fixed"><parent link="{parent}"/><child link="{child}"/>'
                   f'<origin xyz="{ur5.fmt(xyz)}" rpy="{ur5.fmt(rpy)}"/></joint>')
    out.append("</robot>")
    with open(f"scenes/robots/{name}.urdf", "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    for side in ("right", "left"):
        write(side)


if __name__ == "__main__":
    main()

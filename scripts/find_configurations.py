#!/usr/bin/env python3
"""Finds collision-free, human-looking dual-arm configurations for hand poses, with the
project's own IK (sinergia-cli ik): the tool used to write the named configurations of
scenes/dual_arm/scene.yaml. For each hand it keeps the analytic UR5 solutions that are free
of collisions involving that arm, and picks, among those that a short plan connects to `home`, the one whose elbow is
closest to where a relaxed human elbow hangs (beside and below the shoulder).

usage: find_configurations.py CLI SCENE NAME lx,ly,lz rx,ry,rz [yaw_l yaw_r pitch]
Hand frames: approach (z) forward and tilted down by `pitch`, thumb (y) towards the body's
midline; yaws turn the approach about the vertical (rad, positive = to the left).
"""
import json
import math
import subprocess
import sys


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def quat(r):
    w = math.sqrt(max(0.0, 1 + r[0][0] + r[1][1] + r[2][2])) / 2
    if w < 1e-6:
        # 180-degree turn: pick the largest diagonal
        x = math.sqrt(max(0.0, 1 + r[0][0] - r[1][1] - r[2][2])) / 2
        return [0.0, x, (r[0][1] + r[1][0]) / (4 * x), (r[0][2] + r[2][0]) / (4 * x)]
    return [w, (r[2][1] - r[1][2]) / (4 * w), (r[0][2] - r[2][0]) / (4 * w), (r[1][0] - r[0][1]) / (4 * w)]


def hand_rotation(side, yaw, pitch):
    # columns x, y, z of the hand frame in the world: approach +y, thumb to the midline
    if side == "left":
        base = [[0, 1, 0], [0, 0, 1], [1, 0, 0]]
    else:
        base = [[0, -1, 0], [0, 0, 1], [-1, 0, 0]]
    return mul(rot_z(yaw), mul(rot_x(-pitch), base))


def run(cli, *args):
    p = subprocess.run([cli, *args], capture_output=True, text=True)
    return json.loads(p.stdout) if p.stdout.strip() else None


def main():
    cli, scene, name = sys.argv[1:4]
    targets = {"left": [float(v) for v in sys.argv[4].split(",")], "right": [float(v) for v in sys.argv[5].split(",")]}
    yaws = {"left": float(sys.argv[6]) if len(sys.argv) > 6 else 0.0, "right": float(sys.argv[7]) if len(sys.argv) > 7 else 0.0}
    pitch = float(sys.argv[8]) if len(sys.argv) > 8 else 0.5
    info = run(cli, "info", scene, "--json")
    home = info["configurations"].get("home", [0.0] * info["dof"])
    config = list(home)
    chosen = {}
    for side in ("left", "right"):
        pose = targets[side] + quat(hand_rotation(side, yaws[side], pitch))
        result = run(cli, "ik", scene, "--link", f"{side}/tcp", "--pose", ",".join(map(str, pose)),
                     "--config", ",".join(map(str, config)))
        candidates = []
        for s in (result or {}).get("solutions", []):
            own = [p for p in s["collisions"] if any(n.startswith(side + "/") for n in p)]
            other = "right/" if side == "left" else "left/"
            own = [p for p in own if not any(n.startswith(other) for n in p)] if side == "left" else own
            if own:
                continue
            q = s["config"]
            elbow = run(cli, "fk", scene, "--config", ",".join(map(str, q)), "--link", f"{side}/forearm_link")
            # a relaxed human elbow hangs beside and below the shoulder
            e = elbow["pose"]["position"]
            natural = [-0.33 if side == "left" else 0.33, 0.05, 0.30]
            candidates.append((math.dist(e, natural), q))
        # the most natural elbow among those reachable from home within a short plan
        best = None
        for score, q in sorted(candidates):
            plan = run(cli, "plan", scene, "--start", ",".join(map(str, home)), "--goal", ",".join(map(str, q)),
                       "--time-limit", "2", "--seed", "1")
            if plan and plan["status"] == "exact":
                best = (score, q)
                break
        if best is None:
            print(f"{name}: no collision-free solution for the {side} hand", file=sys.stderr)
            return 1
        config = best[1]
        chosen[side] = best[0]
    check = run(cli, "check", scene, "--config", ",".join(map(str, config)), "--distance")
    n = info["dof"] // 2
    print(f"  {name}: {{left: [{', '.join(f'{v:.4f}' for v in config[:n])}], "
          f"right: [{', '.join(f'{v:.4f}' for v in config[n:])}]}}")
    print(f"  # valid={check['valid']} min_distance={check.get('min_distance')} elbow distance from natural={chosen}", file=sys.stderr)
    return 0 if check["valid"] else 1


if __name__ == "__main__":
    sys.exit(main())

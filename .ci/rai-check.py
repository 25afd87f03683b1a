"""Checks subgoal's .g reader and writer against RAI itself (PyPI robotic).

For every scene given, RAI loads the file with Config.addFile and `subgoal import --json`
reads it; the geometry each gives (positions, yaw, sizes, corner radii, the agent's radius,
start and joint limits, the goal region, Hum subgoal positions) must agree within 1e-9 m.
Frames are matched by index: `import --json` names, per model element, the index of the frame
it came from in the order of Config.getFrames().

    python rai-check.py SUBGOAL --scenes a.g b.g --export puzzles/*.toml --refused old.g

--export writes each puzzle with `subgoal export` (the default dialect) and checks the result;
--refused names files that robotic must refuse (the benchmark's dialect). Exits 1 on any
difference, printing each; prints one line per file and the largest difference.
"""

import argparse
import importlib.metadata
import json
import math
import os
import subprocess
import sys
import tempfile

import robotic as ry

TOL = 1e-9


def load_rai(path):
    """The frames RAI reads from `path`, and its joint limits (2 x n), or raises."""
    c = ry.Config()
    c.addFile(path)
    return c, c.getFrames()


def yaw(frame):
    r = frame.getRotationMatrix()
    return math.atan2(r[1][0], r[0][0])


def angle_diff(a, b):
    d = (a - b) % (2 * math.pi)
    return min(d, 2 * math.pi - d)


def footprint(frame):
    """(size x, size y, corner radius) of a frame's shape, as subgoal reads it."""
    s = list(frame.getSize())
    kind = str(frame.getShapeType()).split(".")[-1]
    if kind == "ssBox":
        return s[0], s[1], s[3]
    if kind == "box":
        return s[0], s[1], 0.0
    if kind in ("ssCylinder", "cylinder", "capsule"):
        return 2 * s[1], 2 * s[1], s[1]
    if kind == "sphere":
        return 2 * s[0], 2 * s[0], s[0]
    raise ValueError(f"frame {frame.name}: shape {kind} not read by subgoal")


def compare(subgoal, path):
    """The largest difference between RAI's and subgoal's reading of `path`; prints each
    difference above the tolerance."""
    out = subprocess.run(
        [subgoal, "import", "--json", path], capture_output=True, text=True
    )
    if out.returncode != 0:
        raise RuntimeError(f"subgoal import failed:\n{out.stderr}")
    ours = json.loads(out.stdout)
    p, src = ours["puzzle"], ours["frames"]
    c, frames = load_rai(path)
    worst = 0.0
    problems = []

    def check(what, a, b):
        nonlocal worst
        d = abs(a - b)
        worst = max(worst, d)
        if not d <= TOL:
            problems.append(f"{what}: RAI {a!r}, subgoal {b!r}")

    def check_shape(what, frame, shape):
        pos = frame.getPosition()
        check(f"{what} x", pos[0], shape["center"][0])
        check(f"{what} y", pos[1], shape["center"][1])
        sx, sy, r = footprint(frame)
        check(f"{what} size x", sx, shape["size"][0])
        check(f"{what} size y", sy, shape["size"][1])
        check(f"{what} radius", r, shape["radius"])
        check(f"{what} yaw", 0.0, angle_diff(yaw(frame), shape["angle"]))

    for kind in ("walls", "objects"):
        for i, (idx, el) in enumerate(zip(src[kind], p[kind], strict=True)):
            check_shape(f"{kind}[{i}] '{el['name']}'", frames[idx], el["shape"])
    goal = frames[src["goal"]]
    gx, gy, _ = footprint(goal)
    check("goal x", goal.getPosition()[0], p["goal"]["center"][0])
    check("goal y", goal.getPosition()[1], p["goal"]["center"][1])
    check("goal size x", gx, p["goal"]["size"][0])
    check("goal size y", gy, p["goal"]["size"][1])
    check("goal yaw", 0.0, angle_diff(yaw(goal), p["goal"]["angle"]))
    for i, (idx, h) in enumerate(zip(src["hum"], p["hum_subgoals"], strict=True)):
        pos = frames[idx].getPosition()
        check(f"hum[{i}] x", pos[0], h["position"][0])
        check(f"hum[{i}] y", pos[1], h["position"][1])

    ego = frames[src["agent"]]
    agent = p["agent"]
    check("agent radius", list(ego.getSize())[1], agent["radius"])
    check("agent x", ego.getPosition()[0], agent["start"][0])
    check("agent y", ego.getPosition()[1], agent["start"][1])
    if ours["limits_order"] is not None:
        lim = c.getJointLimits()  # 2 x n: lower bounds, then upper bounds
        lo, hi = list(lim[0]), list(lim[1])
        base = [0.0, 0.0]
        if src["agent_parent"] is not None:
            base = list(frames[src["agent_parent"]].getPosition())[:2]
        if ours["limits_order"] == "rows":
            # subgoal reads the array as RAI does.
            want = [base[0] + lo[0], base[0] + hi[0], base[1] + lo[1], base[1] + hi[1]]
        else:
            # subgoal reads [a b c d] as pairs; RAI as rows lo = (a, b), hi = (c, d).
            want = [base[0] + lo[0], base[0] + lo[1], base[1] + hi[0], base[1] + hi[1]]
        for k, name in enumerate(["x min", "x max", "y min", "y max"]):
            check(f"agent limits {name}", want[k], agent["limits"][k])
    return worst, problems, ours["dialect"], ours["limits_order"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("subgoal")
    ap.add_argument("--scenes", nargs="*", default=[])
    ap.add_argument("--export", nargs="*", default=[])
    ap.add_argument("--refused", nargs="*", default=[])
    args = ap.parse_args()
    failed = 0
    worst_all = 0.0
    checked = 0
    tmp = tempfile.mkdtemp(prefix="subgoal-rai-check-")
    targets = [(s, s) for s in args.scenes]
    for n, t in enumerate(args.export):
        out = os.path.join(tmp, f"{n}-" + os.path.splitext(os.path.basename(t))[0] + ".g")
        subprocess.run([args.subgoal, "export", t, "-o", out], check=True, capture_output=True)
        targets.append((f"{t} (exported)", out))
    for label, path in targets:
        try:
            worst, problems, dialect, order = compare(args.subgoal, path)
        except Exception as e:  # RAI refusing the file, or subgoal failing
            print(f"FAIL {label}: {e}")
            failed += 1
            continue
        checked += 1
        worst_all = max(worst_all, worst)
        status = "ok  " if not problems else "FAIL"
        print(f"{status} {label}: read as {dialect}, limits {order}, largest difference {worst:.3g} m")
        for pr in problems:
            print(f"     {pr}")
        failed += bool(problems)
    for path in args.refused:
        try:
            load_rai(path)
            print(f"FAIL {path}: robotic loaded a file it is expected to refuse")
            failed += 1
        except Exception as e:
            first = str(e).splitlines()[0] if str(e) else type(e).__name__
            print(f"ok   {path}: refused by robotic as expected ({first[:90]})")
    print(
        f"{checked} files compared with robotic {importlib.metadata.version('robotic')}, "
        f"largest difference {worst_all:.3g} m, {failed} failures"
    )
    if checked == 0 or failed:
        sys.exit(1)


if __name__ == "__main__":
    main()

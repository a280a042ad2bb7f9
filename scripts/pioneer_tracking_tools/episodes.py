#!/usr/bin/env python3
"""Seeded avoidable episodes: a moving obstacle crossing the robot's way, run headless.

Usage: episodes.py [--episodes N] [--seed S] [--runner PATH] [--jobs N] [--out DIR] [--no-readme]

Each episode is a scenario file generated from the seed (written to DIR/scenarios/), in one of two
worlds:
  line      open space, a 10 m straight line at u_ref; the obstacle crosses it at an angle of
            30-150 degrees to the line;
  corridor  a straight corridor 2.5 m wide (the paper's halls are at least that wide), the line
            along its middle; the obstacle comes along the corridor in a lane 0.45-0.7 m off its
            middle, oncoming or (slower than the robot) ahead of it.
The obstacle is a person (circle, r 0.2 m) or a Pioneer (box 0.51 x 0.43 m) on a smooth pingpong
path 30 m long (it passes once) whose middle (where it moves at its peak speed) is the crossing
point, reached at a random time around the robot's nominal arrival there (+-4 s). Avoidable by construction: its peak speed
is at most 80 % of u_max (assumption A3), it starts at least 2 m from the robot, and it never
comes at the robot from behind (a crossing obstacle reaches the line ahead of where the robot
would be; in the corridor only oncoming obstacles, or slower ones ahead of the robot).
Collisions are counted separately as "robot at fault" (the robot was driving into the obstacle:
closing speed > 0.05 m/s) and "hit while stopped or retreating". Success: no collision at fault,
and arrived (within 0.25 m of the line's end, where the tracker finishes, when the run ends).

Writes DIR/episodes.csv (one row per episode), DIR/episodes.md (the table) and replaces the
block between `<!-- episodes:begin -->` and `<!-- episodes:end -->` of docs/avoidance.md (not with
--no-readme).
"""
import argparse
import csv
import json
import math
import os
import random
import sys

from .blocks import check_block, publish_table
from .runner import ROOT, DEFAULT_RUNNER, run_parallel, run_runner
from .stats import median

U_MAX = 0.6
# Arrived: as the tracker judges it (TrackerParams finish_behind): stopped at the line's end or just
# past it — the law overshoots a line's abrupt stop by 6-14 cm even with no obstacle at all.
ARRIVED = 0.25

HEADER = """name: {name}
description: "generated episode {name} ({world})"
trajectory: {trajectory}
duration: {duration}
seed: {seed}
robot:
  theta: auto
  a: 0.2
  u_max: {u_max}
  omega_max: 1.0471975511965976
  initial: {{x: 0.0, y: 0.0, psi: {psi0}, u: 0.0, omega: 0.0}}
profile:
  name: lab
controller:
  preset: default
world:
  name: {world}
  obstacles:
"""


def header(name, world, u_ref, duration, seed, trajectory=None, psi0=0.0):
    """The scenario text above the obstacles: lab profile, default controller, the robot at the
    origin; `trajectory` a YAML flow map (default: the 10 m line along x at u_ref)."""
    if trajectory is None:
        trajectory = "{type: line, start: [0.0, 0.0], end: [10.0, 0.0], speed: %s}" % u_ref
    return HEADER.format(name=name, world=world, trajectory=trajectory, u_max=U_MAX,
                         duration=duration, seed=seed, psi0=psi0)


def episode(i, base_seed):
    """(name, world, yaml text, parameters) of episode i."""
    rng = random.Random(base_seed * 100003 + i)
    world = "line" if i % 2 == 0 else "corridor"
    u_ref = rng.choice([0.2, 0.3, 0.4])
    v = rng.uniform(0.1, 0.8 * U_MAX)  # peak speed, A3
    person = rng.random() < 0.5
    xc = rng.uniform(3.0, 7.0)  # crossing point on the line
    arrive = xc / u_ref
    tc = max(2.0, arrive + rng.uniform(-4.0, 4.0))
    # A long pingpong path (30 m): the obstacle passes once and does not come back in the episode.
    L = 30.0
    if world == "line":
        ang = math.radians(rng.uniform(30.0, 150.0)) * rng.choice([1, -1])
        centre = (xc, 0.0)
    else:
        # Along the corridor, in a lane 0.45-0.7 m off its middle (room on the other side for the
        # robot to pass): oncoming (heading -x), or ahead of the robot and slower than it.
        oncoming = rng.random() < 0.7 or v >= u_ref
        ang = math.pi if oncoming else 0.0
        centre = (xc, rng.choice([1, -1]) * rng.uniform(0.45, 0.7))
    d = (math.cos(ang), math.sin(ang))
    a = (centre[0] - 0.5 * L * d[0], centre[1] - 0.5 * L * d[1])
    b = (centre[0] + 0.5 * L * d[0], centre[1] + 0.5 * L * d[1])
    # pingpong: s(t) = L/2 (1 - cos(2 v t / L + phase)); the middle at t = tc
    Lab = math.hypot(b[0] - a[0], b[1] - a[1])
    phase = math.pi / 2.0 - 2.0 * v * tc / Lab
    phase = phase % (2.0 * math.pi)
    # Avoidable: the obstacle starts at least 2 m from the robot's start.
    s0 = 0.5 * Lab * (1.0 - math.cos(phase))
    p0 = (a[0] + s0 * (b[0] - a[0]) / Lab, a[1] + s0 * (b[1] - a[1]) / Lab)
    if math.hypot(p0[0], p0[1]) < 2.0:
        phase = (phase + math.pi) % (2.0 * math.pi)  # the other half of its cycle
    name = "episode_%03d" % i
    text = header(name, world, u_ref, round(10.0 / u_ref + 40.0, 1), base_seed * 1000 + i)
    if world == "corridor":
        text += ("    - {name: wall_south, type: segment, points: [[-2.0, -1.25], [13.0, -1.25]]}\n"
                 "    - {name: wall_north, type: segment, points: [[-2.0, 1.25], [13.0, 1.25]]}\n"
                 "    - {name: wall_west, type: segment, points: [[-2.0, -1.25], [-2.0, 1.25]]}\n")
    shape = ("type: circle, radius: 0.2" if person
             else "type: box, center: [-0.0455, 0.0], size: [0.511, 0.425]")
    text += ("    - {name: mover, %s, path: {type: pingpong, points: [[%.4f, %.4f], [%.4f, %.4f]], "
             "speed: %.4f, phase: %.6f}}\n" % (shape, a[0], a[1], b[0], b[1], v, phase))
    params = {"world": world, "u_ref": u_ref, "speed": round(v, 3),
              "angle_deg": round(math.degrees(ang), 1), "obstacle": "person" if person else "pioneer",
              "crossing_x": round(xc, 2), "crossing_t": round(tc, 1)}
    return name, world, text, params


# --- Open field with random static clutter (the avoidance benchmark, scripts/bench_avoidance.py) ---
# A 15 m reference (straight, or an S-curve y = A sin(2 pi x / 15), A 0.4-0.9 m) at u_ref 0.2-0.4
# m/s through 10-20 boxes and cylinders placed 1.5-13.5 m along it and within 1.5 m of it, no walls.
# Avoidable by construction: every gap between two obstacles (their circumscribed circles) is at
# least 2 CLUTTER_FREE_RADIUS = 1 m wide (the footprint's circumscribed circle about the axle is
# 0.37 m: no narrow gap makes a pocket in the way), and an obstacle is kept only if the open field,
# its obstacles grown by CLUTTER_FREE_RADIUS, still connects the start to the end on a 5 cm grid
# (4-connected); none within 1 m of the start or 0.8 m of the end. As many of the 10-20 drawn as
# fit so (400 tries).
CLUTTER_FREE_RADIUS = 0.50
CLUTTER_LENGTH = 15.0


def _s_curve(amplitude, u_ref, n=2000):
    """Points (x, y) of y = A sin(2 pi x / L), 0 <= x <= L = CLUTTER_LENGTH, and their times at
    constant speed."""
    L = CLUTTER_LENGTH
    xs = [L * k / n for k in range(n + 1)]
    ys = [amplitude * math.sin(2.0 * math.pi * x / L) for x in xs]
    ts = [0.0]
    for k in range(1, n + 1):
        ts.append(ts[-1] + math.hypot(xs[k] - xs[k - 1], ys[k] - ys[k - 1]) / u_ref)
    return xs, ys, ts


def _connected(obstacles, start, end, radius, h=0.05, box=(-1.5, CLUTTER_LENGTH + 1.5, -3.5, 3.5)):
    """True when a disc of `radius` can go from start to end (grid of h) between `obstacles`
    (dicts: circle {c, r} or box {c, size, yaw})."""
    x0, x1, y0, y1 = box
    nx, ny = int((x1 - x0) / h) + 1, int((y1 - y0) / h) + 1
    blocked = bytearray(nx * ny)
    for o in obstacles:
        cx, cy = o["c"]
        if o["kind"] == "circle":
            reach = o["r"] + radius
        else:
            reach = 0.5 * math.hypot(*o["size"]) + radius
        i0, i1 = max(0, int((cx - reach - x0) / h)), min(nx - 1, int((cx + reach - x0) / h) + 1)
        j0, j1 = max(0, int((cy - reach - y0) / h)), min(ny - 1, int((cy + reach - y0) / h) + 1)
        cs, sn = (math.cos(o.get("yaw", 0.0)), math.sin(o.get("yaw", 0.0)))
        for i in range(i0, i1 + 1):
            px = x0 + i * h - cx
            for j in range(j0, j1 + 1):
                py = y0 + j * h - cy
                if o["kind"] == "circle":
                    hit = px * px + py * py <= reach * reach
                else:
                    lx, ly = cs * px + sn * py, -sn * px + cs * py
                    ex = max(abs(lx) - 0.5 * o["size"][0], 0.0)
                    ey = max(abs(ly) - 0.5 * o["size"][1], 0.0)
                    hit = ex * ex + ey * ey <= radius * radius
                if hit:
                    blocked[i * ny + j] = 1
    si, sj = int(round((start[0] - x0) / h)), int(round((start[1] - y0) / h))
    ei, ej = int(round((end[0] - x0) / h)), int(round((end[1] - y0) / h))
    if blocked[si * ny + sj] or blocked[ei * ny + ej]:
        return False
    seen = bytearray(nx * ny)
    seen[si * ny + sj] = 1
    stack = [(si, sj)]
    while stack:
        i, j = stack.pop()
        if (i, j) == (ei, ej):
            return True
        for a, b in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)):
            if 0 <= a < nx and 0 <= b < ny and not seen[a * ny + b] and not blocked[a * ny + b]:
                seen[a * ny + b] = 1
                stack.append((a, b))
    return False


def _reach(o):
    """Radius of the circle round an obstacle (circle, or a box's circumscribed one)."""
    return o["r"] if o["kind"] == "circle" else 0.5 * math.hypot(*o["size"])


def clutter_episode(i, base_seed, out_dir):
    """(name, world, yaml text, parameters, obstacles) of clutter episode i; a curved reference's
    CSV is written to out_dir (the scenario refers to it by its file name)."""
    rng = random.Random(base_seed * 100019 + 7 * i + 3)
    name = "clutter_%03d" % i
    u_ref = rng.choice([0.2, 0.3, 0.4])
    curved = i % 2 == 1
    amplitude = rng.uniform(0.4, 0.9) if curved else 0.0
    xs, ys, ts = _s_curve(amplitude, u_ref, n=3000)
    if curved:
        csv_name = name + ".csv"
        with open(os.path.join(out_dir, csv_name), "w") as f:
            f.write("t,x,y\n")
            for k in range(0, len(xs), 20):  # every 10 cm of x: a natural spline through them
                f.write("%.6f,%.6f,%.6f\n" % (ts[k], xs[k], ys[k]))
        trajectory = "{type: csv, file: %s}" % csv_name
        psi0 = math.atan2(ys[1] - ys[0], xs[1] - xs[0])
    else:
        trajectory = ("{type: line, start: [0.0, 0.0], end: [%s, 0.0], speed: %s}"
                      % (CLUTTER_LENGTH, u_ref))
        psi0 = 0.0
    length = ts[-1] * u_ref
    start, end = (0.0, 0.0), (xs[-1], ys[-1])
    n = rng.randint(10, 20)
    obstacles, tries = [], 0
    while len(obstacles) < n and tries < 400:
        tries += 1
        k = rng.randint(0, len(xs) - 1)
        if not 1.5 <= xs[k] <= CLUTTER_LENGTH - 1.5:
            continue
        k1 = min(k + 1, len(xs) - 1)
        tx, ty = xs[k1] - xs[k - 1], ys[k1] - ys[k - 1]
        tn = math.hypot(tx, ty)
        off = rng.uniform(-1.5, 1.5)
        c = (xs[k] - off * ty / tn, ys[k] + off * tx / tn)
        if rng.random() < 0.5:
            o = {"kind": "circle", "c": c, "r": rng.uniform(0.1, 0.3)}
        else:
            o = {"kind": "box", "c": c, "size": (rng.uniform(0.2, 0.6), rng.uniform(0.2, 0.6)),
                 "yaw": rng.uniform(0.0, math.pi)}
        reach = _reach(o)
        if (math.hypot(c[0] - start[0], c[1] - start[1]) < 1.0 + reach or
                math.hypot(c[0] - end[0], c[1] - end[1]) < 0.8 + reach):
            continue
        # Every gap between two obstacles passable (no pocket of a narrow gap in the way).
        if any(math.hypot(c[0] - p["c"][0], c[1] - p["c"][1]) - reach - _reach(p) <
               2.0 * CLUTTER_FREE_RADIUS for p in obstacles):
            continue
        if _connected(obstacles + [o], start, end, CLUTTER_FREE_RADIUS):
            obstacles.append(o)
    text = header(name, "clutter", u_ref, round(length / u_ref + 40.0, 1), base_seed * 1000 + 500 + i,
                  trajectory, repr(round(psi0, 9)))
    for m, o in enumerate(obstacles):
        if o["kind"] == "circle":
            text += ("    - {name: c%02d, type: circle, center: [%.4f, %.4f], radius: %.4f}\n"
                     % (m, o["c"][0], o["c"][1], o["r"]))
        else:
            text += ("    - {name: b%02d, type: box, center: [%.4f, %.4f], size: [%.4f, %.4f], "
                     "yaw: %.4f}\n" % (m, o["c"][0], o["c"][1], o["size"][0], o["size"][1],
                                        o["yaw"]))
    params = {"world": "clutter", "u_ref": u_ref, "path": "curved" if curved else "straight",
              "amplitude_m": round(amplitude, 3), "obstacles": len(obstacles),
              "end": (xs[-1], ys[-1]), "duration": ts[-1]}
    return name, "clutter", text, params, obstacles


# --- People walking at the robot, and doorways (the avoidance benchmark's further families) ---
# oncoming  a straight corridor 1.8-2.6 m wide whose middle is 0-0.2 m off the reference (a 10 m
#           line along x at u_ref), no end walls; a person (circle, r 0.2-0.25 m) walks along it
#           toward the robot at a constant 0.3-0.6 m/s in a lane within 0.25 m of the reference —
#           at the robot — meeting it 3.5-7 m along the line at its nominal arrival there. The
#           person does not avoid the robot: the robot must give way. `room`: the wider side of
#           the person leaves at least ONCOMING_ROOM for the robot (its width 0.43 m + margins).
# doorway   a wall across the path (x 4-7 m, from y = -4 to 4 m) with one gap 0.9-1.2 m wide whose
#           middle is 0.1-0.35 m off the reference (either side; the line still passes through
#           the gap), on the 10 m line at u_ref; no other obstacle.
ONCOMING_ROOM = 0.65


def oncoming_episode(i, base_seed):
    """(name, world, yaml text, parameters) of oncoming-person episode i."""
    rng = random.Random(base_seed * 100043 + 11 * i + 5)
    name = "oncoming_%03d" % i
    u_ref = rng.choice([0.2, 0.3, 0.4])
    width = rng.uniform(1.8, 2.6)
    mid = rng.uniform(-0.2, 0.2)
    v = rng.uniform(0.3, 0.6)
    r = rng.uniform(0.2, 0.25)
    lane = rng.uniform(-0.25, 0.25)
    x_meet = rng.uniform(3.5, 7.0)
    x_start = x_meet + v * x_meet / u_ref
    south, north = mid - 0.5 * width, mid + 0.5 * width
    room = max(north - (lane + r), (lane - r) - south)
    text = header(name, "oncoming", u_ref, round(10.0 / u_ref + 40.0, 1), base_seed * 1000 + 700 + i)
    text += ("    - {name: wall_south, type: segment, points: [[-3.0, %.4f], [%.4f, %.4f]]}\n"
             "    - {name: wall_north, type: segment, points: [[-3.0, %.4f], [%.4f, %.4f]]}\n"
             % (south, x_start + 3.0, south, north, x_start + 3.0, north))
    text += ("    - {name: person, type: circle, radius: %.4f, path: {type: loop, points: "
             "[[%.4f, %.4f], [%.4f, %.4f]], speed: %.4f}}\n"
             % (r, x_start, lane, x_start - 80.0, lane, v))
    params = {"world": "oncoming", "u_ref": u_ref, "speed": round(v, 3), "width_m": round(width, 3),
              "lane_m": round(lane, 3), "meet_x": round(x_meet, 2), "room": int(room >= ONCOMING_ROOM),
              "room_m": round(room, 3), "end": (10.0, 0.0), "duration": 10.0 / u_ref}
    return name, "oncoming", text, params


def doorway_episode(i, base_seed):
    """(name, world, yaml text, parameters) of doorway episode i."""
    rng = random.Random(base_seed * 100057 + 13 * i + 1)
    name = "doorway_%03d" % i
    u_ref = rng.choice([0.2, 0.3, 0.4])
    gap = rng.uniform(0.9, 1.2)
    off = rng.choice([1, -1]) * rng.uniform(0.1, 0.35)
    xw = rng.uniform(4.0, 7.0)
    lo, hi = off - 0.5 * gap, off + 0.5 * gap
    text = header(name, "doorway", u_ref, round(10.0 / u_ref + 40.0, 1), base_seed * 1000 + 900 + i)
    text += ("    - {name: wall_right, type: segment, points: [[%.4f, -4.0], [%.4f, %.4f]]}\n"
             "    - {name: wall_left, type: segment, points: [[%.4f, %.4f], [%.4f, 4.0]]}\n"
             % (xw, xw, lo, xw, hi, xw))
    params = {"world": "doorway", "u_ref": u_ref, "gap_m": round(gap, 3), "offset_m": round(off, 3),
              "wall_x": round(xw, 2), "end": (10.0, 0.0), "duration": 10.0 / u_ref}
    return name, "doorway", text, params


def run(runner, path, out):
    run_runner(runner, path, out)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--episodes", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--runner", default=DEFAULT_RUNNER)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "episodes"))
    ap.add_argument("--no-readme", action="store_true",
                    help="do not rewrite the block of the docs page (blocks.BLOCK_FILES)")
    args = ap.parse_args(argv)
    if args.episodes < 1:
        print("episodes.py: --episodes must be >= 1", file=sys.stderr)
        return 2
    if not args.no_readme:
        check_block("episodes")
    os.makedirs(os.path.join(args.out, "scenarios"), exist_ok=True)
    todo = []
    for i in range(args.episodes):
        name, world, text, params = episode(i, args.seed)
        path = os.path.join(args.out, "scenarios", name + ".yaml")
        with open(path, "w") as f:
            f.write(text)
        todo.append((name, world, path, params))
    summaries, failures = run_parallel(
        {n: (lambda n=n, p=p: run(args.runner, p, os.path.join(args.out, n)))
         for n, _, p, _ in todo}, jobs=args.jobs, what="episodes")
    rows = []
    for n, w, p, prm in todo:
        if n not in summaries:
            continue
        s = summaries[n]
        at_fault = s["collisions_robot_at_fault"]
        rows.append(dict(name=n, **prm, collisions=s["collisions"], at_fault=at_fault,
                         hit_not_at_fault=s["collisions"] - at_fault,
                         min_clearance_m=s["min_clearance_m"],
                         end_m=round(s["final_distance_to_end_m"], 3),
                         avoiding_s=s["avoiding_time_s"],
                         success=int(at_fault == 0 and
                                     s["final_distance_to_end_m"] <= ARRIVED)))
    if failures:
        return 1
    rows.sort(key=lambda r: r["name"])
    with open(os.path.join(args.out, "episodes.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)

    def stats(sel):
        n = len(sel)
        if n == 0:
            return None
        clear = sorted(r["min_clearance_m"] for r in sel if r["min_clearance_m"] is not None)
        return dict(n=n, at_fault=sum(r["at_fault"] for r in sel),
                    other=sum(r["hit_not_at_fault"] for r in sel),
                    success=sum(r["success"] for r in sel),
                    clear_min=clear[0] if clear else float("nan"),
                    clear_med=median(clear))

    lines = ["%d generated episodes (seed %d; `python3 scripts/episodes.py`), lab profile: "
             "robot-at-fault collisions (aim 0), hits while stopped or retreating, success (no "
             "collision at fault, and arrived at the line's end), minimum footprint clearance."
             % (len(rows), args.seed), "",
             "| world | episodes | robot at fault | hit while stopped / retreating | success | "
             "min clearance, min [m] | median [m] |", "|---|---|---|---|---|---|---|"]
    for label, sel in (("line (crossing)", [r for r in rows if r["world"] == "line"]),
                       ("corridor (along it)", [r for r in rows if r["world"] == "corridor"]),
                       ("all", rows)):
        st = stats(sel)
        if st:
            lines.append("| %s | %d | %d | %d | %d (%.0f %%) | %.3f | %.3f |"
                         % (label, st["n"], st["at_fault"], st["other"], st["success"],
                            100.0 * st["success"] / st["n"], st["clear_min"], st["clear_med"]))
    table = "\n".join(lines) + "\n"
    publish_table(table, os.path.join(args.out, "episodes.md"), "episodes", not args.no_readme)
    return 0


if __name__ == "__main__":
    sys.exit(main())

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
block between `<!-- episodes:begin -->` and `<!-- episodes:end -->` in README.md.
"""
import argparse
import csv
import json
import math
import os
import random
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from pt_common import DEFAULT_RUNNER, replace_readme_block, run_parallel, run_runner  # noqa

U_MAX = 0.6
# Arrived: as the tracker judges it (TrackerParams finish_behind): stopped at the line's end or just
# past it — the law overshoots a line's abrupt stop by 6-14 cm even with no obstacle at all.
ARRIVED = 0.25

HEADER = """name: {name}
description: "generated episode {name} ({world})"
trajectory: {{type: line, start: [0.0, 0.0], end: [10.0, 0.0], speed: {u_ref}}}
duration: {duration}
seed: {seed}
robot:
  theta: auto
  a: 0.2
  u_max: {u_max}
  omega_max: 1.0471975511965976
  initial: {{x: 0.0, y: 0.0, psi: 0.0, u: 0.0, omega: 0.0}}
profile:
  name: lab
controller:
  preset: default
world:
  name: {world}
  obstacles:
"""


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
    text = HEADER.format(name=name, world=world, u_ref=u_ref, u_max=U_MAX,
                         duration=round(10.0 / u_ref + 40.0, 1), seed=base_seed * 1000 + i)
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
    ap.add_argument("--no-readme", action="store_true")
    args = ap.parse_args(argv)
    if args.episodes < 1:
        print("episodes.py: --episodes must be >= 1", file=sys.stderr)
        return 2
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
                    clear_med=clear[len(clear) // 2] if clear else float("nan"))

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
    with open(os.path.join(args.out, "episodes.md"), "w") as f:
        f.write(table)
    print(table)
    if not args.no_readme:
        replace_readme_block("episodes", table)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Plots like the paper's and a self-contained HTML report for one run.

Usage: pt_results.py RUN_DIR|RUN.bag [--scenario SCENARIO.yaml] [--rviz PNG] [--out DIR]

RUN_DIR holds what a run left: the headless runner's log.csv + summary.json, or the simulator's
truth.csv + summary.json (sim.launch results_dir:=...). A bag (sim.launch record:=true) is first
turned into the runner's files by pioneer_tracking_bag2run (same metrics code) in OUT. Writes into --out (default RUN_DIR):
  path.png        desired (dotted) vs real (solid) path of the controlled point, with the
                  scenario's obstacles (Figs. 3a, 4a)
  velocities.png  linear [m/s] and angular [deg/s] velocity, and the commands (Figs. 3b, 4b)
  error.png       tracking error [mm] over time, the reach instant, excluded intervals shaded
  report.html     one self-contained page: scenario, parameters, metrics, the pictures (and an
                  RViz dump, --rviz, from scripts/rviz_dump.sh)
A missing or truncated input gives one line on stderr and exit status 2, never a traceback.
Debian's python3-matplotlib (Agg backend, no display needed) and python3-yaml.
"""
import argparse
import base64
import csv
import html
import json
import math
import os
import subprocess
import sys

from .runner import ROOT

REQUIRED = ("t", "x", "y", "x_ref", "y_ref", "error")


class InputError(Exception):
    """A run folder that cannot be read: the message is the one line the user sees."""


def read_run(run_dir):
    """(rows as dict of float columns, summary dict, csv path) of a run folder."""
    summary_path = os.path.join(run_dir, "summary.json")
    csv_path = None
    for name in ("log.csv", "truth.csv"):
        if os.path.exists(os.path.join(run_dir, name)):
            csv_path = os.path.join(run_dir, name)
            break
    if csv_path is None:
        raise InputError("%s: no log.csv or truth.csv (not a run folder)" % run_dir)
    if not os.path.exists(summary_path):
        raise InputError("%s: missing summary.json" % run_dir)
    try:
        with open(summary_path) as f:
            summary = json.load(f)
    except (ValueError, OSError) as e:
        raise InputError("%s: unreadable summary.json (%s)" % (run_dir, e))
    cols = {}
    with open(csv_path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if not header:
            raise InputError("%s: empty file" % csv_path)
        missing = [c for c in REQUIRED if c not in header]
        if missing:
            raise InputError("%s: columns missing: %s" % (csv_path, ", ".join(missing)))
        for c in header:
            cols[c] = []
        for lineno, row in enumerate(reader, start=2):
            if len(row) != len(header):
                raise InputError("%s:%d: truncated row (%d of %d columns)"
                                 % (csv_path, lineno, len(row), len(header)))
            try:
                for c, v in zip(header, row):
                    cols[c].append(float(v))
            except ValueError:
                raise InputError("%s:%d: not a number in %r" % (csv_path, lineno, row))
    if len(cols["t"]) < 2:
        raise InputError("%s: fewer than 2 samples" % csv_path)
    return cols, summary, csv_path


def bag_to_run(bag, out, scenario):
    """Runs pioneer_tracking_bag2run BAG OUT [--scenario FILE] (devel or install space)."""
    ws = os.environ.get("PT_WS", os.path.join(ROOT, ".ws"))
    tool = None
    for space in ("devel", "install"):
        cand = os.path.join(ws, space, "lib", "pioneer_tracking", "pioneer_tracking_bag2run")
        if os.access(cand, os.X_OK):
            tool = cand
            break
    if tool is None:
        raise InputError("%s: pioneer_tracking_bag2run is not built (bash scripts/build.sh)" % bag)
    if not os.path.exists(bag):
        raise InputError("%s: no such bag" % bag)
    cmd = [tool, bag, out] + (["--scenario", scenario] if scenario else [])
    os.makedirs(out, exist_ok=True)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    if p.returncode != 0:
        raise InputError((p.stderr.strip().splitlines() or ["%s failed" % tool])[-1])


def load_obstacles(scenario_path):
    """Static shapes and moving paths of a scenario's world (for drawing), or []."""
    if not scenario_path:
        return []
    try:
        import yaml
        with open(scenario_path) as f:
            sc = yaml.safe_load(f) or {}
    except (OSError, ValueError) as e:
        raise InputError("%s: unreadable scenario (%s)" % (scenario_path, e))
    world = sc.get("world") or {}
    obstacles = list(world.get("obstacles") or [])
    if world.get("file"):
        path = os.path.join(os.path.dirname(scenario_path), world["file"])
        try:
            with open(path) as f:
                obstacles = list((yaml.safe_load(f) or {}).get("obstacles") or []) + obstacles
        except (OSError, ValueError) as e:
            raise InputError("%s: unreadable world file (%s)" % (path, e))
    return obstacles


def draw_obstacles(ax, obstacles):
    import matplotlib.patches as mp
    for o in obstacles:
        kind = o.get("type")
        moving = "path" in o
        color = "tab:orange" if moving else "0.35"
        if moving:  # the path it follows, dashed
            p = o["path"]
            if p.get("type") == "circle":
                ax.add_patch(mp.Circle(p["center"], p["radius"], fill=False, ls="--",
                                       color=color, lw=0.8))
            else:
                pts = list(p.get("points", []))
                if p.get("type") == "loop" and pts:
                    pts.append(pts[0])
                if pts:
                    ax.plot([q[0] for q in pts], [q[1] for q in pts], "--", color=color, lw=0.8)
            continue
        if kind == "segment":
            (x0, y0), (x1, y1) = o["points"]
            ax.plot([x0, x1], [y0, y1], "-", color=color, lw=2.5)
        elif kind == "circle":
            ax.add_patch(mp.Circle(o.get("center", [0, 0]), o["radius"], color=color))
        elif kind == "polygon":
            ax.add_patch(mp.Polygon(o["points"], closed=True, color=color))
        elif kind == "box":
            cx, cy = o.get("center", [0, 0])
            sx, sy = o["size"]
            yaw = o.get("yaw", 0.0)
            c, s = math.cos(yaw), math.sin(yaw)
            corners = [(cx + c * dx - s * dy, cy + s * dx + c * dy)
                       for dx, dy in ((-sx / 2, -sy / 2), (sx / 2, -sy / 2), (sx / 2, sy / 2),
                                      (-sx / 2, sy / 2))]
            ax.add_patch(mp.Polygon(corners, closed=True, color=color))


def plot_all(cols, summary, obstacles, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    name = summary.get("scenario", "run")
    paths = {}

    fig, ax = plt.subplots(figsize=(6, 6))
    draw_obstacles(ax, obstacles)
    ax.plot(cols["x_ref"], cols["y_ref"], ":", color="tab:blue", lw=1.8, label="desired")
    ax.plot(cols["x"], cols["y"], "-", color="k", lw=1.2, label="real")
    ax.plot(cols["x"][0], cols["y"][0], "o", color="k", ms=4)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(loc="best")
    ax.set_title("%s: path of the controlled point" % name)
    paths["path"] = os.path.join(out, "path.png")
    fig.tight_layout()
    fig.savefig(paths["path"], dpi=110)
    plt.close(fig)

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    t = cols["t"]
    a1.plot(t, cols["u"], "-", color="k", lw=1.2, label="u (real)")
    if "u_c" in cols:
        a1.plot(t, cols["u_c"], "-", color="tab:red", lw=0.8, alpha=0.8, label="u_c (command)")
    elif "u_setpoint" in cols:
        a1.plot(t, cols["u_setpoint"], "-", color="tab:red", lw=0.8, alpha=0.8,
                label="set-point")
    a1.set_ylabel("linear velocity [m/s]")
    a1.grid(alpha=0.3)
    a1.legend(loc="best", fontsize=8)
    a2.plot(t, [math.degrees(w) for w in cols["omega"]], "-", color="k", lw=1.2,
            label="omega (real)")
    if "omega_c" in cols:
        a2.plot(t, [math.degrees(w) for w in cols["omega_c"]], "-", color="tab:red", lw=0.8,
                alpha=0.8, label="omega_c (command)")
    a2.set_ylabel("angular velocity [deg/s]")
    a2.set_xlabel("t [s]")
    a2.grid(alpha=0.3)
    a2.legend(loc="best", fontsize=8)
    a1.set_title("%s: velocity profiles" % name)
    paths["velocities"] = os.path.join(out, "velocities.png")
    fig.tight_layout()
    fig.savefig(paths["velocities"], dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 3.2))
    ax.plot(t, [1000 * e for e in cols["error"]], "-", color="k", lw=1.0)
    for b, e in summary.get("excluded_intervals") or []:
        ax.axvspan(b, e, color="tab:orange", alpha=0.25, lw=0)
    if summary.get("reached"):
        ax.axvline(summary["reach_time_s"], color="tab:green", ls="--", lw=1,
                   label="reached the path (%.1f s)" % summary["reach_time_s"])
        ax.axhline(1000 * summary["max_error_m"], color="tab:red", ls=":", lw=1,
                   label="max after reaching (%.1f mm)" % (1000 * summary["max_error_m"]))
        ax.legend(loc="upper right", fontsize=8)
    ax.set_yscale("log")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("error [mm]")
    ax.grid(alpha=0.3, which="both")
    ax.set_title("%s: tracking error |x_ref(t) - (x, y)|" % name)
    paths["error"] = os.path.join(out, "error.png")
    fig.tight_layout()
    fig.savefig(paths["error"], dpi=110)
    plt.close(fig)
    return paths


def fmt_mm(v):
    return "—" if v is None else "%.1f mm" % (1000 * v)


def metrics_rows(summary):
    """The report's metrics as (label, text); a run that never reached the path says so."""
    reached = bool(summary.get("reached"))
    rows = [("reached the path", "yes, at %.1f s" % summary["reach_time_s"] if reached
             else "NO — the robot never reached the path; no error after reaching exists")]
    if reached:
        rows += [("max error after reaching", "%s (at %.1f s)" % (fmt_mm(summary["max_error_m"]),
                                                                 summary["max_error_time_s"])),
                 ("RMS error after reaching", fmt_mm(summary["rms_error_m"])),
                 ("integral of the error", "%.4f m·s" % summary["integral_error_m_s"])]
    rows += [("final error", fmt_mm(summary.get("final_error_m"))),
             ("excluded (force field acting)", "%.1f s in %d interval(s)" % (
                 summary.get("excluded_time_s", 0.0),
                 len(summary.get("excluded_intervals") or []))),
             ("collisions", "%d (%d with the robot at fault)" % (
                 summary.get("collisions", 0), summary.get("collisions_robot_at_fault", 0))),
             ("minimum clearance (footprint to any obstacle)",
              "— (no obstacles)" if summary.get("min_clearance_m") is None
              else "%.3f m" % summary["min_clearance_m"]),
             ("minimum laser range",
              "—" if summary.get("min_laser_range_m") is None
              else "%.3f m" % summary["min_laser_range_m"]),
             ("path length", "%.2f m" % summary.get("path_length_m", 0.0)),
             ("time", "%.1f s" % summary.get("duration_s", 0.0))]
    return rows


def write_report(summary, pictures, out, csv_path):
    def img(p):
        with open(p, "rb") as f:
            return "data:image/png;base64," + base64.b64encode(f.read()).decode()
    e = html.escape
    parts = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>%s</title>"
             % e(summary.get("scenario", "run")),
             "<style>body{font-family:sans-serif;max-width:1000px;margin:2em auto}"
             "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;"
             "text-align:left}img{max-width:100%}</style></head><body>",
             "<h1>Run report: %s</h1>" % e(summary.get("scenario", "run")),
             "<p>%s</p>" % e(summary.get("description", "")),
             "<h2>Scenario</h2><table>"]
    for k in ("source", "trajectory", "profile", "plant", "preset", "controller_theta", "seed",
              "world", "obstacles"):
        if k in summary:
            parts.append("<tr><th>%s</th><td>%s</td></tr>" % (e(k), e(str(summary[k]))))
    parts.append("<tr><th>log</th><td>%s</td></tr></table>" % e(os.path.basename(csv_path)))
    parts.append("<h2>Metrics (Remarks 5, 6)</h2><table>")
    for label, text in metrics_rows(summary):
        parts.append("<tr><th>%s</th><td>%s</td></tr>" % (e(label), e(text)))
    parts.append("</table>")
    for key, title in (("rviz", "RViz (headless)"), ("path", "Path"), ("velocities", "Velocities"),
                       ("error", "Error")):
        if key in pictures:
            parts.append("<h2>%s</h2><img src='%s' alt='%s'>" % (title, img(pictures[key]), key))
    for group in ("controller_params", "profile_params"):
        if group in summary:
            parts.append("<h2>%s</h2><table>" % e(group.replace("_", " ")))
            for k, v in summary[group].items():
                parts.append("<tr><th>%s</th><td>%s</td></tr>" % (e(k), e(str(v))))
            parts.append("</table>")
    parts.append("</body></html>")
    path = os.path.join(out, "report.html")
    with open(path, "w") as f:
        f.write("\n".join(parts))
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--scenario", default=None)
    ap.add_argument("--out", default=None)
    ap.add_argument("--rviz", default=None, help="an RViz snapshot to include in the report")
    args = ap.parse_args(argv)
    out = args.out or args.run_dir
    try:
        if args.run_dir.endswith(".bag"):
            out = args.out or args.run_dir[:-4] + "_run"
            bag_to_run(args.run_dir, out, args.scenario)
            args.run_dir = out
        cols, summary, csv_path = read_run(args.run_dir)
        scenario = args.scenario
        if scenario is None and summary.get("source", "").endswith(".yaml") and \
                os.path.exists(summary["source"]):
            scenario = summary["source"]
        obstacles = load_obstacles(scenario)
        os.makedirs(out, exist_ok=True)
        pictures = plot_all(cols, summary, obstacles, out)
        if args.rviz:
            if not os.path.exists(args.rviz):
                raise InputError("%s: no such RViz snapshot" % args.rviz)
            pictures["rviz"] = args.rviz
        report = write_report(summary, pictures, out, csv_path)
    except InputError as e:
        sys.stderr.write("pt_results: %s\n" % e)
        return 2
    except (OSError, KeyError) as e:
        sys.stderr.write("pt_results: %s: %s\n" % (args.run_dir, e))
        return 2
    print(report)
    return 0


if __name__ == "__main__":
    sys.exit(main())

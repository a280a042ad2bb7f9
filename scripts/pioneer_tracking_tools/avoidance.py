#!/usr/bin/env python3
"""The paper's static-obstacle experiments with the modified force field: runs, pictures, table.

Usage: avoidance.py [--runner PATH] [--seeds N] [--out DIR] [--no-readme]

Runs pioneer_tracking_run on config/scenarios/{line,vshape,table1}.yaml (table1 once per (c_f, rho)
pair of the paper's Table I), ideal profile, and again under the lab profile with seeds 1..N
(default 10) for the collision count; writes
  DIR/<run>/log.csv, summary.json   every run
  DIR/avoidance.md                   the table
  docs/images/avoid_{line,vshape,table1}.png and avoid_vshape_velocities.png   paper-style pictures
and replaces the block between `<!-- avoidance:begin -->` and `<!-- avoidance:end -->` of
docs/avoidance.md (not with --no-readme). Exit status 1 when a run fails.
"""
import argparse
import math
import os
import sys

from . import pt_results  # (read_run, load_obstacles, draw_obstacles)
from .blocks import check_block, replace_block
from .runner import ROOT, DEFAULT_RUNNER, run_parallel, run_runner, scenario_path
from .stats import median

# Table I of the paper: (c_f, rho, cover distance [m], collision)
TABLE1 = [(0.99, 0.467, 8.630, False), (0.99, 0.167, 8.484, False), (0.85, 0.167, 8.078, False),
          (0.85, 0.937, 8.243, False), (0.23, 0.167, 7.716, True)]
AVOIDING = 2  # the CSV's avoidance code (run_output.hpp)
# The moving-obstacle scenarios and the paper's figure of merit for each.
MOVING = ["bigcircle", "corridor_010", "corridor_020", "corridor_030", "office", "crossing_left",
          "crossing_right"]
PAPER_MOVING = {"bigcircle": "no collision, small error", "corridor_010": "36 mm",
                "corridor_020": "52 mm", "corridor_030": "87 mm",
                "office": "no collision", "crossing_left": "passes behind",
                "crossing_right": "passes behind"}


def run(runner, name, out, extra):
    run_runner(runner, scenario_path(name), out, extra)
    return pt_results.read_run(out)


def jobs(seeds):
    """(key, scenario, extra args) of every run."""
    out = []
    held = ["--set", "avoidance.variant=held"]
    for name in ("line", "vshape"):
        out.append(((name, "ideal", 0), name, []))
        out.append(((name + "-held", "ideal", 0), name, held))
        for s in range(1, seeds + 1):
            out.append(((name, "lab", s), name, ["--profile", "lab", "--seed", str(s)]))
    for name in MOVING:
        out.append(((name, "ideal", 0), name, []))
        for s in range(1, seeds + 1):
            out.append(((name, "lab", s), name, ["--profile", "lab", "--seed", str(s)]))
    for i, (cf_, rho, _, _) in enumerate(TABLE1):
        sets = ["--set", "avoidance.c_f=%g" % cf_, "--set", "avoidance.rho=%g" % rho]
        out.append((("table1-%d" % (i + 1), "ideal", 0), "table1", sets))
        # The held variant (σ for the whole avoidance: Table I as first reproduced), and with it
        # the printed law alone: no guard band before d (see force_field.hpp).
        out.append((("table1-%d-held" % (i + 1), "ideal", 0), "table1", sets + held))
        out.append((("table1-%d-law" % (i + 1), "ideal", 0), "table1",
                    sets + held + ["--set", "avoidance.guard_band=0"]))
        for s in range(1, seeds + 1):
            out.append((("table1-%d" % (i + 1), "lab", s), "table1",
                        sets + ["--profile", "lab", "--seed", str(s)]))
    return out


def segments_where(cols, flag):
    """Contiguous runs of samples where flag(i) holds, as (xs, ys) lists."""
    segs, cur = [], None
    for i in range(len(cols["t"])):
        if flag(i):
            if cur is None:
                cur = ([], [])
                segs.append(cur)
            cur[0].append(cols["x"][i])
            cur[1].append(cols["y"][i])
        else:
            cur = None
    return segs


def draw_run(ax, cols, color, label, modified=True):
    ax.plot(cols["x"], cols["y"], "-", color=color, lw=1.2, label=label)
    if modified:
        segs = [([], [])]
        for i in range(len(cols["t"])):
            if cols["avoidance"][i] == AVOIDING:
                segs[-1][0].append(cols["x_alpha"][i])
                segs[-1][1].append(cols["y_alpha"][i])
            elif segs[-1][0]:
                segs.append(([], []))
        first = True
        for xs, ys in segs:
            if xs:
                ax.plot(xs, ys, "--", color="tab:purple", lw=1.0,
                        label="modified desired point (18)" if first else None)
                first = False


def picture(name, runs, obstacles, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 6.0))
    pt_results.draw_obstacles(ax, obstacles)
    cols0 = runs[0][1]
    ax.plot(cols0["x_ref"], cols0["y_ref"], ":", color="tab:blue", lw=1.8, label="desired")
    colors = ["k", "tab:red", "tab:green", "tab:orange", "tab:brown"]
    for i, (label, cols) in enumerate(runs):
        draw_run(ax, cols, colors[i % len(colors)], label, modified=(len(runs) == 1))
        for xs, ys in segments_where(cols, lambda k: cols["avoidance"][k] == AVOIDING):
            ax.plot(xs, ys, "-", color=colors[i % len(colors)], lw=3.0, alpha=0.25)
    ax.plot(cols0["x"][0], cols0["y"][0], "o", color="k", ms=4)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(title + "\n(thick: force field acting)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def velocities(cols, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 4.6), sharex=True)
    t = cols["t"]
    a1.plot(t, cols["u"], "-", color="k", lw=1.2, label="u")
    a1.set_ylabel("u [m/s]")
    a2.plot(t, [math.degrees(w) for w in cols["omega"]], "-", color="k", lw=1.2, label="omega")
    a2.set_ylabel("omega [deg/s]")
    a2.set_xlabel("t [s]")
    for a in (a1, a2):
        on = [cols["avoidance"][i] == AVOIDING for i in range(len(t))]
        a.fill_between(t, 0, 1, where=on, transform=a.get_xaxis_transform(), color="tab:purple",
                       alpha=0.15, label="avoiding")
        a.grid(alpha=0.3)
        a.legend(loc="best", fontsize=8)
    a1.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runner", default=DEFAULT_RUNNER)
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "avoidance"))
    ap.add_argument("--img", default=os.path.join(ROOT, "docs", "images"))
    ap.add_argument("--no-readme", action="store_true",
                    help="do not rewrite the block of the docs page (blocks.BLOCK_FILES)")
    args = ap.parse_args(argv)
    if not args.no_readme:
        check_block("avoidance")
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.img, exist_ok=True)
    todo = jobs(args.seeds)
    results, failures = run_parallel(
        {key: (lambda key=key, name=name, extra=extra: run(
            args.runner, name, os.path.join(args.out, "%s-%s-%d" % key), extra))
         for key, name, extra in todo}, every=10)
    if failures:
        return 1

    def summ(key):
        return results[key][1]

    def cols(key):
        return results[key][0]

    def lab_stats(run):
        coll = sum(1 for s in range(1, args.seeds + 1) if summ((run, "lab", s))["collisions"])
        clear = [summ((run, "lab", s))["min_clearance_m"] for s in range(1, args.seeds + 1)]
        end = [summ((run, "lab", s))["final_distance_to_end_m"] for s in range(1, args.seeds + 1)]
        arrived = sum(1 for e in end if e <= 0.25)  # the tracker finished (finish_behind)
        return coll, min(clear), arrived

    rows = []
    head = ("| run | c_f·ρ | cover distance [m] (paper) | collision (paper) | min clearance [m] | "
            "ends from the end [m] | avoiding [s] | lab, %d seeds: collisions / min clearance / "
            "arrived | held variant: cover / collision / min clearance / avoiding [s] | printed "
            "law (held, guard band 0): cover / collision / min clearance |\n"
            "|---|---|---|---|---|---|---|---|---|---|" % args.seeds)

    def held(run):
        h = summ((run + "-held", "ideal", 0))
        return "%.2f / %s / %.3f / %.1f" % (h["cover_distance_m"], "yes" if h["collisions"] else
                                           "no", h["min_clearance_m"], h["avoiding_time_s"])
    for name, paper in (("line", "turns left, returns to the line, no collision"),
                        ("vshape", "escapes the V, no collision")):
        s = summ((name, "ideal", 0))
        c, mc, arr = lab_stats(name)
        rows.append("| %s | %.3f | %.2f (—) | %s (no: %s) | %.3f | %.2f | %.1f | %d / %.3f / %d | %s "
                    "| — |"
                    % (name, 0.99 * 0.467, s["cover_distance_m"],
                       "yes" if s["collisions"] else "no", paper, s["min_clearance_m"],
                       s["final_distance_to_end_m"], s["avoiding_time_s"], c, mc, arr,
                       held(name)))
    for i, (cf_, rho, cover, coll) in enumerate(TABLE1):
        run_name = "table1-%d" % (i + 1)
        s = summ((run_name, "ideal", 0))
        c, mc, arr = lab_stats(run_name)
        law = summ((run_name + "-law", "ideal", 0))
        rows.append("| Table I row %d (c_f %.2f, ρ %.3f) | %.3f | %.2f (%.3f) | %s (%s) | %.3f | "
                    "%.2f | %.1f | %d / %.3f / %d | %s | %.2f / %s / %.3f |"
                    % (i + 1, cf_, rho, cf_ * rho, s["cover_distance_m"], cover,
                       "yes" if s["collisions"] else "no", "yes" if coll else "no",
                       s["min_clearance_m"], s["final_distance_to_end_m"], s["avoiding_time_s"],
                       c, mc, arr, held(run_name), law["cover_distance_m"], "yes" if law["collisions"] else "no",
                       law["min_clearance_m"]))
    table = head + "\n" + "\n".join(rows) + "\n"
    mrows = ["", "Moving obstacles (lab profile, %d seeds; ideal in brackets): max error outside "
             "avoidance, median over seeds, and the share of time outside avoidance that it is "
             "measured on." % args.seeds, "",
             "| scenario | max error outside avoidance [mm] (paper) | time outside avoidance | "
             "collisions: at fault / other | min clearance [m] | arrived |",
             "|---|---|---|---|---|---|"]
    for name in MOVING:
        labs = [summ((name, "lab", s)) for s in range(1, args.seeds + 1)]
        ide = summ((name, "ideal", 0))
        errs = sorted(1000.0 * x["max_error_m"] for x in labs if x["max_error_m"] is not None)
        share = sorted(1.0 - x["excluded_time_s"] / x["duration_s"] for x in labs)
        fault = sum(x["collisions_robot_at_fault"] for x in labs)
        other = sum(x["collisions"] - x["collisions_robot_at_fault"] for x in labs)
        clear = min(x["min_clearance_m"] for x in labs)
        arrived = sum(1 for x in labs if x["final_distance_to_end_m"] <= 0.25)
        mrows.append("| %s | %s (%s) [%s] | %.0f %% | %d / %d | %.3f | %d/%d |"
                     % (name, "%.1f" % median(errs) if errs else "—",
                        PAPER_MOVING[name],
                        "%.1f" % (1000.0 * ide["max_error_m"]) if ide["max_error_m"] is not None
                        else "—", 100.0 * median(share), fault, other, clear, arrived,
                        len(labs)))
    table += "\n".join(mrows) + "\n"
    with open(os.path.join(args.out, "avoidance.md"), "w") as f:
        f.write(table)
    print(table)

    obstacles = {n: pt_results.load_obstacles(scenario_path(n))
                 for n in ["line", "vshape", "table1"] + MOVING}
    picture("bigcircle", [("real", cols(("bigcircle", "ideal", 0)))], obstacles["bigcircle"],
            os.path.join(args.img, "avoid_bigcircle.png"),
            "bigcircle (Fig. 11): r = 7 m, 2 boxes, 4 people walking across")
    picture("corridor", [("real", cols(("corridor_020", "ideal", 0)))], obstacles["corridor_020"],
            os.path.join(args.img, "avoid_corridor.png"),
            "corridor (Figs. 13-15, our map): u_ref 0.2 m/s")
    picture("office", [("real", cols(("office", "ideal", 0)))], obstacles["office"],
            os.path.join(args.img, "avoid_office.png"),
            "office (Figs. 16-17, our office): u_max 0.4, u_ref 0.32 m/s, three people")
    picture("crossing", [("from the left", cols(("crossing_left", "ideal", 0))),
                         ("from the right", cols(("crossing_right", "ideal", 0)))],
            obstacles["crossing_left"] + obstacles["crossing_right"],
            os.path.join(args.img, "avoid_crossing.png"),
            "a person crossing from the left / the right: the robot passes behind")
    picture("line", [("real", cols(("line", "ideal", 0)))], obstacles["line"],
            os.path.join(args.img, "avoid_line.png"),
            "line (Fig. 6, static part): u_ref 0.4 m/s, c_f 0.99, rho 0.467, sigma 0.2")
    picture("vshape", [("real", cols(("vshape", "ideal", 0)))], obstacles["vshape"],
            os.path.join(args.img, "avoid_vshape.png"),
            "vshape (Fig. 10a): the distn escape out of the V")
    velocities(cols(("vshape", "ideal", 0)), os.path.join(args.img, "avoid_vshape_velocities.png"),
               "vshape (Fig. 10b): velocity profiles")
    picture("table1", [("c_f %.2f, rho %.3f" % (c_, r_), cols(("table1-%d" % (i + 1), "ideal", 0)))
                       for i, (c_, r_, _, _) in enumerate(TABLE1)], obstacles["table1"],
            os.path.join(args.img, "avoid_table1.png"), "table1 (Fig. 9): the five (c_f, rho) pairs")

    if not args.no_readme:
        replace_block("avoidance", table)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Fail if a ROS header (or any header outside the project's ROS-free layers, Eigen and the C/C++
runtime) is reachable from the core pioneer_tracking_core or the simulator pioneer_tracking_sim,
or if the core reaches the simulator.

Usage: check_core_ros_free.py --cxx CXX --eigen EIGEN_INCLUDE_DIR --root REPO [--self-test]
                              [--allow-include DIR ...]

Every source and header of the two layers, sub-folders included, is run through the compiler's
dependency scan (`-M`, which lists system headers too: Debian installs ROS headers in
/usr/include) with only the repository's include directory and Eigen on the path:
  * the core (src/core, include/pioneer_tracking/core) may reach only its own headers;
  * the simulator (src/sim, include/pioneer_tracking/sim) may reach its own and the core's;
  * both may reach Eigen, the compiler's and C library's headers, and the directories given with
    --allow-include: a non-ROS library the core is allowed to use (the NMPC baseline's solver,
    Ipopt, in /usr/include/coin; only src/core/nmpc.cpp includes it).
Anything else is reported: a ROS header, the io or ros layers, and for the core the simulator
(the controller must not depend on the simulator it is tested against). Because Debian puts ROS in
/usr/include, an include of <ros/time.h> would compile; this scan is what keeps the layers honest.
--self-test also proves the check can fail: a file including a ROS header is caught, and so is a
core file in a nested sub-folder that includes a simulator header (while a simulator file
including the core is not reported).
"""
import argparse
import os
import subprocess
import sys
import tempfile

# Directories under /usr/include that belong to the C library, the kernel headers and libstdc++.
RUNTIME_SUBDIRS = ("c++", "x86_64-linux-gnu", "aarch64-linux-gnu", "linux", "asm", "asm-generic",
                   "sys", "bits", "gnu")
SOURCE_EXTENSIONS = (".cpp", ".hpp", ".h", ".cc")


def layer_dirs(root, layer):
    """The source and header directories of one layer ("core" or "sim")."""
    return [os.path.realpath(os.path.join(root, "include", "pioneer_tracking", layer)),
            os.path.realpath(os.path.join(root, "src", layer))]


def collect(root, layer):
    """Every source and header of the layer, in sub-folders too, sorted."""
    found = []
    for d in layer_dirs(root, layer):
        for base, _, names in os.walk(d):
            found += [os.path.join(base, n) for n in names if n.endswith(SOURCE_EXTENSIONS)]
    return sorted(found)


def dependencies(cxx, eigen, include_dir, path, extra=()):
    cmd = [cxx, "-std=c++17", "-M", "-I", include_dir, "-isystem", eigen]
    for d in extra:
        cmd += ["-isystem", d]
    cmd += ["-x", "c++", path]
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True)
    if proc.returncode != 0:
        raise RuntimeError("dependency scan failed for %s:\n%s" % (path, proc.stderr))
    text = proc.stdout.replace("\\\n", " ")
    deps = text.split(":", 1)[1].split()
    return [os.path.realpath(d) for d in deps if os.path.realpath(d) != os.path.realpath(path)]


def allowed(dep, own_dirs, eigen, extra=()):
    dep = os.path.realpath(dep)
    for d in own_dirs + [os.path.realpath(eigen)] + [os.path.realpath(e) for e in extra]:
        if dep.startswith(d + os.sep):
            return True
    if dep.startswith("/usr/lib/gcc/") or dep.startswith("/usr/lib/llvm"):
        return True
    if dep.startswith("/usr/include/"):
        rest = dep[len("/usr/include/"):]
        if os.sep not in rest:  # libc's top-level headers (stdlib.h, math.h, ...)
            return True
        return rest.split(os.sep, 1)[0] in RUNTIME_SUBDIRS
    return False


def scan(cxx, eigen, root, files, extra=(), layer="core"):
    """(file, dependency) for every dependency the layer may not reach."""
    include_dir = os.path.join(root, "include")
    own = layer_dirs(root, "core") + (layer_dirs(root, "sim") if layer == "sim" else [])
    bad = []
    for f in files:
        for dep in dependencies(cxx, eigen, include_dir, f, extra):
            if not allowed(dep, own, eigen, extra):
                bad.append((f, dep))
    return bad


def self_test(args, root):
    """Proves the check can fail; returns a list of failures (empty: it works)."""
    failures = []
    ros_header = "/usr/include/ros/time.h"
    with tempfile.TemporaryDirectory() as tmp:
        if not os.path.exists(ros_header):
            failures.append("%s is not installed; cannot prove the check catches ROS" % ros_header)
        else:
            probe = os.path.join(tmp, "probe.cpp")
            with open(probe, "w") as fh:
                fh.write("#include <ros/time.h>\n")
            caught = scan(args.cxx, args.eigen, root, [probe], args.allow_include)
            if not caught:
                failures.append("a core file including <ros/time.h> was not reported")
            else:
                print("self-test: a core file including <ros/time.h> is reported (%d headers)"
                      % len(caught))
        # A tree of its own: a core source two folders deep including a simulator header, and a
        # simulator source including the core (allowed).
        nested = os.path.join(tmp, "tree", "src", "core", "nested", "deeper", "probe_sim.cpp")
        sim_ok = os.path.join(tmp, "tree", "src", "sim", "nested", "probe_core.cpp")
        for path, text in ((nested, '#include "pioneer_tracking/sim/simulator.hpp"\n'),
                           (sim_ok, '#include "pioneer_tracking/core/controller.hpp"\n'
                                    '#include "pioneer_tracking/sim/world.hpp"\n')):
            os.makedirs(os.path.dirname(path))
            with open(path, "w") as fh:
                fh.write(text)
        tree = os.path.join(tmp, "tree")
        if collect(tree, "core") != [nested]:
            failures.append("the core's file list misses a file in a nested sub-folder")
        elif not any(os.path.realpath(d).startswith(layer_dirs(root, "sim")[0] + os.sep)
                     for _, d in scan(args.cxx, args.eigen, root, [nested], args.allow_include)):
            failures.append("a nested core file including a simulator header was not reported")
        else:
            print("self-test: a core file in src/core/nested/deeper including "
                  "pioneer_tracking/sim/simulator.hpp is found and reported")
        if collect(tree, "sim") != [sim_ok]:
            failures.append("the simulator's file list misses a file in a nested sub-folder")
        else:
            wrong = scan(args.cxx, args.eigen, root, [sim_ok], args.allow_include, layer="sim")
            if wrong:
                failures.append("a simulator file including the core was reported: %s"
                                % wrong[0][1])
    return failures


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cxx", required=True)
    ap.add_argument("--eigen", required=True)
    ap.add_argument("--root", required=True)
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("--allow-include", action="append", default=[],
                    help="a non-ROS library's include directory the core may use (repeatable)")
    args = ap.parse_args()
    root = os.path.realpath(args.root)
    layers = {layer: collect(root, layer) for layer in ("core", "sim")}
    for layer, files in layers.items():
        if not files:
            print("no %s files found under %s" % (layer, root))
            return 1
    bad = []
    try:
        for layer, files in layers.items():
            for f, dep in scan(args.cxx, args.eigen, root, files, args.allow_include, layer):
                bad.append((layer, f, dep))
    except RuntimeError as exc:
        print(exc)
        return 1
    names = {"core": "the ROS-free core", "sim": "the ROS-free core or simulator"}
    for layer, f, dep in bad:
        print("%s reaches %s, which is not part of %s" % (os.path.relpath(f, root), dep,
                                                          names[layer]))
    if args.self_test:
        try:
            failures = self_test(args, root)
        except RuntimeError as exc:
            failures = [str(exc)]
        for f in failures:
            print("self-test FAILED: %s" % f)
        if failures:
            return 1
    print("%d core and %d simulator files scanned, %d forbidden dependencies"
          % (len(layers["core"]), len(layers["sim"]), len(bad)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

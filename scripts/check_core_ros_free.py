#!/usr/bin/env python3
"""Fail if a ROS header (or any header outside the core, Eigen and the C/C++ runtime) is reachable
from the ROS-free core pioneer_tracking_core.

Usage: check_core_ros_free.py --cxx CXX --eigen EIGEN_INCLUDE_DIR --root REPO [--self-test]
                              [--allow-include DIR ...]

Every source and header of the core (src/core, include/pioneer_tracking/core) is run through the
compiler's dependency scan (`-M`, which lists system headers too: Debian installs ROS headers in
/usr/include) with only the core's own include path and Eigen. Any dependency that is not one of
  * the core's own headers, * Eigen, * the compiler's and C library's headers,
  * the directories given with --allow-include: a non-ROS library the core is allowed to use
    (the NMPC baseline's solver, Ipopt, in /usr/include/coin; only src/core/nmpc.cpp includes it)
is reported. Because Debian puts ROS in /usr/include, an include of <ros/time.h> would compile;
this scan is what keeps the core honest. --self-test also checks that a file including a ROS
header is caught, so the check itself can fail.
"""
import argparse
import glob
import os
import subprocess
import sys
import tempfile

# Directories under /usr/include that belong to the C library, the kernel headers and libstdc++.
RUNTIME_SUBDIRS = ("c++", "x86_64-linux-gnu", "aarch64-linux-gnu", "linux", "asm", "asm-generic",
                   "sys", "bits", "gnu")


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


def allowed(dep, core_dirs, eigen, extra=()):
    dep = os.path.realpath(dep)
    for d in core_dirs + [os.path.realpath(eigen)] + [os.path.realpath(e) for e in extra]:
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


def scan(cxx, eigen, root, files, extra=()):
    include_dir = os.path.join(root, "include")
    core_dirs = [os.path.realpath(os.path.join(root, "include", "pioneer_tracking", "core")),
                 os.path.realpath(os.path.join(root, "src", "core"))]
    bad = []
    for f in files:
        for dep in dependencies(cxx, eigen, include_dir, f, extra):
            if not allowed(dep, core_dirs, eigen, extra):
                bad.append((f, dep))
    return bad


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
    files = sorted(glob.glob(os.path.join(root, "src", "core", "*.cpp")) +
                   glob.glob(os.path.join(root, "include", "pioneer_tracking", "core", "*.hpp")))
    if not files:
        print("no core files found under %s" % root)
        return 1
    try:
        bad = scan(args.cxx, args.eigen, root, files, args.allow_include)
    except RuntimeError as exc:
        print(exc)
        return 1
    for f, dep in bad:
        print("%s reaches %s, which is not part of the ROS-free core" % (os.path.relpath(f, root), dep))
    if args.self_test:
        ros_header = "/usr/include/ros/time.h"
        if not os.path.exists(ros_header):
            print("self-test: %s is not installed; cannot prove the check catches ROS" % ros_header)
            return 1
        with tempfile.TemporaryDirectory() as tmp:
            probe = os.path.join(tmp, "probe.cpp")
            with open(probe, "w") as fh:
                fh.write("#include <ros/time.h>\n")
            caught = scan(args.cxx, args.eigen, root, [probe], args.allow_include)
        if not caught:
            print("self-test FAILED: a core file including <ros/time.h> was not reported")
            return 1
        print("self-test: a core file including <ros/time.h> is reported (%d headers)" % len(caught))
    print("%d core files scanned, %d forbidden dependencies" % (len(files), len(bad)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

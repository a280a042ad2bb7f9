#!/usr/bin/env python3
"""Writes the seed corpus of test/fuzz/fuzz_tracker_cycle.cpp into test/fuzz/corpus/.

Each file: n (uint32 little-endian) + a serialized sensor_msgs/LaserScan of n bytes + a
serialized nav_msgs/Odometry (genpy's serialization: the same wire format roscpp reads). The
seeds are realistic messages (the simulator's 181-beam LMS200 scan, RosAria's odometry) and the
bad inputs the fault table lists (docs/faults.md), one per file, named after what they hold.

    /usr/bin/python3 test/fuzz/make_corpus.py [OUT_DIR]
"""
import io
import math
import os
import struct
import sys

import nav_msgs.msg
import sensor_msgs.msg

NAN = float("nan")
INF = float("inf")


def scan(stamp=1.3, beams=181, rng=INF, **kw):
    m = sensor_msgs.msg.LaserScan()
    m.header.frame_id = "laser"
    m.header.stamp.secs = int(stamp)
    m.header.stamp.nsecs = int(round((stamp - int(stamp)) * 1e9))
    m.angle_min = -math.pi / 2
    m.angle_max = math.pi / 2
    m.angle_increment = math.pi / (beams - 1) if beams > 1 else 0.0
    m.scan_time = 0.1
    m.range_min = 0.0
    m.range_max = 8.1
    m.ranges = [rng] * beams
    for k, v in kw.items():
        setattr(m, k, v)
    return m


def odom(stamp=1.3, x=0.5, y=0.0, yaw=math.pi / 2, u=0.4, w=0.6, **kw):
    m = nav_msgs.msg.Odometry()
    m.header.frame_id = "odom"
    m.child_frame_id = "base_link"
    m.header.stamp.secs = int(stamp)
    m.header.stamp.nsecs = int(round((stamp - int(stamp)) * 1e9))
    m.pose.pose.position.x = x
    m.pose.pose.position.y = y
    m.pose.pose.orientation.z = math.sin(yaw / 2)
    m.pose.pose.orientation.w = math.cos(yaw / 2)
    m.twist.twist.linear.x = u
    m.twist.twist.angular.z = w
    for k, v in kw.items():
        obj = m
        *path, last = k.split("__")
        for p in path:
            obj = getattr(obj, p)
        setattr(obj, last, v)
    return m


def wire(msg):
    if isinstance(msg, (bytes, bytearray)):
        return bytes(msg)
    b = io.BytesIO()
    msg.serialize(b)
    return b.getvalue()


def entry(s, o):
    sb, ob = wire(s), wire(o)
    return struct.pack("<I", len(sb)) + sb + ob


def seeds():
    near = [INF] * 181
    for i in range(80, 101):
        near[i] = 0.5  # a box 0.5 m ahead
    wall = [min(8.1, 1.0 / max(1e-3, abs(math.cos(math.pi / 180 * i)))) for i in range(181)]
    rep117 = [NAN, INF, -INF, 0.0, -1.0, 9.0, 0.05, 1.0] * 22 + [1.0] * 5
    yield "valid_free", scan(), odom()
    yield "valid_box_ahead", scan(ranges=near), odom()
    yield "valid_wall", scan(ranges=wall), odom()
    yield "valid_touching", scan(ranges=[0.01] * 181), odom()
    yield "rep117_values", scan(ranges=rep117), odom()
    yield "beams_361", scan(beams=361, ranges=[1.5] * 361), odom()
    yield "negative_increment", scan(angle_min=math.pi / 2, angle_max=-math.pi / 2,
                                     angle_increment=-math.pi / 180, ranges=near), odom()
    yield "scan_empty", scan(ranges=[]), odom()
    yield "scan_increment_zero", scan(angle_increment=0.0), odom()
    yield "scan_increment_nan", scan(angle_increment=NAN), odom()
    yield "scan_increment_inf", scan(angle_increment=INF), odom()
    yield "scan_count_mismatch", scan(ranges=[1.0] * 100), odom()
    yield "scan_range_limits_swapped", scan(range_min=8.1, range_max=0.1), odom()
    yield "scan_range_max_nan", scan(range_max=NAN), odom()
    yield "scan_intensities_length", scan(intensities=[1.0] * 7), odom()
    yield "scan_too_many_beams", scan(beams=10001, rng=2.0), odom()
    yield "scan_stamp_max", scan(stamp=4294967295.0), odom()
    yield "scan_stamp_zero", scan(stamp=0.0), odom()  # > 1 s back: the scan history starts over
    yield "scan_stamp_back", scan(stamp=0.9), odom()  # 0.3 s older than the last: rejected
    yield "odom_nan_x", scan(), odom(pose__pose__position__x=NAN)
    yield "odom_inf_twist", scan(), odom(u=INF)
    yield "odom_nan_omega", scan(), odom(w=NAN)
    yield "odom_zero_quaternion", scan(), odom(pose__pose__orientation__z=0.0,
                                               pose__pose__orientation__w=0.0)
    yield "odom_tilted_quaternion", scan(), odom(pose__pose__orientation__x=0.5)
    yield "odom_unnormalised_quaternion", scan(), odom(pose__pose__orientation__z=3.0,
                                                       pose__pose__orientation__w=2.0)
    yield "odom_jump", scan(), odom(x=50.0)
    yield "odom_huge_values", scan(), odom(x=1e300, y=-1e300, u=1e300, w=-1e300)
    yield "odom_stamp_max", scan(), odom(stamp=4294967295.999)
    yield "odom_stamp_zero", scan(), odom(stamp=0.0)
    yield "odom_stamp_back", scan(), odom(stamp=0.5)
    yield "odom_stamp_equal", scan(stamp=1.2), odom(stamp=1.2)
    yield "odom_fast", scan(), odom(u=2.2, w=8.0)
    yield "odom_reverse", scan(), odom(u=-0.6, w=-1.0, yaw=-math.pi / 2)
    # Arrays that claim more elements than the message holds (roscpp would allocate 4 GiB for
    # the first one): rejected before deserializing.
    head = struct.pack("<III", 0, 1, 0) + struct.pack("<I", 5) + b"laser"
    fields = struct.pack("<7f", -1.5, 1.5, 0.01, 0, 0.1, 0, 8.1)
    yield "claimed_2pow30_beams", head + fields + struct.pack("<I", 1 << 30) + b"\0" * 8, odom()
    yield "claimed_huge_frame_id", scan(), struct.pack("<III", 0, 1, 0) + struct.pack(
        "<I", 0xFFFFFFF0) + b"odom"
    yield "truncated_both", wire(scan())[:30], wire(odom())[:100]
    yield "only_odom", b"", odom()


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "corpus")
    os.makedirs(out, exist_ok=True)
    n = 0
    for name, s, o in seeds():
        with open(os.path.join(out, name), "wb") as f:
            f.write(entry(s, o))
        n += 1
    print(f"{n} seeds in {out}")


if __name__ == "__main__":
    main()

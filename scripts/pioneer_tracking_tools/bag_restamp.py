#!/usr/bin/env python3
"""Rewrite a bag's receipt times to its messages' header stamps.

Usage: bag_restamp.py IN.bag OUT.bag

A bag recorded from a fast-paced (lockstep or fast) simulation stores each message at the time
the recorder received it, which lags the simulation's clock; `rosbag play --clock` replays by
those receipt times, so odometry would arrive out of step with the clock. Messages with a header
are moved to their header stamp; /tf_static to the bag's start; others keep their time.
"""
import sys

import rosbag
import rospy


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    with rosbag.Bag(argv[2], "w") as out, rosbag.Bag(argv[1]) as inp:
        for topic, msg, t in inp.read_messages():
            stamp = getattr(getattr(msg, "header", None), "stamp", None)
            if stamp is not None:
                t = stamp if not stamp.is_zero() else rospy.Time(0, 1000)  # a bag time is > 0
            elif topic == "/tf_static":
                t = rospy.Time(0, 1000)
            out.write(topic, msg, t)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

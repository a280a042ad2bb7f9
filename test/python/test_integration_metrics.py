"""The integration check's analysis of the driver (pioneer_tracking_tools.integration_rosaria):
on a synthetic run whose robot follows the command of a known number of samples earlier, ramped
at a known acceleration and reported in mm/s and whole degrees per second, it reads that latency,
that ramp rate and that quantisation back."""
import math
import random
import types


def load():
    from pioneer_tracking_tools import integration_rosaria
    return integration_rosaria


class Stamp:
    def __init__(self, ns):
        self.ns = ns

    def to_nsec(self):
        return self.ns


def synthetic(latency, accel, rot_accel, n=600, period=0.1, seed=3):
    rng = random.Random(seed)
    cmds, pose, status = [], [], []
    u = w = 0.0
    for k in range(n):
        t_ns = int(round(k * period * 1e9))
        # the robot: the set-point of `latency` samples ago, rounded as the protocol sends it,
        # reached at most at the ramp rate
        cu, cw = cmds[k - latency] if k >= latency else (0.0, 0.0)
        cu = round(cu * 1000.0) / 1000.0
        cw = math.radians(round(math.degrees(cw)))
        u += max(-accel * period, min(accel * period, cu - u))
        w += max(-rot_accel * period, min(rot_accel * period, cw - w))
        u_rep = round(u * 1000.0) / 1000.0
        w_rep = math.radians(round(math.degrees(w)))
        pose.append((t_ns, 0.0, 0.0, 0.0, u_rep, w_rep))
        # the command answering this odometry: smooth most of the time, a jump now and then
        if k % 60 == 30:
            c = (rng.choice([0.0, 0.6]), rng.choice([-0.8, 0.8]))
        else:
            c = (0.3 + 0.2 * math.sin(0.05 * k), 0.5 * math.sin(0.03 * k))
        cmds.append(c)
        status.append(types.SimpleNamespace(header=types.SimpleNamespace(stamp=Stamp(t_ns)),
                                            mode="tracking", u_cmd=c[0], omega_cmd=c[1]))
    return pose, status


def test_reads_latency_ramp_and_quantisation_back():
    mod = load()
    for latency in (1, 3):
        pose, status = synthetic(latency, accel=2.5, rot_accel=5.0)
        f = mod.driver_facts(pose, status)
        assert f["latency_samples"] == latency
        ramp = f["ramp_rate_when_limited"]
        assert abs(ramp["u_up"]["median"] - 2.5) < 0.1
        assert abs(ramp["omega"]["median"] - 5.0) < 0.3
        assert f["twist_u_whole_mm_per_s_share"] == 1.0
        assert f["twist_omega_whole_deg_per_s_share"] == 1.0
        assert f["twist_omega_smallest_step_deg_per_s"] == 1.0


def test_without_a_ramp_the_latency_is_still_read():
    mod = load()
    for latency in (1, 2, 4):
        pose, status = synthetic(latency, accel=100.0, rot_accel=100.0)
        assert mod.driver_facts(pose, status)["latency_samples"] == latency

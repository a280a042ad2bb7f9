"""The statistics of the published tables."""
import math


def percentile(values, q):
    """The nearest-rank q-quantile (q in (0, 1]: 0.95 for p95); nan for no values."""
    v = sorted(values)
    if not v:
        return float("nan")
    return v[min(len(v) - 1, max(0, int(math.ceil(q * len(v))) - 1))]


def median(values):
    """The median (the mean of the middle two for an even count); nan for no values."""
    v = sorted(values)
    n = len(v)
    if not n:
        return float("nan")
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])

"""The statistics of every published table, in one place so that all tables mean the same by
"median" and "p95".

- percentile(values, q): the nearest-rank q-quantile, the smallest value with at least a share q
  of the values at or below it: sorted values v[ceil(q n) - 1] (with 20 seeds p95 is the 19th
  smallest; with 10, the largest). Never interpolated: every cell is a value that was measured.
- median(values): the middle value, the mean of the middle two for an even count.
- mean(values), rms(values): the arithmetic mean and the root mean square.

Every function takes any iterable of numbers, leaves nan values out (a metric that does not apply
to a run, e.g. a time of arrival of a run that never arrived) and returns nan when no value is
left (the table prints nan rather than failing).
"""
import math

NAN = float("nan")


def _numbers(values):
    """The values without nan (nan is the only value unequal to itself)."""
    return [x for x in values if x == x]


def percentile(values, q):
    """The nearest-rank q-quantile (q in (0, 1]: 0.95 for p95)."""
    v = sorted(_numbers(values))
    if not v:
        return NAN
    return v[min(len(v) - 1, max(0, int(math.ceil(q * len(v))) - 1))]


def median(values):
    """The median (the mean of the middle two for an even count)."""
    v = sorted(_numbers(values))
    n = len(v)
    if not n:
        return NAN
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def mean(values):
    """The arithmetic mean."""
    v = _numbers(values)
    return sum(v) / len(v) if v else NAN


def rms(values):
    """The root mean square."""
    v = _numbers(values)
    return math.sqrt(sum(x * x for x in v) / len(v)) if v else NAN

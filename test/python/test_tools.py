"""pytest for the tools' shared modules (scripts/pioneer_tracking_tools): the statistics every
published table uses, and the publishing of a generated block into its documentation file."""
import math

from pioneer_tracking_tools import stats


def test_percentile_is_the_nearest_rank():
    """p95 of 1..20 is the 19th smallest value, of 1..10 the largest; never interpolated."""
    twenty = list(range(20, 0, -1))  # unsorted on purpose
    assert stats.percentile(twenty, 0.95) == 19
    assert stats.percentile(twenty, 0.5) == 10
    assert stats.percentile(twenty, 1.0) == 20
    assert stats.percentile(twenty, 0.01) == 1
    assert stats.percentile(range(1, 11), 0.95) == 10
    assert stats.percentile(range(1, 11), 0.9) == 9
    assert stats.percentile([0.0, 1.0], 0.75) == 1.0  # a measured value, not 0.75
    thousand = range(1, 1001)
    assert stats.percentile(thousand, 0.99) == 990
    assert stats.percentile(thousand, 0.999) == 999


def test_median_mean_rms_by_hand():
    assert stats.median([3, 1, 2]) == 2
    assert stats.median([4, 1, 3, 2]) == 2.5  # the mean of the middle two
    assert stats.mean([1, 2, 6]) == 3
    assert stats.rms([3, -4]) == math.sqrt(12.5)


def test_nan_is_left_out_and_no_values_give_nan():
    nan = float("nan")
    assert stats.median([nan, 1.0, 3.0]) == 2.0
    assert stats.percentile([nan, 5.0], 0.95) == 5.0
    assert stats.mean([nan, 2.0, 4.0]) == 3.0
    for f in (stats.median, stats.mean, stats.rms):
        assert math.isnan(f([]))
        assert math.isnan(f([nan]))
    assert math.isnan(stats.percentile(iter([]), 0.95))

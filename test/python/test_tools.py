"""pytest for the tools' shared modules (scripts/pioneer_tracking_tools): the statistics every
published table uses, and the publishing of a generated block into its documentation file."""
import math
import os

import pytest

from pioneer_tracking_tools import blocks, stats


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


DOC = """# A page

Text before.

<!-- results:begin -->
old table
<!-- results:end -->

Text after, and another block:
<!-- latency:begin -->
kept
<!-- latency:end -->
"""


def test_a_block_is_replaced_between_its_markers_only(tmp_path):
    page = tmp_path / "page.md"
    page.write_text(DOC)
    md = tmp_path / "results.md"
    blocks.publish_table("| new | table |\n", str(md), "results", path=str(page))
    text = page.read_text()
    assert text == DOC.replace("old table", "| new | table |")
    assert md.read_text() == "| new | table |\n"  # the run's own copy
    blocks.replace_block("latency", "changed\n\n", str(page))  # trailing blank lines dropped
    assert "<!-- latency:begin -->\nchanged\n<!-- latency:end -->" in page.read_text()


def test_a_file_without_the_markers_is_refused_and_left_alone(tmp_path):
    page = tmp_path / "page.md"
    page.write_text(DOC)
    for name in ("faults", "episodes"):  # markers absent
        with pytest.raises(blocks.BlockError) as err:
            blocks.replace_block(name, "x", str(page))
        assert str(page) in str(err.value) and "<!-- %s:begin -->" % name in str(err.value)
    broken = tmp_path / "broken.md"
    broken.write_text("<!-- results:end -->\n<!-- results:begin -->\n")  # end before begin
    with pytest.raises(blocks.BlockError):
        blocks.replace_block("results", "x", str(broken))
    with pytest.raises(blocks.BlockError):
        blocks.replace_block("results", "x", str(tmp_path / "missing.md"))
    with pytest.raises(blocks.BlockError):
        blocks.block_file("no_such_block")
    assert page.read_text() == DOC
    assert broken.read_text() == "<!-- results:end -->\n<!-- results:begin -->\n"


def test_every_block_has_its_file_and_the_files_have_the_markers():
    """The mapping: the tables moved out of the README live in docs/ pages; the benchmark
    blocks in docs/benchmarks.md. Every mapped file that exists has the markers of its blocks."""
    files = blocks.BLOCK_FILES
    assert files["results"] == files["latency"] == "docs/results.md"
    assert files["avoidance"] == files["episodes"] == "docs/avoidance.md"
    assert files["faults"] == "docs/faults.md"
    assert all(f == "docs/benchmarks.md" for n, f in files.items() if n.startswith("bench_"))
    checked = 0
    for name in files:
        path = blocks.block_file(name)
        assert os.path.isabs(path) and not path.endswith("README.md")
        if os.path.exists(path):
            blocks.check_block(name)  # refuses (BlockError) when the markers are missing
            checked += 1
    assert checked >= 7  # at least the benchmark blocks

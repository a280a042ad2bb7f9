"""Publishing a generated table: the text between `<!-- NAME:begin -->` and `<!-- NAME:end -->`
of the documentation file that holds the block NAME.

BLOCK_FILES is the one place that says which file holds which block. A file without the block's
two markers is never guessed at or appended to: the publishing refuses with one line (BlockError).
"""
import os

from .runner import ROOT

# block name -> the file holding it, relative to the repository
BLOCK_FILES = {
    "results": "docs/results.md",
    "latency": "docs/results.md",
    "avoidance": "docs/avoidance.md",
    "episodes": "docs/avoidance.md",
    "faults": "docs/faults.md",
    "bench_tracking": "docs/benchmarks.md",
    "bench_nmpc": "docs/benchmarks.md",
    "bench_robustness": "docs/benchmarks.md",
    "bench_avoidance": "docs/benchmarks.md",
    "bench_speed": "docs/benchmarks.md",
    "bench_sim": "docs/benchmarks.md",
    "bench_ros": "docs/benchmarks.md",
    "soak:normal": "docs/soak.md",
    "soak:asan": "docs/soak.md",
}


class BlockError(SystemExit):
    """A block that cannot be published (no such block name, no file, or the file lacks the
    markers). A SystemExit: uncaught, the tool ends with this one line on stderr and exit status
    1, not a traceback; `except BlockError` catches it."""


def markers(name):
    """The two marker lines of the block NAME."""
    return "<!-- %s:begin -->" % name, "<!-- %s:end -->" % name


def block_file(name):
    """The absolute path of the file that holds the block NAME (BLOCK_FILES)."""
    if name not in BLOCK_FILES:
        raise BlockError("no documentation file holds a block named %r (known: %s)"
                         % (name, ", ".join(sorted(BLOCK_FILES))))
    return os.path.join(ROOT, BLOCK_FILES[name])


def check_block(name, path=None):
    """Refuses (BlockError) unless `path` (default: the block's file) has the begin marker of the
    block NAME and after it the end marker; returns the path and its text. Tools call it before
    their runs, so that a long run never ends in a refusal."""
    path = path or block_file(name)
    begin, end = markers(name)
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        raise BlockError("%s: cannot publish the block %r: %s" % (path, name, e.strerror))
    if begin not in text or end not in text.split(begin, 1)[1]:
        raise BlockError("%s has no %s ... %s block: not updated" % (path, begin, end))
    return path, text


def replace_block(name, body, path=None):
    """Replaces the text between the markers of the block NAME in `path` (default: the block's
    file, BLOCK_FILES) by `body`; refuses (BlockError) when the markers are missing."""
    path, text = check_block(name, path)
    begin, end = markers(name)
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    with open(path, "w") as f:
        f.write(head + begin + "\n" + body.rstrip("\n") + "\n" + end + tail)
    return path


def publish_table(text, md_path, block, update=True, path=None):
    """Writes `text` to md_path (the run's own copy), prints it, and when `update` replaces the
    block `block` (see replace_block)."""
    with open(md_path, "w") as f:
        f.write(text if text.endswith("\n") else text + "\n")
    print(text)
    if update:
        replace_block(block, text, path)

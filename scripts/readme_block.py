"""Replace a generated block of README.md: the text between `<!-- NAME:begin -->` and
`<!-- NAME:end -->` (the tables that results_table.py, avoidance.py and episodes.py write)."""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def replace(name, body, readme=os.path.join(ROOT, "README.md")):
    """True when the block was replaced; False (and a line on stderr) when its markers are
    missing."""
    begin, end = "<!-- %s:begin -->" % name, "<!-- %s:end -->" % name
    with open(readme) as f:
        text = f.read()
    if begin not in text or end not in text:
        print("%s has no %s ... %s block: not updated" % (readme, begin, end), file=sys.stderr)
        return False
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    with open(readme, "w") as f:
        f.write(head + begin + "\n" + body.rstrip("\n") + "\n" + end + tail)
    return True

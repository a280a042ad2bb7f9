"""Publishing a generated table: the block between `<!-- NAME:begin -->` and `<!-- NAME:end -->`
of a markdown file."""
import os
import sys

from .runner import ROOT


def publish_table(text, md_path, block, update=True, readme=os.path.join(ROOT, "README.md")):
    """Writes `text` to md_path, prints it, and (when `update`) replaces the block `block` of
    `readme`; returns False when the markers are missing (see replace_readme_block)."""
    with open(md_path, "w") as f:
        f.write(text if text.endswith("\n") else text + "\n")
    print(text)
    return replace_readme_block(block, text, readme) if update else True


def replace_readme_block(name, body, readme=os.path.join(ROOT, "README.md")):
    """Replaces the text between `<!-- NAME:begin -->` and `<!-- NAME:end -->`; False (and a line
    on stderr) when the markers are missing."""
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

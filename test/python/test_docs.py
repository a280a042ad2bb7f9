"""The user documentation stands alone: the README is a reference of at most 300 lines with
tracker_node's topics near the top, every relative link in README.md and docs/ resolves (file and
heading anchor, as GitHub makes anchors), and nothing points at design notes a clone does not have
or at issue numbers."""
import glob
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
README = os.path.join(ROOT, "README.md")


def doc_files():
    return [README] + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")))


def slug(heading):
    """GitHub's anchor of a heading: markup dropped, lower case, punctuation removed, spaces → -."""
    t = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", heading).replace("`", "").replace("*", "")
    t = re.sub(r"[^\w\- ]", "", t.strip().lower())
    return t.replace(" ", "-")


def anchors(path):
    out, seen, fence = set(), {}, False
    for line in open(path, encoding="utf-8"):
        if line.startswith("```"):
            fence = not fence
        m = None if fence else re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", line)
        if m:
            s = slug(m.group(2))
            n = seen.get(s, 0)
            seen[s] = n + 1
            out.add(s if n == 0 else "%s-%d" % (s, n))
    return out


def broken_links(path):
    text = re.sub(r"```.*?```", "", open(path, encoding="utf-8").read(), flags=re.S)
    bad = []
    for m in re.finditer(r"\]\(([^)\s]+)\)", text):
        link = m.group(1)
        if re.match(r"^[a-z]+:", link):
            continue
        file_part, _, anchor = link.partition("#")
        target = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part \
            else path
        if not os.path.exists(target):
            bad.append("%s: no file %s" % (os.path.relpath(path, ROOT), link))
        elif anchor and (not target.endswith(".md") or anchor not in anchors(target)):
            bad.append("%s: no heading for %s" % (os.path.relpath(path, ROOT), link))
    return bad


def test_slug_is_githubs():
    assert slug("Calibration in one command") == "calibration-in-one-command"
    assert slug("The tracker: `tracker_node` (and the nodelet)") == "the-tracker-tracker_node-and-the-nodelet"
    assert slug("Moving obstacles (Section 4.2–4.3, eqs. 20–21)") == "moving-obstacles-section-4243-eqs-2021"


def test_every_relative_link_resolves():
    bad = [b for f in doc_files() for b in broken_links(f)]
    assert not bad, "\n".join(bad)


def test_no_issue_numbers_or_design_notes_in_user_docs():
    bad = []
    for f in doc_files():
        for n, line in enumerate(open(f, encoding="utf-8"), 1):
            if re.search(r"\bissues? #?\d|\.\./shared", line, re.I):
                bad.append("%s:%d: %s" % (os.path.relpath(f, ROOT), n, line.strip()[:100]))
    assert not bad, "\n".join(bad)


def test_readme_is_a_reference_with_the_tracker_interface_first():
    lines = open(README, encoding="utf-8").read().split("\n")
    assert len(lines) <= 300, "README.md has %d lines" % len(lines)
    first = "\n".join(lines[:120])
    assert "### tracker_node" in first and "`RosAria/pose` (in)" in first and "`scan` (in)" in first

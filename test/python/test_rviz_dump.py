"""The headless RViz dump (scripts/rviz_dump.sh) writes a real picture of the run: not one
colour, and showing the desired path's colour (marker ns desired_path: RGB 0.1, 0.3, 0.9) and the
travelled path's (near black) in the render area."""
import os
import subprocess

import pytest
from PIL import Image

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WS = os.environ.get("PT_WS", os.path.join(ROOT, ".ws"))


@pytest.mark.skipif(not os.path.exists(os.path.join(WS, "devel", "setup.bash")),
                    reason="the package is not built (run scripts/build.sh)")
def test_dump_shows_the_paths(tmp_path):
    out = tmp_path / "dump"
    p = subprocess.run(["bash", os.path.join(ROOT, "scripts", "rviz_dump.sh"), "circle", str(out)],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, timeout=240)
    assert p.returncode == 0, p.stdout[-3000:]
    png = out / "rviz_end.png"
    assert png.exists(), p.stdout[-3000:]
    img = Image.open(png).convert("RGB")
    w, h = img.size
    render = img.crop((int(0.32 * w), int(0.1 * h), w - 20, h - 40))  # right of the panel
    colours = render.getcolors(maxcolors=1 << 20)
    assert colours is not None and len(colours) > 10  # not a single colour
    blue = sum(n for n, (r, g, b) in colours if b > 150 and r < 90 and g < 130)
    dark = sum(n for n, (r, g, b) in colours if r < 60 and g < 60 and b < 60)
    assert blue > 200, "no desired-path pixels"
    assert dark > 200, "no travelled-path pixels"
    # The run behind it finished and left its summary.
    assert (out / "run" / "summary.json").exists()


def test_says_what_is_missing(tmp_path):
    # The tool check, with one tool that no machine has.
    env = dict(os.environ, PT_RVIZ_DUMP_TOOLS="rviz xvfb-run-that-is-not-installed")
    p = subprocess.run(["/bin/bash", os.path.join(ROOT, "scripts", "rviz_dump.sh"), "circle",
                        str(tmp_path)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, env=env)
    assert p.returncode == 2
    assert "missing xvfb-run-that-is-not-installed" in p.stderr

"""The walkthrough example runs end to end and prints the facts it promises (so it cannot rot)."""

from __future__ import annotations

import os
import pathlib
import re
import subprocess
import sys

WALKTHROUGH = pathlib.Path(__file__).resolve().parents[1] / "examples" / "walkthrough.py"


def test_walkthrough_runs_and_prints_its_findings(tmp_path):
    # from another directory and without PYTHONPATH: the script must find the package itself
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    proc = subprocess.run([sys.executable, str(WALKTHROUGH)], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    out = proc.stdout
    for section in ("Section 2", "Section 3", "Section 4", "Section 5", "Section 6", "Section 7"):
        assert section in out
    assert re.search(r"^mean velocity = 0\.1903\d per unit time$", out, re.M)
    assert re.search(r"^claim stmt:eig-PPT: misprint ", out, re.M)  # the printed spectrum is wrong (Section 7)
    assert re.search(r"^claim prop:incomp: holds ", out, re.M)
    assert re.search(r"hyp:A4 fails", out)  # ex:resonance's bounded friction
    assert re.search(r"spectral radius rho = 0\.36\d+ < 1", out)
    assert "d/dt z1 = -v1 + v2" in out

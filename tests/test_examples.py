"""The user scripts in experiments/examples/ run as a user would run them."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow  # trains policies: deselect with -m 'not slow'

ROOT = Path(__file__).resolve().parents[1]


def test_ppo_amp_walk_example_runs_and_reports_the_style_reward(tmp_path):
    script = ROOT / "experiments" / "examples" / "ppo_amp_walk.py"
    assert len(script.read_text().splitlines()) <= 40  # the bound on the public-API script
    proc = subprocess.run([sys.executable, str(script), "--frames", "2048", "--robots", "16"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=300, env={**os.environ, "RL_WARNINGS": "False"})
    assert proc.returncode == 0, proc.stderr[-3000:]
    lines = [line for line in proc.stdout.splitlines() if "style" in line]
    assert len(lines) == 2048 // (16 * 32)
    styles = [float(line.split("style")[1].split()[0]) for line in lines]
    assert all(0.0 <= s <= 1.0 for s in styles)
    assert list(tmp_path.iterdir()) == []  # writes nothing

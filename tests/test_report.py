"""bezlab-report: a hand-built sweep (one complete run, one unfinished, one dead) and a real
3-job bezlab-train multirun reported end to end."""

from __future__ import annotations

import csv
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from bezlab.report import main, natural_key, write_report

PNG = b"\x89PNG\r\n\x1a\n"
BIN = Path(sys.executable).parent


def write_run(run: Path, config: str = "", overrides: list[str] = (), final: bool | None = None,
              frames: int = 0, returns: list[float] = (), evals: dict | None = None) -> None:
    (run / ".hydra").mkdir(parents=True)
    (run / ".hydra" / "config.yaml").write_text(config or "seed: 0\n")
    (run / ".hydra" / "overrides.yaml").write_text("".join(f"- {o}\n" for o in overrides) or "[]\n")
    if final is not None:
        torch.save({"frames": frames, "iteration": frames // 256, "final": final, "config": {}},
                   run / "checkpoint.pt")
    scalars = run / "train" / "scalars"
    (scalars / "episode").mkdir(parents=True)
    steps = [256 * (i + 1) for i in range(len(returns))]
    (scalars / "episode" / "return.csv").write_text("".join(f"{s},{r}\n" for s, r in zip(steps, returns)))
    (scalars / "minutes.csv").write_text("".join(f"{s},{s / 1e4}\n" for s in steps))
    if evals is not None:
        (run / "eval.json").write_text(json.dumps({"task": "walk", **evals}))


def fake_sweep(root: Path) -> None:
    """Job 0 is kick_10 (complete), job 1 kick_2 (killed mid-run), job 2 died before anything."""
    root.mkdir()
    (root / "multirun.yaml").write_text("hydra: {}\n")
    config = ("experiment:\n  name: kick_10\n  parent: kick_2\n"
              "  change: 'ball | closer'\n  note: from the table\nseed: 0\n")
    write_run(root / "0", config, ["+experiment/kick=kick_10", "frames=1024"], final=True, frames=1024,
              returns=[1.0, 2.0, 3.5, 4.25], evals={"kick_velocity": 1.5, "fell_of_10": 2})
    write_run(root / "1", "", ["+experiment/kick=kick_2", "frames=1024"], final=False, frames=512,
              returns=[0.5, 1.5])
    (root / "2").mkdir()


def md_rows(text: str, table: int = 0) -> list[list[str]]:
    """The cells of the `table`-th markdown table in text (header and rule left out)."""
    tables, current = [], None
    for ln in text.splitlines():
        if ln.startswith("|"):
            current = current if current is not None else tables.append([]) or tables[-1]
            current.append(ln)
        else:
            current = None
    return [[c.strip() for c in ln.strip("|").split(" | ")] for ln in tables[table][2:]]


def test_natural_sort_key():
    assert sorted(["kick_10", "kick_2", "kick_1"], key=natural_key) == ["kick_1", "kick_2", "kick_10"]


def test_report_of_a_hand_built_sweep(tmp_path, capsys):
    sweep = tmp_path / "sweep"
    fake_sweep(sweep)
    main([f"path={sweep}", f"out={tmp_path / 'out'}"])
    printed = capsys.readouterr().out
    md = (tmp_path / "out" / "report.md").read_text()
    assert str(sweep.resolve()) in md.splitlines()[0]
    assert md.splitlines()[2] == f"Regenerate: `bezlab-report path={sweep} out={tmp_path / 'out'}`"
    assert "| experiment | change | status | return | kick_velocity | fell_of_10 | frames | minutes |" in md
    rows = md_rows(md)
    assert rows == md_rows(printed)
    assert [r[0] for r in rows] == ["kick_2", "kick_10", "2"]  # experiment number, then the dead job
    assert rows[0][2] == "incomplete: checkpoint not final (iteration 2)"
    assert rows[0][3] == "1.500" and rows[0][-2] == "512"
    assert rows[1] == ["kick_10", "ball \\| closer", "ok", "4.250", "1.500", "2", "1024", "0.102"]
    assert rows[2][2] == "failed: no checkpoint" and rows[2][3] == ""

    with open(tmp_path / "out" / "report.csv") as f:
        table = list(csv.DictReader(f))
    assert [(r["run"], r["experiment"], r["status"]) for r in table] == [
        ("1", "kick_2", rows[0][2]), ("0", "kick_10", "ok"), ("2", "2", "failed: no checkpoint")]
    assert float(table[1]["return"]) == 4.25 and table[1]["change"] == "ball | closer"
    assert table[1]["note"] == "from the table" and table[1]["kick_velocity"] == "1.5"
    assert (tmp_path / "out" / "curves.png").read_bytes()[:8] == PNG


def test_report_takes_key_value_arguments(tmp_path, capsys):
    """bezlab-report path=... name=... against=...: the files are named, the deltas taken against
    the other sweep, and the Regenerate line is the same command (quoted where it must be)."""
    sweep, other = tmp_path / "a sweep", tmp_path / "other"
    fake_sweep(sweep)
    fake_sweep(other)
    main([f"path={sweep}", "name=kick_sweep", f"against={other}"])
    capsys.readouterr()
    md = (sweep / "kick_sweep.md").read_text()
    assert md.splitlines()[2] == f"Regenerate: `bezlab-report 'path={sweep}' name=kick_sweep against={other}`"
    assert f"## Experiments compared with {other.resolve()}" in md
    assert (sweep / "kick_sweep.csv").exists() and (sweep / "kick_sweep_curves.png").exists()
    main([f"path={other}", "name=2024"])  # a name that YAML would read as a number stays as written
    assert (other / "2024.md").exists() and (other / "2024_curves.png").exists()


def test_report_bad_arguments_name_the_keys(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["--help"])
    assert exit_.value.code == 0
    text = capsys.readouterr().out
    assert text.startswith("usage: bezlab-report key=value")
    assert all(f"\n  {key} " in text for key in ("path", "out", "name", "against"))
    keys = "path, out, name, against"
    (tmp_path / "file").write_text("")
    for argv, message in [
        ([], f"path=<a multirun dir, a run dir, or a folder of runs> is required (keys: {keys})"),
        ([str(tmp_path)], f"arguments are key=value, got {str(tmp_path)!r}; options: {keys}"),
        ([f"path={tmp_path}", "--out", "x"], f"arguments are key=value, got '--out'; options: {keys}"),
        ([f"path={tmp_path}", "outdir=x"], f"unknown option 'outdir'; options: {keys}"),
        ([f"path={tmp_path}", "task.x=1"], f"unknown option 'task.x'; options: {keys}"),
        ([f"path={tmp_path / 'nope'}"], f"path={tmp_path / 'nope'}: no such directory"),
        ([f"path={tmp_path / 'file'}"], f"path={tmp_path / 'file'}: not a directory"),
        ([f"path={tmp_path}", f"against={tmp_path / 'nope'}"], f"against={tmp_path / 'nope'}: no such directory"),
    ]:
        with pytest.raises(SystemExit, match=re.escape(f"bezlab-report: {message}")):
            main(argv)


def test_single_run_with_a_broken_checkpoint_and_no_eval(tmp_path):
    write_run(tmp_path / "run", overrides=["algo.lr=1e-4"], returns=[1.0])
    (tmp_path / "run" / "checkpoint.pt").write_bytes(b"not a checkpoint")
    rows, _ = write_report(tmp_path / "run")
    assert [(r["experiment"], r["status"]) for r in rows] == [
        ("algo.lr=1e-4", "failed: unreadable checkpoint (not a readable torch checkpoint: not a zip archive "
                         "from torch.save)")]
    torch.save({"frames": 256, "iteration": 1, "final": True}, tmp_path / "run" / "checkpoint.pt")
    rows, _ = write_report(tmp_path, tmp_path / "out")  # a folder holding the run
    assert rows[0]["status"] == "no eval" and rows[0]["frames"] == 256
    assert (tmp_path / "out" / "curves.png").read_bytes()[:8] == PNG


def test_report_of_a_real_tiny_multirun(tmp_path):
    """bezlab-train -m over three experiments, then bezlab-report over the sweep (about 20 s)."""
    sweep = tmp_path / "sweep"
    env = {**os.environ, "HYDRA_FULL_ERROR": "1", "RL_WARNINGS": "False"}
    train = [str(BIN / "bezlab-train"), "-m", "+experiment/walk=walk_1,walk_2,walk_3", "num_envs=8", "frames=1024",
             "algo.horizon=16", "algo.minibatch=128", "algo.hidden=[16,16]", "eval.episodes=2",
             "record.steps=0", "task.episode_length_s=0.5", f"hydra.sweep.dir={sweep}"]
    proc = subprocess.run(train, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-4000:]
    proc = subprocess.run([str(BIN / "bezlab-report"), f"path={sweep}"], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr[-4000:]

    md = (sweep / "report.md").read_text()
    header = next(ln for ln in md.splitlines() if ln.startswith("| experiment"))
    columns = [c.strip() for c in header.strip("|").split(" | ")]
    rows = [dict(zip(columns, r)) for r in md_rows(md)]
    assert [r["experiment"] for r in rows] == ["walk_1", "walk_2", "walk_3"]
    assert rows[2]["change"].startswith("1 velocity forward and change win state bounds")
    for row in rows:
        assert row["status"] == "ok" and row["frames"] == "1024"
        assert float(row["return"]) == float(row["return"])  # a number, not nan or empty
        assert "velocity_straight_m_s" in row and row["fell_of_2"] in {"0", "1", "2"}
    assert md_rows(proc.stdout) == md_rows(md)
    assert (sweep / "curves.png").read_bytes()[:8] == PNG and (sweep / "report.csv").exists()


def test_a_failed_run_says_why_from_its_log(tmp_path):
    from bezlab.report import read_run

    run = tmp_path / "run"
    (run / ".hydra").mkdir(parents=True)
    (run / "train.log").write_text("[2026-12-15 08:00:00,000][bezlab.train][INFO] - run ...\n"
                                   "[2026-12-15 08:00:01,000][bezlab.train][ERROR] - training stopped: "
                                   "ValueError: algo.horizon must be an integer >= 1, got 0\n")
    assert read_run(run)["status"] == "failed: ValueError: algo.horizon must be an integer >= 1, got 0"

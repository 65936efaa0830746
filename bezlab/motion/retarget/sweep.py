"""Run bezlab-retarget over every DeepMimic clip of pybullet_data and tabulate what became of each:

    python -m bezlab.motion.retarget.sweep [out_dir] [robot=thesis_pd] [timeout=120]

Each clip runs in its own `bezlab-retarget` process (so that a runaway one is killed at `timeout`
seconds and cannot take the others down); the table (markdown) gives written / refused / has
problems / timed out, the reason (the refusal or the validator's first problems), the seconds it
took, and for the clip written (or the best attempt refused) the flight time, the highest foot
clearance and the largest move of a joint between two frames (a flip would show there). docs/retarget.md holds
the table of the last sweep."""

from __future__ import annotations

import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from bezlab.motion.retarget import sources as S


def retarget_one(source: Path, out: Path, timeout: float, extra: list[str]) -> dict:
    """One bezlab-retarget run in a subprocess: its outcome, reason and wall seconds."""
    cmd = [sys.executable, "-c", "from bezlab.cli import retarget_main; raise SystemExit(retarget_main())",
           f"source={source}", "format=deepmimic", f"out={out}", *extra]
    t = time.monotonic()
    try:
        run = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, check=False)
    except subprocess.TimeoutExpired:
        return {"clip": source.stem, "outcome": "timed out", "reason": f"over {timeout:g} s",
                "seconds": round(time.monotonic() - t, 1)}
    text = run.stdout + run.stderr
    seconds = round(time.monotonic() - t, 1)
    refused = re.search(r"^refused: (.*)$", text, re.MULTILINE)
    problems = re.findall(r"^  - (.*)$", text, re.MULTILINE)
    if out.exists():
        outcome, reason = "written", "validator: no problems"
    elif refused:
        outcome, reason = "refused", refused.group(1)
    elif problems:
        outcome, reason = "refused (validator)", "; ".join(problems[:2]) + (
            f" (+{len(problems) - 2} more)" if len(problems) > 2 else "")
    else:
        outcome, reason = f"error (exit {run.returncode})", text.strip().splitlines()[-1] if text.strip() else ""
    row = {"clip": source.stem, "outcome": outcome, "reason": reason, "seconds": seconds}
    air = re.search(r'"airborne_s": ([\d.]+)', text)
    clear = re.search(r'"max_foot_clearance_m": ([\d.]+)', text)
    if air and clear:
        row["airborne_s"], row["foot_clearance_mm"] = float(air.group(1)), round(1000 * float(clear.group(1)), 1)
    step = re.search(r'"max_joint_step_rad": ([\d.]+), "max_joint_step_joint": "(\w+)"', text)
    if step:
        row["max_step"] = f"{float(step.group(1)):.2f} ({step.group(2)})"
    return row


def markdown(rows: list[dict]) -> str:
    """The sweep as a markdown table."""
    lines = ["| clip | outcome | seconds | airborne s | max foot clearance mm | largest joint step rad | reason |",
             "|---|---|---:|---:|---:|---|---|"]
    for r in rows:
        reason = r["reason"].replace("|", "/")
        lines.append(f"| {r['clip']} | {r['outcome']} | {r['seconds']} | {r.get('airborne_s', '')} | "
                     f"{r.get('foot_clearance_mm', '')} | {r.get('max_step', '')} | {reason} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Sweep every DeepMimic clip; print the markdown table."""
    argv = sys.argv[1:] if argv is None else argv
    keys = dict(a.split("=", 1) for a in argv if "=" in a)
    timeout = float(keys.pop("timeout", 120))
    extra = [f"{k}={v}" for k, v in keys.items()]
    out_dir = Path(next((a for a in argv if "=" not in a), tempfile.mkdtemp(prefix="bezlab-sweep-")))
    clips = [c for c in S.list_deepmimic_clips() if c.stem.startswith("humanoid3d_")]
    if not clips:
        print("no pybullet_data found (pip install -e '.[retarget]' installs pybullet)")
        return 1
    rows = []
    for c in clips:
        rows.append(retarget_one(c, out_dir / f"{c.stem.removeprefix('humanoid3d_')}.npz", timeout, extra))
        print(f"{rows[-1]['clip']}: {rows[-1]['outcome']} in {rows[-1]['seconds']} s", file=sys.stderr, flush=True)
    print(markdown(rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""bezlab-report: one table (and one plot) over the runs of a Hydra sweep.

    bezlab-report path=multirun/2026-12-13/10-00-00            # report.md, report.csv, curves.png there
    bezlab-report path=outputs/2026-12-13/10-00-00 out=/tmp    # a single run, or a folder of runs
    bezlab-report path=sweeps/kick out=experiments/results name=kick_sweep   # kick_sweep.md, .csv, _curves.png
    bezlab-report path=sweeps/kick_lowfriction against=sweeps/kick          # deltas against another sweep

A row per run: its experiment (the `experiment.name` of its config, else its overrides), the
experiment's change, a status ("ok", or why not), the last episode return, the task's metrics
from eval.json, frames and minutes. A broken or unfinished run is a row that says so.
"""

from __future__ import annotations

import csv
import json
import re
import shlex
import sys
from datetime import datetime
from pathlib import Path

from bezlab.training.sweep import EXPERIMENT  # +experiment/<family>=<name>
from bezlab.cli import parse_keys

FIXED = ["experiment", "change", "status", "return"]
# The command line: key=value, like every bezlab entry point (bezlab.cli.parse_keys).
KEYS = {"path": None, "out": None, "name": "report", "against": None}
HELP = {"path": "a multirun dir, a run dir, or a folder of runs (required)",
        "out": "where to write (default: path)",
        "name": "file names: <name>.md, <name>.csv, <name>_curves.png",
        "against": "another sweep: deltas against its run of the same experiment, not the parent"}


def find_runs(root: Path) -> list[Path]:
    """Run directories under root: those with a .hydra/ folder or a checkpoint, and every
    numbered job folder of a multirun (a job that died early is still a row)."""
    if (root / ".hydra").is_dir() or (root / "checkpoint.pt").exists():
        return [root]
    runs = []
    multirun = (root / "multirun.yaml").exists()
    for child in sorted(p for p in root.iterdir() if p.is_dir() and not p.name.startswith(".")):
        found = find_runs(child)
        runs += found or ([child] if multirun else [])
    return runs


def read_scalar(run: Path, name: str) -> list[tuple[float, float]]:
    """(step, value) rows of TorchRL's CSVLogger file <run>/train/scalars/<name>.csv."""
    path = run / "train" / "scalars" / f"{name}.csv"
    rows = []
    if path.exists():
        for line in path.read_text().splitlines():
            try:
                step, value = line.split(",")
                rows.append((float(step), float(value)))
            except ValueError:
                continue  # a half-written last line of a killed run
    return rows


def load_yaml(path: Path):
    from omegaconf import OmegaConf

    try:
        return OmegaConf.to_container(OmegaConf.load(path), resolve=False)
    except Exception:
        return None


def load_checkpoint(path: Path) -> tuple[dict | None, str | None]:
    """(checkpoint dict, None) or (None, why it could not be read)."""
    if not path.exists():
        return None, "failed: no checkpoint"
    from bezlab.training import checkpoint

    try:  # weights_only: a crafted checkpoint is refused, never run
        return checkpoint.load(path), None
    except ValueError as err:
        reason = str(err).replace(f"{path} is ", "", 1)
        return None, f"failed: unreadable checkpoint ({reason[:160]})"


def last_error(run: Path) -> str | None:
    """Why a run stopped, from its train.log (bezlab-train logs "training stopped: ..." there)."""
    log = run / "train.log"
    if not log.exists():
        return None
    lines = [line for line in log.read_text(errors="replace").splitlines() if "training stopped:" in line]
    return lines[-1].split("training stopped:", 1)[1].strip()[:200] if lines else None


def read_run(run: Path) -> dict:
    """One run's row: experiment, change, note, status, return, metrics, frames, minutes."""
    ckpt, status = load_checkpoint(run / "checkpoint.pt")
    error = last_error(run)
    if error and not (ckpt or {}).get("final", False):  # the run's own reason, not "no checkpoint"
        status = f"failed: {error}"
    cfg = load_yaml(run / ".hydra" / "config.yaml") or (ckpt or {}).get("config") or {}
    overrides = load_yaml(run / ".hydra" / "overrides.yaml") or []
    exp = cfg.get("experiment") if isinstance(cfg, dict) else None
    if isinstance(exp, dict) and isinstance(exp.get("experiment"), dict):
        exp = exp["experiment"]  # an experiment file without `# @package _global_`
    exp = exp if isinstance(exp, dict) else {}
    chosen = [o.split("=", 1)[1] for o in overrides if EXPERIMENT.match(o)]
    metrics = {}
    if status is None and not ckpt.get("final", False):
        status = f"incomplete: checkpoint not final (iteration {ckpt.get('iteration', '?')})"
    if (run / "eval.json").exists():
        try:
            metrics = {k: v for k, v in json.loads((run / "eval.json").read_text()).items() if k != "task"}
        except (ValueError, AttributeError):
            status = status or "failed: unreadable eval.json"
    elif status is None:
        status = "no eval"
    returns, frames = read_scalar(run, "episode/return"), read_scalar(run, "frames")
    minutes = read_scalar(run, "minutes")
    return {
        "name": exp.get("name") or (chosen[0] if chosen else None), "overrides": overrides,
        "change": exp.get("change", ""), "note": exp.get("note", ""), "status": status or "ok",
        "parent": exp.get("parent"), "claim": exp.get("claim") or "", "task": (cfg.get("task") or {}).get("name")
        if isinstance(cfg, dict) and isinstance(cfg.get("task"), dict) else None,
        "return": returns[-1][1] if returns else None, "metrics": metrics,
        "frames": int(ckpt["frames"]) if ckpt and "frames" in ckpt else (int(frames[-1][1]) if frames else None),
        "minutes": minutes[-1][1] if minutes else None, "curve": returns,
    }


def natural_key(text: str) -> list:
    """'kick_2' before 'kick_10': digit runs compare as numbers."""
    return [int(t) if t.isdigit() else t.lower() for t in re.split(r"(\d+)", text)]


def collect(root: Path) -> tuple[list[dict], list[str]]:
    """The sorted rows of every run under root, and the overrides all runs share."""
    rows = []
    for run in find_runs(root):
        row = read_run(run)
        row["run"] = str(run.relative_to(root)) if run != root else run.name
        rows.append(row)
    lists = [r["overrides"] for r in rows if r["overrides"]]
    shared = [o for o in lists[0] if all(o in other for other in lists)] if len(lists) > 1 else []
    for row in rows:  # the name, plus what sets this run apart from the others (e.g. seed=1)
        own = [o for o in row["overrides"] if o not in shared and not EXPERIMENT.match(o)]
        parts = ([row["name"]] if row["name"] else []) + own
        row["experiment"] = " ".join(parts) or row["run"]
    job = [int(r["run"]) if r["run"].isdigit() else 0 for r in rows]
    order = sorted(range(len(rows)), key=lambda i: (0, natural_key(rows[i]["experiment"]), job[i])
                   if rows[i]["name"] else (1, [], job[i]))
    return [rows[i] for i in order], shared


def table_columns(rows: list[dict]) -> list[str]:
    metric_keys = list(dict.fromkeys(k for r in rows for k in r["metrics"]))
    return FIXED + metric_keys + ["frames", "minutes"]


def cell(row: dict, key: str):
    return row["metrics"].get(key) if key in row["metrics"] else row.get(key)


def markdown(rows: list[dict], columns: list[str]) -> str:
    def show(value) -> str:
        if value is None:
            return ""
        if isinstance(value, float):
            return f"{value:.3f}"
        return str(value).replace("|", "\\|").replace("\n", " ")

    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(show(cell(r, c)) for c in columns) + " |" for r in rows]
    return "\n".join(lines)


def plot_curves(rows: list[dict], path: Path) -> None:
    """episode/return against frames, every run with data on one axes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 5))
    drawn = [r for r in rows if r["curve"]]
    for row in drawn:
        steps, values = zip(*row["curve"])
        ax.plot(steps, values, marker="." if len(steps) < 20 else None, label=row["experiment"])
    if drawn:
        ax.legend(fontsize="small")
    else:
        ax.text(0.5, 0.5, "no episode/return data", ha="center", va="center", transform=ax.transAxes)
    ax.set(xlabel="frames", ylabel="episode return", title="episode/return")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def write_report(root: Path, out: Path | None = None, name: str = "report",
                 against: Path | None = None) -> tuple[list[dict], str]:
    """<name>.md, <name>.csv and the curves PNG for the runs under root (into out, else root);
    `against`: another sweep whose experiments the deltas are taken against."""
    from bezlab.compare import RULE, Comparison

    root = Path(root)
    out = Path(out) if out else root
    out.mkdir(parents=True, exist_ok=True)
    rows, shared = collect(root)
    if not rows:
        raise SystemExit(f"bezlab-report: no runs under {root}")
    comparison = Comparison(rows, collect(Path(against))[0] if against is not None else None)
    columns = table_columns(rows)
    table = markdown(rows, columns)
    task = next((r["task"] for r in rows if r.get("task")), None)
    ok = sum(r["status"] == "ok" for r in rows)
    curves = "curves.png" if name == "report" else f"{name}_curves.png"
    command = " ".join(["bezlab-report", *map(shlex.quote, [
        f"path={root}", *([f"out={out}"] if out != root else []), *([f"name={name}"] if name != "report" else []),
        *([f"against={against}"] if against is not None else [])])])
    header = [f"# bezlab report: {root.resolve()}", "", f"Regenerate: `{command}`", "",
              f"{datetime.now():%Y-%m-%d %H:%M}: {len(rows)} runs, {ok} ok. Curves: `{curves}`."]
    if shared:
        header.append("All runs: " + " ".join(f"`{o}`" for o in shared))
    compared = ["", "## Experiments compared" + (f" with {Path(against).resolve()}" if against else ""), "",
                RULE, "", comparison.table(task)]
    (out / f"{name}.md").write_text("\n".join(header) + "\n\n## Runs\n\n" + table + "\n" + "\n".join(compared) + "\n")
    with open(out / f"{name}.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["run", *columns, "note", "claim", "agreement", "overrides"])
        for r in rows:
            values = [cell(r, c) for c in columns]
            writer.writerow([r["run"], *("" if v is None else v for v in values), r["note"], r["claim"],
                             comparison.verdict_of(r), " ".join(r["overrides"])])
    plot_curves(rows, out / curves)
    return rows, table


def main(argv: list[str] | None = None) -> None:
    opts, _ = parse_keys(sys.argv[1:] if argv is None else argv, KEYS, "bezlab-report", doc=__doc__, helps=HELP,
                         kinds=dict.fromkeys(KEYS, str))
    if opts["path"] is None:
        raise SystemExit("bezlab-report: path=<a multirun dir, a run dir, or a folder of runs> is required "
                         f"(keys: {', '.join(KEYS)})")
    for key in ("path", "against"):
        if opts[key] is not None and not Path(opts[key]).is_dir():
            why = "not a directory" if Path(opts[key]).exists() else "no such directory"
            raise SystemExit(f"bezlab-report: {key}={opts[key]}: {why}")
    path, name = Path(opts["path"]), opts["name"]
    out = Path(opts["out"]) if opts["out"] is not None else None
    against = Path(opts["against"]) if opts["against"] is not None else None
    rows, table = write_report(path, out, name, against)
    print(table)
    out = out or path
    print(f"\nwrote {out / (name + '.md')}, {out / (name + '.csv')}")


if __name__ == "__main__":
    main()

"""Experiments of a sweep compared: seeds averaged, deltas against the parent experiment (or
the same experiment in another sweep), significance against the seed spread, and the thesis's
note checked where it makes a claim.

The rule, written above every comparison table:
- An experiment's value is the mean over its seeds; its spread is max - min over its seeds.
  A difference is significant when it is larger than the spread of both sides (an experiment
  run with one seed borrows the sweep's median spread of that metric; with no experiment of
  two seeds there is no spread and nothing is significant).
- A claim is `experiment.claim` in the experiment's config, e.g. "kick_velocity_m_s lower,
  pitch_deg lower" against its parent, or "accuracy_of_10 highest" against every experiment
  of the sweep. It **agrees** when every stated direction holds significantly, **disagrees**
  when any is significantly the other way, is **not significant** otherwise (with the way the
  differences lean: the stated direction, the other, or mixed), and **not comparable** when
  the runs it needs are missing or failed.
"""

from __future__ import annotations

import statistics

DIRECTIONS = {"higher": 1, "lower": -1, "highest": 1, "lowest": -1}
RULE = __doc__.split("The rule, written above every comparison table:\n", 1)[1].strip()
KEY_METRICS = {  # the metrics a comparison shows, where the eval has them ("_of_" counts: any N attempts)
    "kick": ["kick_velocity_m_s", "accuracy_of_", "fell_of_", "pitch_deg"],
    "walk": ["velocity_straight_m_s", "velocity_random_m_s", "fell_of_", "pitch_deg"],
}


def key_metrics(task: str | None, names: set[str]) -> list[str]:
    """The task's key metrics among `names`; a count `x_of_` matches `x_of_<N>` for any N."""
    found = []
    for key in KEY_METRICS.get(task or "", []):
        found += sorted(n for n in names if n.startswith(key) and n[len(key):].isdigit()) if key.endswith("_of_") \
            else [key] * (key in names)
    return found


def parse_claim(text: str | None) -> list[tuple[str, str]]:
    """"a lower, b highest" -> [("a", "lower"), ("b", "highest")]; a bad word is a ValueError."""
    out = []
    for part in (text or "").split(","):
        if not part.strip():
            continue
        words = part.split()
        if len(words) != 2 or words[1] not in DIRECTIONS:
            raise ValueError(f"claim {part.strip()!r}: write '<metric> <{'|'.join(DIRECTIONS)}>'")
        out.append((words[0], words[1]))
    return out


def experiments(rows: list[dict]) -> dict[str, dict]:
    """name -> {"runs", "ok" (runs with metrics), "mean", "spread", "parent", "claim", ...}."""
    out: dict[str, dict] = {}
    for row in rows:
        name = row.get("name") or row["experiment"]
        exp = out.setdefault(name, {"name": name, "runs": [], "change": row["change"], "note": row["note"],
                                    "parent": row.get("parent"), "claim": row.get("claim") or ""})
        exp["runs"].append(row)
    for exp in out.values():
        exp["ok"] = [r for r in exp["runs"] if r["status"] == "ok" and r["metrics"]]
        keys = {k for r in exp["ok"] for k, v in r["metrics"].items() if isinstance(v, (int, float))}
        values = {k: [float(r["metrics"][k]) for r in exp["ok"] if isinstance(r["metrics"].get(k), (int, float))]
                  for k in keys}
        exp["mean"] = {k: sum(v) / len(v) for k, v in values.items() if v}
        exp["spread"] = {k: max(v) - min(v) for k, v in values.items() if len(v) >= 2}
    return out


def pooled_spread(exps: dict[str, dict]) -> dict[str, float]:
    """Per metric, the median seed spread over the experiments run with two seeds or more."""
    by_metric: dict[str, list[float]] = {}
    for exp in exps.values():
        for k, v in exp["spread"].items():
            by_metric.setdefault(k, []).append(v)
    return {k: statistics.median(v) for k, v in by_metric.items()}


def delta(a: dict, b: dict, metric: str, pooled: dict[str, float]) -> tuple[float, bool] | None:
    """(a - b, significant) for one metric of two experiments; None if either lacks it."""
    if metric not in a["mean"] or metric not in b["mean"]:
        return None
    d = a["mean"][metric] - b["mean"][metric]
    noise = [side["spread"].get(metric, pooled.get(metric)) for side in (a, b)]
    return d, all(n is not None for n in noise) and abs(d) > max(noise)


def reference_of(exp: dict, exps: dict[str, dict], against: dict[str, dict] | None = None) -> tuple[str, dict | None]:
    """(its name, the experiment) a delta of `exp` is taken against: its parent in the same
    sweep, or with `against` (another sweep's experiments) the experiment of the same name there."""
    name = exp["name"] if against is not None else exp["parent"]
    return name, (against if against is not None else exps).get(name or "")


def verdict(exp: dict, exps: dict[str, dict], pooled: dict[str, float], against: dict[str, dict] | None = None) -> str:
    """agrees / disagrees / not significant / not comparable (with why) for an experiment's claim."""
    claim = parse_claim(exp["claim"])
    if not claim:
        return "not comparable: no claim"
    if not exp["ok"]:
        return "not comparable: no finished run"
    signs = []
    for metric, word in claim:
        want = DIRECTIONS[word]
        if word in ("higher", "lower"):
            ref_name, ref = reference_of(exp, exps, against)
            if ref is None or not ref["ok"]:
                return f"not comparable: no finished run of {ref_name}"
            others = [ref]
        else:  # highest / lowest: against every other finished experiment of the sweep
            others = [e for e in exps.values() if e is not exp and e["ok"]]
        for other in others:
            d = delta(exp, other, metric, pooled)
            if d is None:
                return f"not comparable: {metric} missing"
            signs.append((d[1], d[0] * want > 0))  # (significant, in the stated direction)
    if any(sig and not ok for sig, ok in signs):
        return "disagrees"
    if all(sig and ok for sig, ok in signs):
        return "agrees"
    leaning = "the stated direction" if all(ok for _, ok in signs) else (
        "the other direction" if not any(ok for _, ok in signs) else "mixed directions")
    return f"not significant ({leaning})"


class Comparison:
    """The experiments of a sweep's rows (and of `against`'s), the pooled seed spread, and each
    experiment's verdict, computed once for the report's table and its CSV."""

    def __init__(self, rows: list[dict], against: list[dict] | None = None):
        self.exps = experiments(rows)
        self.ref = experiments(against) if against is not None else None
        self.pooled = pooled_spread({**self.exps, **(self.ref or {})})
        self.verdicts = {name: verdict(exp, self.exps, self.pooled, self.ref) for name, exp in self.exps.items()}

    def verdict_of(self, row: dict) -> str:
        return self.verdicts[row.get("name") or row["experiment"]]

    def table(self, task: str | None) -> str:
        """Markdown: one row per experiment, seeds averaged, deltas vs its reference
        (`reference_of`), '~' marking a delta within the seed spread, and the claim's verdict."""
        exps, pooled = self.exps, self.pooled
        metrics = key_metrics(task, {k for e in exps.values() for k in e["mean"]})
        if not metrics:
            metrics = sorted({k for e in exps.values() for k in e["mean"]})[:4]
        vs = "the same experiment there" if self.ref is not None else "parent"
        head = ["experiment", "seeds", "change", "thesis note", "claim", *metrics,
                *(f"Δ {m} vs {vs}" for m in metrics), "agreement"]
        lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for name, exp in exps.items():
            other = reference_of(exp, exps, self.ref)[1]
            cells = [name, f"{len(exp['ok'])}/{len(exp['runs'])}", exp["change"], exp["note"], exp["claim"]]
            for m in metrics:
                mean, spread = exp["mean"].get(m), exp["spread"].get(m)
                cells.append("" if mean is None else f"{mean:.3g}" + (f" ± {spread / 2:.2g}" if spread is not None else ""))
            for m in metrics:
                d = delta(exp, other, m, pooled) if other is not None else None
                cells.append("" if d is None else f"{d[0]:+.3g}" + ("" if d[1] else " ~"))
            cells.append(self.verdicts[name])
            lines.append("| " + " | ".join(str(c).replace("|", "\\|").replace("\n", " ") for c in cells) + " |")
        return "\n".join(lines)


def comparison_table(rows: list[dict], task: str | None, against: list[dict] | None = None) -> str:
    """`Comparison(rows, against).table(task)`."""
    return Comparison(rows, against).table(task)

"""Curricula: stages that switch task parameters when a trigger fires, and schedules that move
a parameter linearly with the frame count. Configured under `curriculum:` (conf/curriculum/).

    stages:                     # the first stage applies at the start
      - {name: straight, set: {task.params.goal_mode: fixed}}
      - {name: random_goal, when: {metric: episode/term_rate/goal_reached, above: 0.8},
         set: {task.params.goal_mode: random}}
    schedules:                  # `stage: <name>` limits a schedule to that stage
      - {param: task.params.bound, start: 1.57, end: 0.1, frames: [0, 5_000_000]}

A trigger is `frames: N` (frames trained, counted over the whole run) or `metric: <logged
episode statistic>` with `above:` / `below:` (a success rate, a return...), held for
`patience` consecutive iterations (default 1). Setting paths are those of `BezEnv.set_param`.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field

TRIGGER_KEYS = {"frames", "metric", "above", "below", "patience"}
# a stage's name becomes a file name (stage_<i>_<name>.pt in the run dir): one path component
SAFE_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]{0,63}")


def checked_name(value, field: str) -> str:
    """`value` as a name that is safe as one file-name component, else a ValueError naming `field`."""
    name = str(value)
    if not SAFE_NAME.fullmatch(name) or ".." in name:
        raise ValueError(f"{field} must be 1-64 letters, digits, '_', '-' or '.' (one file-name component, "
                         f"no '..'), got {name!r}")
    return name


@dataclass
class Stage:
    name: str
    set: dict = field(default_factory=dict)
    when: dict = field(default_factory=dict)


def rewards_it_sets(cfg: Mapping | None) -> list[str]:
    """The reward terms whose weight a curriculum's stages or schedules set: the env must keep
    them (task.keep_rewards) even if they start at weight 0."""
    cfg = dict(cfg or {})
    paths = [p for s in cfg.get("stages") or [] for p in dict(s.get("set") or {})]
    paths += [s["param"] for s in cfg.get("schedules") or [] if "param" in s]
    return sorted({p.split(".")[2] for p in paths
                   if p.startswith("task.rewards.") and p.endswith(".weight") and p.count(".") == 3})


class Curriculum:
    """Applies stages and schedules to an env as training goes; `update` returns the events."""

    def __init__(self, cfg: Mapping | None, env):
        cfg = dict(cfg or {})
        unknown = set(cfg) - {"stages", "schedules"}
        if unknown:
            raise ValueError(f"curriculum has unknown keys {sorted(unknown)}; allowed: stages, schedules")
        self.env = env
        self.stages = [Stage(name=checked_name(s.get("name"), f"curriculum.stages[{i}].name"),
                             set=dict(s.get("set") or {}), when=dict(s.get("when") or {}))
                       for i, s in enumerate(cfg.get("stages") or [])]
        self.schedules = [dict(s) for s in cfg.get("schedules") or []]
        for i, stage in enumerate(self.stages):
            bad = set(stage.when) - TRIGGER_KEYS
            if bad:
                raise ValueError(f"curriculum.stages[{i}].when has unknown keys {sorted(bad)}; allowed: {sorted(TRIGGER_KEYS)}")
            if i > 0 and not ({"frames", "metric"} & set(stage.when)):
                raise ValueError(f"curriculum.stages[{i}] ({stage.name}) needs a trigger: when.frames or when.metric")
        names = [st.name for st in self.stages]
        for s in self.schedules:
            missing = {"param", "start", "end", "frames"} - set(s)
            if missing:
                raise ValueError(f"curriculum.schedules entry {s} lacks {sorted(missing)}")
            if s.get("stage") is not None and s["stage"] not in names:
                raise ValueError(f"curriculum.schedules entry {s} names stage {s['stage']!r}; stages: {names}")
        self.index, self._held = 0, 0
        self.scheduled: dict[str, float] = {}
        if self.stages:
            self._apply(self.stages[0])

    @property
    def stage(self) -> str:
        return self.stages[self.index].name if self.stages else "none"

    def _apply(self, stage: Stage) -> None:
        for path, value in stage.set.items():
            self.env.set_param(path, value)

    def _fires(self, when: dict, frames: int, metrics: Mapping) -> bool:
        if "frames" in when:
            return frames >= int(when["frames"])
        value = metrics.get(when["metric"])
        if value is None:
            return False
        return ("above" not in when or value > float(when["above"])) and \
               ("below" not in when or value < float(when["below"]))

    def update(self, frames: int, metrics: Mapping) -> list[str]:
        """Advance stages whose trigger fired and apply the schedules at `frames`."""
        events = []
        if self.index + 1 < len(self.stages):
            nxt = self.stages[self.index + 1]
            self._held = self._held + 1 if self._fires(nxt.when, frames, metrics) else 0
            if self._held >= int(nxt.when.get("patience", 1)):
                self.index, self._held = self.index + 1, 0
                self._apply(nxt)
                events.append(f"stage {self.index} '{nxt.name}' at {frames} frames ({nxt.when})")
        self.apply_schedules(frames)
        return events

    def apply_schedules(self, frames: int) -> None:
        """Set every scheduled parameter to its value at `frames` (in the current stage)."""
        for s in self.schedules:
            if s.get("stage") not in (None, self.stage):  # a schedule can belong to one stage
                continue
            lo, hi = (int(x) for x in s["frames"])
            t = min(max((frames - lo) / max(hi - lo, 1), 0.0), 1.0)
            value = float(s["start"]) + t * (float(s["end"]) - float(s["start"]))
            self.env.set_param(s["param"], value)
            self.scheduled[s["param"]] = value

    def values(self) -> dict[str, float]:
        """The stage index and scheduled parameters now, for logging."""
        return {"curriculum/stage": float(self.index),
                **{f"curriculum/{k}": v for k, v in self.scheduled.items()}}

    def state_dict(self) -> dict:
        return {"index": self.index, "held": self._held}

    def load_state_dict(self, state: Mapping) -> None:
        for stage in self.stages[1:int(state["index"]) + 1]:
            self._apply(stage)
        self.index, self._held = int(state["index"]), int(state["held"])

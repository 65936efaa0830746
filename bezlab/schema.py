"""The typed schema of bezlab's configs: every entry point (bezlab-train and its resume,
bezlab-eval, bezlab-play, `make_env`) checks its composed config here before anything runs.

`check_env(cfg)` / `check_train(cfg)` merge the config into these dataclasses (OmegaConf
structured configs), so an unknown key or a value of the wrong type is a `ValueError` naming
the full key, then check ranges and choices. Open parts stay open on purpose: term names and
parameters under `task.observations/rewards/terminations/params` are checked by the term
registries, `curriculum` by `Curriculum`, `randomization` by `DomainRandomizer`.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import re
import typing
from dataclasses import dataclass, field
from typing import Any, List, Optional

from omegaconf import MISSING, OmegaConf
from omegaconf.errors import OmegaConfBaseException

ACTIVATIONS = ("elu", "relu", "tanh", "silu", "gelu", "leaky_relu")
CHOICES = {  # field -> allowed values, for fields that no later layer checks before running
    "collector.kind": ("sync", "multisync"),
    "logger.backend": ("csv", "tensorboard", "wandb"),
    "algo.activation": ACTIVATIONS,
    "algo.loss_critic_type": ("l1", "l2", "smooth_l1"),
    "algo.clip_grad": ("joint", "per_network"),
    "algo.lr_schedule": ("constant", "linear"),
    "algo.update_precision": ("float32", "bfloat16", "auto"),
    "algo.amp.loss_type": ("lsq", "bce"),
    "robot.feet": ("flat", "cleats"),
    "sim.backend": ("c", "warp"),
    "sim.solver": ("newton", "cg", "pgs"),
    "sim.integrator": ("implicitfast", "implicit", "euler", "rk4"),
    "sim.cone": ("pyramidal", "elliptic"),
}


@dataclass
class ServoGroup:
    model: str = MISSING
    kp: float = MISSING
    kd: float = MISSING
    armature: float = MISSING
    frictionloss: float = MISSING
    damping: float = MISSING
    torque_scale: float = MISSING
    speed_scale: float = MISSING


@dataclass
class Servos:
    legs: ServoGroup = field(default_factory=ServoGroup)
    arms: ServoGroup = field(default_factory=ServoGroup)
    head: ServoGroup = field(default_factory=ServoGroup)


@dataclass
class Robot:
    feet: str = MISSING
    powered: bool = True
    fix_bicep_mass: bool = True
    fix_com_slips: bool = True
    servo: Servos = field(default_factory=Servos)


@dataclass
class Sim:
    control_hz: float = MISSING
    substeps: int = MISSING
    backend: str = "c"
    nthread: int = 0
    solver: str = MISSING
    integrator: str = MISSING
    cone: str = MISSING
    iterations: int = MISSING
    floor_friction: float = MISSING
    contact_solref: List[float] = field(default_factory=lambda: [0.02, 1.0])


@dataclass
class Task:
    name: str = MISSING
    episode_length_s: float = MISSING
    action_scale: float = MISSING
    frozen_joints: List[str] = field(default_factory=list)
    contact_height: float = MISSING
    fall_height: float = 0.275  # m, shared by the task's fall terms (conf/task/_base.yaml)
    imu_noise: Any = None       # std of the IMU observations, read by the task's observation terms
    amp_observation: bool = False
    action_filter_hz: Optional[float] = None
    keep_rewards: List[str] = field(default_factory=list)  # zero-weight terms a curriculum switches on
    reset: Any = None          # joint_noise, yaw_range
    params: Any = None         # the task's own (checked by the task)
    observations: Any = None   # term -> {noise, params} (checked by the registry)
    critic_observations: Any = None  # privileged terms for the critic only: term -> params
    rewards: Any = None        # term -> {weight, params}
    terminations: Any = None   # term -> params
    events: Any = None         # name -> {mode: reset | interval, <params>} (bezlab.envs.events)


@dataclass
class Env:
    task: Task = field(default_factory=Task)
    sim: Sim = field(default_factory=Sim)
    robot: Robot = field(default_factory=Robot)
    randomization: Any = None
    num_envs: int = MISSING
    seed: Optional[int] = 0
    experiment: Any = None     # an experiment's name, parent, change and note


@dataclass
class Amp:
    clips: List[str] = MISSING
    hidden: List[int] = MISSING
    lr: float = MISSING
    loss_type: str = MISSING
    gradient_penalty_coef: float = MISSING
    logit_reg_coef: float = MISSING
    weight_decay_coef: float = MISSING
    reward_scale: float = MISSING
    buffer_size: int = MISSING
    batch: int = MISSING
    task_weight: float = MISSING
    style_weight: float = MISSING
    discriminator_from: Optional[str] = None
    train_discriminator: bool = True


@dataclass
class Algo:
    name: str = MISSING
    hidden: List[int] = MISSING
    lstm_hidden: Optional[int] = None
    activation: str = MISSING
    init_std: float = MISSING
    init_from_std: Optional[float] = None  # with init_from: the std to explore with (null: the saved one)
    init_from_optim: bool = False  # with init_from a run's checkpoint: Adam's moments from it too
    init_action_gain: float = MISSING
    horizon: int = MISSING
    epochs: int = MISSING
    minibatch: int = MISSING
    gamma: float = MISSING
    lmbda: float = MISSING
    clip_epsilon: float = MISSING
    lr: float = MISSING
    kl_target: Optional[float] = None
    lr_min: float = MISSING
    lr_max: float = MISSING
    lr_schedule: str = "constant"  # linear: the ceiling (lr_max, or lr without kl_target) falls to lr_min by the last frame
    critic_coef: float = MISSING
    critic_warmup: int = 0  # first updates that train the critic only (e.g. under a pretrained actor)
    entropy_coef: float = MISSING
    loss_critic_type: str = MISSING
    max_grad_norm: float = MISSING
    clip_grad: str = "joint"  # joint: one norm over actor and critic; per_network: each its own
    update_precision: str = "auto"  # the PPO update's hidden layers: float32 | bfloat16 (CPU autocast) | auto
    normalize_advantage: bool = True
    reward_scale: float = 1.0
    symmetry_coef: float = 0.0  # the mirror-symmetry loss's weight (bezlab.objectives.symmetry); 0 = off
    loc_bound: Optional[float] = None  # the pre-tanh action mean held inside ±this (bezlab.nn.models.BoundedNormalScale)
    loc_bound_fallback: Optional[float] = None  # unbounded and blown up (|loc| > 6, non-finite update): a job goes on with loc_bound=this
    amp: Optional[Amp] = None


@dataclass
class Logger:
    backend: str = "csv"
    project: str = "bezlab"


@dataclass
class Collector:
    kind: str = "sync"
    workers: int = 2


@dataclass
class Eval:
    episodes: int = 10
    seed: Optional[int] = None  # None: the training seed + 1000 (never the training seed)


@dataclass
class Record:
    steps: int = 600
    every: int = 0


@dataclass
class Train(Env):
    algo: Algo = field(default_factory=Algo)
    logger: Logger = field(default_factory=Logger)
    curriculum: Any = None
    frames: int = MISSING
    torch_threads: int = 1
    update_threads: int = 0  # torch threads in the PPO update; 0: all cores
    resume: Optional[str] = None
    resume_force: bool = False  # resume from an older checkpoint than the run's latest, replacing it
    init_from: Optional[str] = None
    checkpoint_every: int = MISSING
    collector: Collector = field(default_factory=Collector)
    eval: Eval = field(default_factory=Eval)
    record: Record = field(default_factory=Record)


# (field, test, what it must be); a None value (an optional field left unset) is not tested
RANGES = [
    ("num_envs", lambda v: v >= 1, "a positive integer"),
    ("sim.control_hz", lambda v: v > 0, "positive"),
    ("sim.substeps", lambda v: v >= 1, "an integer >= 1"),
    ("sim.nthread", lambda v: v >= 0, "an integer >= 0 (0: all cores)"),
    ("sim.iterations", lambda v: v >= 1, "an integer >= 1"),
    ("sim.floor_friction", lambda v: v >= 0, ">= 0"),
    ("sim.contact_solref", lambda v: len(v) == 2 and v[0] > 0, "[timeconst > 0, dampratio]"),
    ("task.episode_length_s", lambda v: v > 0, "positive"),
    ("task.action_scale", lambda v: 0 < v <= math.pi, "in (0, pi]"),
    ("task.contact_height", lambda v: v >= 0, ">= 0"),
    ("task.fall_height", lambda v: v > 0, "positive (m)"),
    ("task.action_filter_hz", lambda v: v > 0, "positive, or null for no filter"),
    ("frames", lambda v: v >= 1, "a positive integer"),
    ("torch_threads", lambda v: v >= 1, "an integer >= 1"),
    ("update_threads", lambda v: v >= 0, "an integer >= 0 (0: all cores)"),
    ("checkpoint_every", lambda v: v >= 1, "an integer >= 1 (iterations between checkpoints)"),
    ("collector.workers", lambda v: v >= 1, "an integer >= 1"),
    ("eval.episodes", lambda v: v >= 0, "an integer >= 0 (0 skips the evaluation)"),
    ("record.steps", lambda v: v >= 0, "an integer >= 0 (0: no recording)"),
    ("record.every", lambda v: v >= 0, "an integer >= 0 (0: only at the end)"),
    ("algo.hidden", lambda v: len(v) >= 1 and min(v) >= 1, "a non-empty list of positive layer sizes"),
    ("algo.lstm_hidden", lambda v: v >= 1, "a positive integer, or null for no LSTM"),
    ("algo.init_std", lambda v: v > 0, "positive"),
    ("algo.init_from_std", lambda v: v > 0, "positive, or null to keep the std init_from saved"),
    ("algo.horizon", lambda v: v >= 1, "an integer >= 1 (control steps per robot per batch)"),
    ("algo.epochs", lambda v: v >= 1, "an integer >= 1"),
    ("algo.minibatch", lambda v: v >= 1, "an integer >= 1"),
    ("algo.gamma", lambda v: 0 <= v <= 1, "in [0, 1]"),
    ("algo.lmbda", lambda v: 0 <= v <= 1, "in [0, 1]"),
    ("algo.clip_epsilon", lambda v: v > 0, "positive"),
    ("algo.lr", lambda v: v >= 0, ">= 0"),
    ("algo.kl_target", lambda v: v > 0, "positive, or null for a fixed lr"),
    ("algo.lr_min", lambda v: v >= 0, ">= 0"),
    ("algo.lr_max", lambda v: v > 0, "positive"),
    ("algo.max_grad_norm", lambda v: v > 0, "positive"),
    ("algo.symmetry_coef", lambda v: v >= 0, ">= 0 (0 switches the symmetry loss off)"),
    ("algo.loc_bound", lambda v: v > 0, "positive, or null for no bound"),
    ("algo.loc_bound_fallback", lambda v: v > 0, "positive, or null to stop where an unbounded mean blows up"),
    ("algo.amp.hidden", lambda v: len(v) >= 1 and min(v) >= 1, "a non-empty list of positive layer sizes"),
    ("algo.amp.lr", lambda v: v >= 0, ">= 0"),
    ("algo.amp.buffer_size", lambda v: v >= 1, "an integer >= 1"),
    ("algo.amp.batch", lambda v: v >= 1, "an integer >= 1"),
    ("algo.amp.clips", lambda v: len(v) >= 1, "a non-empty list of clips"),
]


KINDS = {"Float": "a number", "Integer": "an integer", "Boolean": "true or false", "String": "a string"}


def _error(err: OmegaConfBaseException) -> ValueError:
    key = getattr(err, "full_key", None) or "?"
    msg = str(getattr(err, "msg", None) or err).splitlines()[0]
    if "not in" in msg and "Key" in msg:
        return ValueError(f"unknown config key {key!r} ({msg})")
    wrong = re.match(r"Value '(.*)' of type '(\w+)' could not be converted to (\w+)", msg)
    if wrong and wrong.group(3) in KINDS:  # the same words as the env's own number checks
        value = repr(wrong.group(1)) if wrong.group(2) == "str" else wrong.group(1)
        return ValueError(f"{key} must be {KINDS[wrong.group(3)]}, got {value}")
    if "is not a ListConfig" in msg:
        return ValueError(f"{key} must be a list")
    return ValueError(f"config field {key}: {msg}")


def _select(cfg, key: str):
    return OmegaConf.select(cfg, key, default=None, throw_on_missing=False)


def _check(cfg, schema) -> None:
    try:
        typed = OmegaConf.merge(OmegaConf.structured(schema), cfg)
    except OmegaConfBaseException as err:
        raise _error(err) from None
    missing = sorted(OmegaConf.missing_keys(typed))
    if missing:
        raise ValueError(f"config lacks {missing}")
    for key in _float_keys(schema):  # nan and inf are valid floats to YAML, never to bezlab
        value = _select(typed, key)
        if isinstance(value, float) and not math.isfinite(value):
            raise ValueError(f"{key} must be a finite number, got {value!r}")
    for key, ok, what in RANGES:
        value = _select(typed, key)
        if value is not None and not ok(value):
            raise ValueError(f"{key} must be {what}, got {value!r}")
    for key, allowed in CHOICES.items():
        value = _select(typed, key)
        if value is not None and value not in allowed:
            raise ValueError(f"{key} must be one of {list(allowed)}, got {value!r}")
    lo, hi = _select(typed, "algo.lr_min"), _select(typed, "algo.lr_max")
    if lo is not None and hi is not None and lo > hi:
        raise ValueError(f"algo.lr_min ({lo}) must not exceed algo.lr_max ({hi})")
    if _select(typed, "algo.symmetry_coef") and _select(typed, "algo.lstm_hidden"):  # its state would need mirroring
        raise ValueError("algo.symmetry_coef needs a feed-forward policy: set algo.lstm_hidden=null or algo.symmetry_coef=0")


@functools.lru_cache(maxsize=None)
def _float_keys(schema, prefix: str = "") -> tuple[str, ...]:
    """The dotted keys of every float field of a schema dataclass, nested ones included."""
    keys = []
    hints = typing.get_type_hints(schema)
    for f in dataclasses.fields(schema):
        hint = hints[f.name]
        inner = [a for a in typing.get_args(hint) if a is not type(None)] or [hint]
        if inner[0] is float:
            keys.append(prefix + f.name)
        elif dataclasses.is_dataclass(inner[0]):
            keys += _float_keys(inner[0], f"{prefix}{f.name}.")
    return tuple(keys)


_ABSENT = object()


def merge_dotted(cfg, overrides, source: str):
    """`cfg` (a DictConfig, changed in place and returned) with dotted overrides merged in:
    `a.b=v` must name a key `cfg` has (a typo is a ValueError naming it), `+a.b=v` adds one,
    `~a.b` deletes one. `source` says whose config it is, for the errors."""
    for o in overrides:
        key = o.lstrip("~+").split("=", 1)[0]
        if o.startswith("~"):
            parent, _, leaf = key.rpartition(".")
            node = OmegaConf.select(cfg, parent) if parent else cfg
            if node is None or leaf not in node:
                raise ValueError(f"cannot delete {key!r}: {source} has no such key")
            del node[leaf]
            continue
        if not o.startswith("+") and OmegaConf.select(cfg, key, default=_ABSENT) is _ABSENT:
            raise ValueError(f"unknown config key {key!r} (not in {source}; add it with +{key}=...)")
        try:
            extra = OmegaConf.from_dotlist([o.lstrip("+")])
        except Exception as err:  # omegaconf's grammar errors name the override
            raise ValueError(f"bad override {o!r}: {err}") from None
        cfg.merge_with(extra)
    return cfg


def check_env(cfg) -> None:
    """Check an env config (task, sim, robot, num_envs, ...); a ValueError names the field."""
    _check(_env_part(cfg), Env)


def check_train(cfg) -> None:
    """Check a whole bezlab-train config (a run's, or a checkpoint's); a ValueError names the field."""
    _check(cfg, Train)


def _env_part(cfg):
    keys = {"task", "sim", "robot", "randomization", "num_envs", "seed", "experiment"}
    node = OmegaConf.create(cfg) if not OmegaConf.is_config(cfg) else cfg
    return OmegaConf.masked_copy(node, [k for k in keys if k in node])

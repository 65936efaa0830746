"""bezlab-export: a trained policy as an ONNX file for the robot, with a JSON description.

    bezlab-export checkpoint=outputs/.../checkpoint.pt out=walk.onnx   # writes walk.onnx(.json)

(the command line is `bezlab.cli.export_main`; this module is the export itself, `export()`)

The ONNX graph maps the raw observation vector `observation` [B, obs_dim] (float32, the env's
layout) to `joint_targets` [B, 18] (rad, JOINT_NAMES order) and `action` [B, 18] (in [-1, 1]):
RunningNorm -> MLP -> the TanhNormal's deterministic action -> ready pose + action_scale *
action, frozen joints at the ready pose, clipped to the joint limits - the same computation as
`BezEnv._step` under `ExplorationType.DETERMINISTIC`. `<out>.json` describes the observation
layout, joint order, poses, limits and control rate; `bezlab/deploy/robot_runner.py` (numpy +
onnxruntime only) reads both on the robot. See docs/onboard.md.

The legacy TorchScript exporter (`torch.onnx.export(..., dynamo=False)`) is used: it needs only
`onnx` (the torch.export-based one also needs onnxscript and writes opset 18 or later) and can
write the low opsets that older onnxruntime builds, such as the Jetson TX2's, read. Install
with `pip install -e ".[export]"` (onnx, and onnxruntime for the runner and the tests).
"""

from __future__ import annotations

import copy
import json
import warnings
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import torch
from torch import nn

from bezlab.nn.normalization import RunningNorm
from bezlab.robot import constants as C
from bezlab.training import checkpoint

FORMAT = "bezlab-onnx-policy"
FORMAT_VERSION = 1
DEFAULT_OPSET = 13  # onnxruntime >= 1.6 reads it, JetPack 4.x builds included
EXPORT_KEYS = {"checkpoint": None, "policy": None, "out": None, "opset": DEFAULT_OPSET}

# Observation terms as the robot measures them: units, and the `PolicyRunner.observation`
# argument that carries the raw reading. A term missing here is exported with units "unknown"
# and passed to the runner by its own name.
TERM_INFO: dict[str, tuple[str, str]] = {
    "joint_pos": ("rad, relative to the ready pose (the runner subtracts it)", "joint_pos"),
    "joint_vel": ("rad/s", "joint_vel"),
    "ang_vel": ("rad/s, torso frame (gyro)", "gyro"),
    "imu_accel": ("m/s^2, torso frame, specific force: +9.81 on z standing still (accelerometer)",
                  "accel"),
    "lin_vel": ("m/s, torso frame (privileged: no sensor on the robot)", "lin_vel"),
    "projected_gravity": ("unit vector, torso frame: (0, 0, -1) upright", "gravity"),
    "goal_dir": ("unit vector in the heading frame: (1, 0) straight ahead, (0, 1) to the left",
                 "goal_dir"),
    "ball_pos": ("m, ball relative to the torso in the heading frame, xy", "ball_pos"),
    "foot_contacts": ("+1 touching, -1 not; left then right foot, corners fl fr bl br",
                      "foot_contacts"),
    "last_action": ("policy action in [-1, 1] (the runner remembers it)", "last_action"),
    "servo_error_history": ("(target - joint position) / params.scale rad, newest first, one entry per "
                            "control step (the runner keeps it from joint_pos and the targets it sent)",
                            "servo_error_history"),
}


class DeployedPolicy(nn.Module):
    """Raw observation [B, obs_dim] -> (joint targets [B, 18] rad, action [B, 18]).

    `norm` and `mlp` are copies of the actor's RunningNorm and MLP (its `loc` output, held inside
    ±loc_bound as `algo.loc_bound` does when that is set); the action
    is TanhNormal's `deterministic_sample`: the tanh of `loc` clamped to ±(1 - resolution) of the
    dtype (TorchRL's SafeTanhTransform), mapped affinely to [low, high] when those are not ±1.
    """

    def __init__(self, norm: RunningNorm, mlp: nn.Module, low, high, ready_pose, action_scale: float,
                 frozen: Sequence[int], lower, upper, loc_bound: float | None = None):
        super().__init__()
        self.loc_bound = loc_bound
        self.norm, self.mlp = copy.deepcopy(norm), copy.deepcopy(mlp)
        f32 = dict(dtype=torch.float32)
        low = torch.as_tensor(low, **f32).expand(C.NUM_JOINTS).clone()
        high = torch.as_tensor(high, **f32).expand(C.NUM_JOINTS).clone()
        self.affine = bool((low != -1.0).any() or (high != 1.0).any())
        self.register_buffer("loc", (high + low) / 2)
        self.register_buffer("half_range", (high - low) / 2)
        self.tanh_lim = 1.0 - torch.finfo(torch.float32).resolution
        keep = torch.ones(C.NUM_JOINTS, **f32)
        keep[list(frozen)] = 0.0  # ready + scale * 0 * action is exactly the ready pose
        self.register_buffer("scale", float(action_scale) * keep)
        self.register_buffer("ready_pose", torch.as_tensor(ready_pose, **f32).clone())
        self.register_buffer("lower", torch.as_tensor(lower, **f32).clone())
        self.register_buffer("upper", torch.as_tensor(upper, **f32).clone())

    def forward(self, observation: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        loc = self.mlp(self.norm(observation))
        if self.loc_bound is not None:
            loc = self.loc_bound * torch.tanh(loc / self.loc_bound)
        y = torch.tanh(loc).clamp(-self.tanh_lim, self.tanh_lim)
        if self.affine:
            y = self.loc + self.half_range * y
        action = y.clamp(-1.0, 1.0)  # BezEnv._step clamps too
        target = self.ready_pose + self.scale * action
        return torch.minimum(torch.maximum(target, self.lower), self.upper), action


def _floats(values) -> list[float]:
    """float32 values as the shortest decimals that give them back."""
    return [float(str(np.float32(x))) for x in values]


def _only(modules, kind, what: str):
    found = [m for m in modules if isinstance(m, kind)]
    if len(found) != 1:
        raise ValueError(f"expected one {what} in the actor, found {len(found)}")
    return found[0]


def deployed_from_actor(actor, env) -> DeployedPolicy:
    """The plain-torch policy of a TorchRL actor from `make_actor_critic`, with `env`'s pose,
    action scale, frozen joints and joint limits."""
    from torchrl.modules import MLP, TanhNormal

    from bezlab.nn.models import BoundedNormalScale

    probs = [m for m in actor.modules() if hasattr(m, "distribution_class")]
    if len(probs) != 1:
        raise ValueError(f"expected one probabilistic module in the actor, found {len(probs)}")
    prob = probs[0]
    if prob.distribution_class is not TanhNormal:
        raise ValueError(f"the actor's distribution is {prob.distribution_class.__name__}, not TanhNormal")
    kwargs = prob.distribution_kwargs
    if kwargs.get("tanh_loc", False):
        raise ValueError("TanhNormal(tanh_loc=True) is not supported by the export")
    norm = _only(actor.modules(), RunningNorm, "RunningNorm")
    mlp = _only(actor.modules(), MLP, "MLP")
    bounded = [m.bound for m in actor.modules() if isinstance(m, BoundedNormalScale)]
    return DeployedPolicy(norm, mlp, kwargs.get("low", -1.0), kwargs.get("high", 1.0), env.ready_pose,
                          env.action_scale, env.frozen, env.lower, env.upper, bounded[0] if bounded else None).eval()


def _last_action_lag(env, start: int) -> int:
    """How many control steps back the env's last_action observation looks: step a fresh robot
    with two different actions and see which one the observation holds."""
    td = env.reset()
    seen = []
    for value in (0.1, 0.2):
        td["action"] = torch.full((env.num_envs, C.NUM_JOINTS), value)
        td = env.step_mdp(env.step(td))
        seen.append(td["observation"][0, start:start + C.NUM_JOINTS])
    for lag, value in ((1, 0.2), (2, 0.1)):
        if torch.allclose(seen[1], torch.full_like(seen[1], value)):
            return lag
    raise RuntimeError(f"cannot tell which action the last_action observation holds: {seen[1].tolist()}")


def observation_layout(env, cfg) -> list[dict]:
    """One entry per observation term, in the order they are concatenated."""
    layout, start = [], 0
    obs_cfg = cfg.task.observations
    for term in env.obs_terms:
        size = int(term(env.state).shape[-1])
        units, arg = TERM_INFO.get(term.name, ("unknown", term.name))
        doc = (term.fn.__doc__ or "").strip().splitlines()
        layout.append({
            "name": term.name, "size": size, "start": start, "stop": start + size, "units": units,
            "argument": arg, "description": doc[0] if doc else "", "params": dict(term.settings or term.params),
            "training_noise_std": float((obs_cfg[term.name] or {}).get("noise", 0.0)),
        })
        start += size
    return layout


def joint_axes(env) -> list[list[float]]:
    """Each joint's axis in its child body's frame (all frames are the torso's at the zero pose)."""
    m = env.sim.model
    return [[float(a) for a in m.jnt_axis[m.joint(j).id]] for j in C.JOINT_NAMES]


def policy_from_checkpoint(path: str, overrides: Sequence[str] = ()) -> tuple[DeployedPolicy, dict]:
    """(plain torch policy, metadata) of a run directory or checkpoint.pt."""
    from bezlab.evaluation.policy import load_policy

    ckpt = checkpoint.load(path)
    env, actor, cfg = load_policy(path, 1, overrides)  # in the checkpoint's curriculum state
    policy = deployed_from_actor(actor, env)
    layout = observation_layout(env, cfg)
    meta = {
        "format": FORMAT, "format_version": FORMAT_VERSION,
        "task": str(cfg.task.name), "checkpoint": str(Path(path).resolve()),
        "frames": int(ckpt.get("frames", 0)), "final": bool(ckpt.get("final", False)),
        "obs_dim": int(env.obs_dim), "observation": layout,
        "inputs": {"observation": ["batch", int(env.obs_dim)]},
        "outputs": {"joint_targets": ["batch", C.NUM_JOINTS], "action": ["batch", C.NUM_JOINTS]},
        "joint_names": list(C.JOINT_NAMES),
        "ready_pose": _floats(env.ready_pose),
        "action_scale": float(env.action_scale),
        "frozen_joints": [C.JOINT_NAMES[i] for i in env.frozen],
        "joint_lower": _floats(env.lower), "joint_upper": _floats(env.upper),
        "joint_axes": joint_axes(env),
        "control_hz": float(cfg.sim.control_hz), "control_dt": float(env.sim.control_dt),
        "last_action_lag": None,
        "action_filter_alpha": None if env.filter_alpha is None else float(env.filter_alpha),
        "normalization": {"eps": policy.norm.eps, "clip": policy.norm.clip,
                          "count": float(policy.norm.count)},
        "units": {"joint_targets": "rad, JOINT_NAMES order, URDF joint axes",
                  "action": "[-1, 1]; joint target = ready_pose + action_scale * action",
                  "action_filter_alpha": "per control step: filtered += alpha * (action - filtered), "
                                         "the target set from filtered (robot_runner applies it); null: none"},
        "torch_version": torch.__version__,
    }
    names = [t["name"] for t in layout]
    if "last_action" in names:
        meta["last_action_lag"] = _last_action_lag(env, layout[names.index("last_action")]["start"])
    return policy, meta


def export(path: str, out: str | None = None, overrides: Sequence[str] = (),
           opset: int = DEFAULT_OPSET) -> tuple[Path, Path]:
    """Write the checkpoint's policy to `out` (default: <run dir>/policy.onnx) and its metadata
    to `<out>.json`; return both paths."""
    try:
        import onnx  # noqa: F401  (torch's exporter needs it too)
    except ImportError:
        raise SystemExit('bezlab-export needs onnx: pip install -e ".[export]"') from None
    torch.set_num_threads(1)
    policy, meta = policy_from_checkpoint(path, overrides)
    run_dir = Path(path) if Path(path).is_dir() else Path(path).parent
    out = Path(out) if out else run_dir / "policy.onnx"
    out.parent.mkdir(parents=True, exist_ok=True)
    meta["onnx"] = out.name
    meta["opset"] = int(opset)
    example = torch.zeros(2, meta["obs_dim"])
    with warnings.catch_warnings():  # the legacy exporter announces its deprecation
        warnings.simplefilter("ignore")
        torch.onnx.export(
            policy, (example,), str(out), input_names=["observation"],
            output_names=["joint_targets", "action"], opset_version=int(opset), dynamo=False,
            dynamic_axes={name: {0: "batch"} for name in ("observation", "joint_targets", "action")},
        )
    _finish_onnx(out, meta)
    json_path = Path(f"{out}.json")
    json_path.write_text(json.dumps(meta, indent=2) + "\n")
    return out, json_path


def _finish_onnx(out: Path, meta: dict) -> None:
    """Check the file, embed the metadata, and write the lowest IR version its opset allows
    (older onnxruntime builds refuse newer IR versions)."""
    import onnx

    model = onnx.load(str(out))
    model.ir_version = min(model.ir_version, onnx.helper.find_min_ir_version_for(model.opset_import))
    model.doc_string = f"bezlab {meta['task']} policy: observation -> joint_targets (rad), action"
    entry = model.metadata_props.add()
    entry.key, entry.value = "bezlab", json.dumps(meta)
    onnx.checker.check_model(model)
    onnx.save(model, str(out))

"""bezlab-eval, bezlab-play, bezlab-export and bezlab-record: key=value command lines over a training checkpoint.

    bezlab-eval checkpoint=outputs/.../checkpoint.pt episodes=10
    bezlab-eval checkpoint=... physics=low_friction      # + held-out physics and the gap
    bezlab-eval scripted=rightkick task=kick episodes=10   # a scripted keyframe motion instead
    bezlab-eval checkpoint=... style=true   # + an AMP run's style: a fresh judge, trained vs untrained
    bezlab-eval checkpoint=... style=true clips=[walk]   # the same for a run without AMP
    bezlab-play checkpoint=... steps=600 out=walk.rrd  # then: rerun walk.rrd
    bezlab-export checkpoint=... out=walk.onnx   # the policy as ONNX for the robot (bezlab.deploy.export)
    bezlab-record checkpoint=... out=hop.npz     # its best attempt as a reference clip, proved by playback
Any other `a.b=c` argument overrides the run's config (e.g. task.params.goal_mode=random), and
`robot=<profile>` / `sim=<profile>` / `randomization=<name>` swap a whole config group (e.g.
`bezlab-eval checkpoint=... robot=thesis_pd sim=thesis`). Evaluations, plays and exports run on the
model without the run's domain randomisation unless an argument names it (`randomization=<name>`,
`randomization.enabled=true`), so `physics=<profile>` is that profile alone. `-h` or `--help` lists the keys.
"""

from __future__ import annotations

import functools
import json
import sys
from pathlib import Path

from omegaconf import OmegaConf

# Every entry point reads key=value arguments with `parse_keys` (bezlab-train through Hydra):
# bezlab-eval, -play and -export here (`parse`), bezlab-report (bezlab.report.main) and
# bezlab-retarget (`retarget_main`). The evaluation stack (torch, the envs) is imported where it
# is used, so that importing this module for its parser stays cheap.
HELP_ARGS = ("-h", "--help")
EVAL_KEYS = {"checkpoint": None, "policy": None, "episodes": 10, "out": None, "seed": 0, "scripted": None, "task": None,
             "physics": None, "style": False, "clips": None}
PLAY_KEYS = {"checkpoint": None, "policy": None, "steps": 600, "out": None, "seed": 0, "robot": 0}


def clear_errors(command: str):
    """A bad input to a command-line tool is one line naming the field, not a traceback."""
    def wrap(fn):
        @functools.wraps(fn)
        def run(*args, **kwargs):
            try:
                return fn(*args, **kwargs)
            except (ValueError, FileNotFoundError) as err:
                raise SystemExit(f"{command}: {err}") from None
        return run
    return wrap


def _shown(value) -> str:
    return "true" if value is True else "false" if value is False else str(value)


def usage(command: str, defaults: dict, doc: str = "", helps: dict | None = None,
          overrides: bool = False) -> str:
    """The text of `<command> --help`: the command's docstring and its keys with their defaults."""
    helps = helps or {}
    lines = [f"usage: {command} key=value ..." + (" [a.b=c config overrides]" if overrides else "")]
    if doc:
        lines += ["", doc.strip("\n")]
    width = max(map(len, defaults)) + 2
    lines += ["", "keys:"]
    for key, default in defaults.items():
        text = helps.get(key, "")
        if default is not None:
            text = f"{text} (default: {_shown(default)})".strip()
        lines.append(f"  {key:<{width}}{text}".rstrip())
    return "\n".join(lines)


def _value(arg: str, key: str, text: str, kind, default, command: str):
    """The value of `key=text`, read as OmegaConf reads a command line, then checked against `kind`:
    bool, float, str (a path or a name: kept as written, null for none), or a tuple of the allowed
    words; None (no kind) takes it as read."""
    try:
        value = OmegaConf.from_dotlist([arg])[key]
    except Exception as err:  # e.g. a YAML alias (`*x`) or an unresolvable ${...}
        raise SystemExit(f"{command}: cannot read {arg!r}: {str(err).splitlines()[0]}") from None
    if kind is None or (value is None and default is None):
        return value
    if value is None:
        raise SystemExit(f"{command}: {key}= needs a value (default: {_shown(default)})")
    if kind is bool:
        if not isinstance(value, bool):
            raise SystemExit(f"{command}: {key}= must be true or false, got {text!r}")
        return value
    if kind is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise SystemExit(f"{command}: {key}= must be a number, got {text!r}")
        return float(value)
    if not isinstance(value, (str, bool, int, float)):
        raise SystemExit(f"{command}: {key}= must be a single value, got {text!r}")
    value = value if isinstance(value, str) else text  # `name=2024` or `name=on`, as written
    if isinstance(kind, tuple) and value not in kind:
        raise SystemExit(f"{command}: {key}= must be one of {', '.join(kind)}, got {text!r}")
    return value


def parse_keys(argv: list[str], defaults: dict, command: str, doc: str = "", helps: dict | None = None,
               kinds: dict | None = None, groups: tuple[str, ...] | None = None) -> tuple[dict, list[str]]:
    """Split key=value arguments into this command's options (over `defaults`) and config overrides.

    With `groups` (config group names, e.g. robot, sim), an `a.b=c` argument or a group is a config
    override; without, every key must be one of `defaults`. `kinds` checks a key's value (see
    `_value`). `-h`/`--help` prints `usage` and exits; anything else not key=value, or an unknown
    key, is an error naming the keys."""
    argv = list(argv)
    if any(arg in HELP_ARGS for arg in argv):
        print(usage(command, defaults, doc, helps, groups is not None))
        raise SystemExit(0)
    kinds = kinds or {}
    options, overrides = dict(defaults), []
    for arg in argv:
        if "=" not in arg:
            also = ", or config overrides like task.x=y" if groups is not None else ""
            raise SystemExit(f"{command}: arguments are key=value, got {arg!r}; "
                             f"options: {', '.join(defaults)}{also}")
        key, value = arg.split("=", 1)
        if groups is not None and key in groups and not (key in defaults and value.lstrip("-").isdigit()):
            overrides.append(arg)  # a profile, e.g. robot=thesis_pd (bezlab-play's robot=<int> is an index)
        elif key in defaults:
            options[key] = _value(arg, key, value, kinds.get(key), defaults[key], command)
        elif groups is not None and "." in key:
            overrides.append(arg)
        else:
            raise SystemExit(f"{command}: unknown option {key!r}; options: {', '.join(defaults)}")
    return options, overrides


def parse(argv: list[str], defaults: dict, command: str) -> tuple[dict, list[str]]:
    """Split key=value arguments into this command's options and config overrides, and check
    that they name one policy: checkpoint=, policy= (or scripted= with task=)."""
    from bezlab.evaluation.policy import ENV_GROUPS

    options, overrides = parse_keys(argv, defaults, command, doc=__doc__, groups=ENV_GROUPS)
    if options.get("policy") is not None:  # a pretrained skill shipped in the package
        from bezlab import policies

        if options["checkpoint"] is not None:
            raise SystemExit(f"{command}: give checkpoint= or policy=, not both")
        try:
            options["checkpoint"] = str(policies.path(str(options["policy"])))
        except ValueError as err:
            raise SystemExit(f"{command}: {err}") from None
    if options.get("scripted") is not None:
        if options["checkpoint"] is not None:
            raise SystemExit(f"{command}: give checkpoint= or scripted=, not both")
        if options.get("task") is None:
            raise SystemExit(f"{command}: scripted=<motion> also needs task=<task>, e.g. task=kick")
    elif options["checkpoint"] is None:
        alt = " (or scripted=<motion> task=<task>)" if "scripted" in defaults else ""
        raise SystemExit(f"{command}: checkpoint=<run dir or checkpoint.pt> or policy=<shipped skill> "
                         f"is required{alt}")
    elif options.get("task") is not None:
        raise SystemExit(f"{command}: task= goes with scripted=; a checkpoint brings its own task")
    return options, overrides


def run_eval(checkpoint: str, episodes: int = 10, overrides: list[str] = (), out: str | None = None,
             seed: int = 0) -> tuple[str, dict]:
    """(task, the task's thesis metrics) for a checkpoint; writes <out>.json and <out>.md."""
    import torch

    from bezlab.evaluation.metrics import evaluate, write_reports
    from bezlab.evaluation.policy import load_policy, profile_of

    if int(episodes) <= 0:
        raise ValueError(f"episodes must be positive, got {episodes}")
    torch.set_num_threads(1)
    _, actor, cfg = load_policy(checkpoint, 1, overrides, seed)

    def make_env(extra):
        return load_policy(checkpoint, int(episodes), [*overrides, *extra], seed)[0]

    results = {"profile": profile_of(cfg), "attempts": int(episodes), **evaluate(cfg.task.name, make_env, actor)}
    unstable = {k: v for k, v in results.items() if k.startswith("unstable") and v}
    if unstable:
        print(f"warning: attempts whose physics went unstable are not scored: {unstable}", file=sys.stderr)
    if out:
        write_reports(cfg.task.name, results, out)
    return cfg.task.name, results


def scripted_overrides(motion: str, task: str, overrides: list[str] = ()) -> list[str]:
    """The config overrides a scripted motion is evaluated under: its own (where the ball sits,
    bezlab.motion.keyframes.SCRIPTED_TASK_OVERRIDES), then `overrides`, then task.action_scale
    raised to what the motion needs if the task's is smaller (the motion would be clipped)."""
    from bezlab.envs.factory import env_config
    from bezlab.motion.keyframes import SCRIPTED_TASK_OVERRIDES, load_motion

    need = load_motion(motion).required_action_scale()
    out = [*SCRIPTED_TASK_OVERRIDES.get(motion, []), *overrides]
    if float(env_config(task, 1, out).task.action_scale) < need:
        out.append(f"task.action_scale={need:.6g}")
    return out


def run_scripted_eval(motion: str, task: str, episodes: int = 10, overrides: list[str] = (),
                      out: str | None = None, seed: int = 0) -> tuple[str, dict]:
    """(task, the task's thesis metrics) for a scripted keyframe motion (bezlab/motion/keyframes_data);
    writes <out>.json and <out>.md."""
    import torch

    from bezlab.envs.factory import env_config, env_from_config
    from bezlab.evaluation.metrics import evaluate, write_reports
    from bezlab.evaluation.policy import profile_of
    from bezlab.motion.keyframes import KeyframePlayer, load_motion

    if int(episodes) <= 0:
        raise ValueError(f"episodes must be positive, got {episodes}")
    torch.set_num_threads(1)
    base = scripted_overrides(motion, task, overrides)
    player = KeyframePlayer(load_motion(motion))

    def make_env(extra):
        env = env_from_config(env_config(task, int(episodes), [*base, *extra]), seed=seed)
        player.bind(env)
        return env

    results = {"profile": profile_of(env_config(task, 1, base)), "attempts": int(episodes),
               **evaluate(task, make_env, player)}
    if out:
        write_reports(task, results, out, label=f"scripted {motion}")
    return task, results


@clear_errors("bezlab-eval")
def eval_main(argv: list[str] | None = None) -> None:
    from bezlab.evaluation.metrics import markdown_table
    from bezlab.evaluation.transfer import gap_table, physics_overrides

    opts, overrides = parse(sys.argv[1:] if argv is None else argv, EVAL_KEYS, "bezlab-eval")
    if opts["scripted"] is not None:
        task, results = run_scripted_eval(opts["scripted"], opts["task"], opts["episodes"], overrides,
                                          opts["out"], opts["seed"])
        print(f"scripted {opts['scripted']} on task {task}, overrides: "
              f"{' '.join(scripted_overrides(opts['scripted'], task, overrides))}")
        print(markdown_table(task, results, label=f"scripted {opts['scripted']}"))
        print(OmegaConf.to_yaml(OmegaConf.create({"json": results})))
        return
    if opts["style"]:  # the clips to judge against, checked before any episode runs
        from bezlab.evaluation.style import judge_checkpoint, reference_clips

        clips = reference_clips(opts["checkpoint"], opts["clips"])
    task, results = run_eval(opts["checkpoint"], opts["episodes"], overrides, opts["out"], opts["seed"])
    if opts["style"]:
        scores = judge_checkpoint(opts["checkpoint"], clips=clips, seed=opts["seed"])
        print(f"style under a fresh judge (1 = like the clips): trained {scores['trained']:.3f}, "
              f"untrained {scores['untrained']:.3f}; nearest clip pose, RMS joint angle: trained "
              f"{scores['trained_joint_rms_rad']:.3f} rad, untrained {scores['untrained_joint_rms_rad']:.3f} rad")
        results = {**results, "style_trained": scores["trained"], "style_untrained": scores["untrained"],
                   **{f"pose_{k}": v for k, v in scores.items() if k.endswith(("_rad", "_m"))}}
        from bezlab.evaluation.imitation import imitation_of_checkpoint

        seen = imitation_of_checkpoint(opts["checkpoint"], clips, seed=opts["seed"])
        print(f"imitation of the deterministic motion: joint-angle W1 {seen['joint_w1_rad']:.3f} rad, clip "
              f"coverage {seen['coverage_rad']:.3f} rad, foot-height W1 {seen['feet_height_w1_m'] * 1000:.1f} mm "
              "(0 = the clip's poses in the clip's proportions)")
        results |= {f"imitation_{k}": v for k, v in seen.items()}
    if opts["physics"] is None:
        print(markdown_table(task, results))
        print(OmegaConf.to_yaml(OmegaConf.create({"json": results})))
        return
    # held-out physics: the same attempts in a profile the policy never trained on, and the gap
    profile = str(opts["physics"])
    held_out_out = f"{opts['out']}_{profile}" if opts["out"] else None
    _, held_out = run_eval(opts["checkpoint"], opts["episodes"], [*overrides, *physics_overrides(profile)],
                           held_out_out, opts["seed"])
    print(gap_table(results, held_out, profile))
    print(OmegaConf.to_yaml(OmegaConf.create({"json": {"training": results, profile: held_out}})))


def run_play(checkpoint: str, steps: int = 600, out: str | None = None, overrides: list[str] = (),
             seed: int = 0, robot: int = 0) -> dict:
    """Record a deterministic rollout of the checkpoint's policy to a Rerun .rrd file."""
    import torch
    from torchrl.envs.utils import ExplorationType, set_exploration_type

    from bezlab.evaluation.policy import load_policy
    from bezlab.viz.recorder import record_rollout

    torch.set_num_threads(1)
    env, actor, _ = load_policy(checkpoint, max(1, int(robot) + 1), overrides, seed)
    run_dir = Path(checkpoint) if Path(checkpoint).is_dir() else Path(checkpoint).parent
    path = Path(out) if out else run_dir / "rollout.rrd"
    with set_exploration_type(ExplorationType.DETERMINISTIC):
        return record_rollout(env, actor, str(path), steps=int(steps), env_index=int(robot))


@clear_errors("bezlab-play")
def play_main(argv: list[str] | None = None) -> None:
    opts, overrides = parse(sys.argv[1:] if argv is None else argv, PLAY_KEYS, "bezlab-play")
    if opts["out"] is None and opts["policy"] is not None:  # never write into the installed package
        opts["out"] = f"{opts['policy']}.rrd"
    summary = run_play(opts["checkpoint"], opts["steps"], opts["out"], overrides, opts["seed"], opts["robot"])
    print(f"wrote {summary['path']} ({summary['steps']} steps, return {summary['return']:.3f}, "
          f"fell: {summary['fell']}); open it with: rerun {summary['path']}")


def export_main(argv: list[str] | None = None) -> None:
    from bezlab.deploy.export import EXPORT_KEYS, export

    opts, overrides = parse(sys.argv[1:] if argv is None else argv, EXPORT_KEYS, "bezlab-export")
    out = None if opts["out"] is None else str(opts["out"])
    if out is None and opts["policy"] is not None:  # never write into the installed package
        out = f"{opts['policy']}.onnx"
    try:
        onnx_path, json_path = export(str(opts["checkpoint"]), out, overrides, int(opts["opset"]))
    except FileNotFoundError as err:
        raise SystemExit(f"bezlab-export: {err}") from None
    meta = json.loads(json_path.read_text())
    terms = ", ".join(f"{t['name']}[{t['size']}]" for t in meta["observation"])
    print(f"wrote {onnx_path} and {json_path}: {meta['task']} policy, obs_dim {meta['obs_dim']} "
          f"({terms}), {meta['control_hz']:g} Hz, action_scale {meta['action_scale']}, "
          f"frozen {meta['frozen_joints']}")


def retarget_main(argv: list[str] | None = None) -> int:
    """bezlab-retarget: key=value arguments (bezlab.motion.retarget.cli.KEYS), e.g.
    `source=humanoid3d_walk format=deepmimic out=walk.npz`, run by bezlab.motion.retarget.cli.run."""
    from bezlab.motion.retarget import cli as retarget_cli

    opts, _ = parse_keys(sys.argv[1:] if argv is None else argv, retarget_cli.KEYS, "bezlab-retarget",
                         doc=retarget_cli.__doc__, helps=retarget_cli.HELP, kinds=retarget_cli.KINDS)
    return retarget_cli.run(opts, robot=robot_profile(opts["robot"], "bezlab-retarget"))


RECORD_KEYS = {"checkpoint": None, "policy": None, "out": None, "robots": 16, "seconds": 5.0, "seed": 0,
               "name": None, "min_flights": 1}


@clear_errors("bezlab-record")
def record_main(argv: list[str] | None = None) -> None:
    """bezlab-record: a policy's best standing attempt as a reference clip, kept only if its servo
    targets played back open loop hold up (bezlab.evaluation.record), e.g.
    `bezlab-record checkpoint=outputs/hop out=hop.npz robots=16 seconds=5`."""
    from bezlab.evaluation.record import record

    opts, overrides = parse(sys.argv[1:] if argv is None else argv, RECORD_KEYS, "bezlab-record")
    if opts["out"] is None:
        raise SystemExit("bezlab-record: give out=<clip.npz>")
    path, proof = record(opts["checkpoint"], opts["out"], int(opts["robots"]), float(opts["seconds"]),
                         int(opts["seed"]), overrides, opts["name"], int(opts["min_flights"]))
    print(f"wrote {path}: {json.dumps(proof)}")


def robot_profile(name: str | None, command: str):
    """The robot config `robot=<name>` names (conf/robot/<name>.yaml composed), None for none given."""
    if name is None:
        return None
    from bezlab.envs.factory import available, compose_config

    if name not in available("robot"):
        raise SystemExit(f"{command}: robot= must be one of {', '.join(available('robot'))}, got {name!r}")
    return compose_config("env", [f"robot={name}"]).robot

"""bezlab-retarget: retarget a human motion-capture clip onto Bez and write it if it validates.

    bezlab-retarget list=true                                       # DeepMimic clips in pybullet_data
    bezlab-retarget source=humanoid3d_walk format=deepmimic out=walk.npz
    bezlab-retarget source=capture.bvh format=bvh out=mine.npz      # CMU/SFU-style BVH
    bezlab-retarget source=capture.bvh out=mine.npz bvh_scale=0.01 bvh_up=z start=1.5 end=4
    bezlab-retarget source=humanoid3d_jump out=jump_pd.npz robot=thesis_pd    # judged for the PD drive

Arguments are key=value, like every bezlab entry point; `bezlab.cli.retarget_main` reads them
(`KEYS`, `KINDS`) and `run` here does the work. The method is `bezlab.motion.retarget.core.retarget`
(the module docstring walks through the steps).
"""

from __future__ import annotations

import json
from pathlib import Path

from bezlab.motion.retarget import sources as S
from bezlab.motion.retarget.core import RetargetError, RetargetOptions, retarget
from bezlab.motion.validate import clip_summary

DESCRIPTION = ("Retarget human motion capture onto Bez: "
               "`bezlab-retarget source=<clip> format=deepmimic|bvh out=clip.npz`.")

# The keys of the command line, their defaults, what each must be and what it does.
KEYS = {"source": None, "format": None, "out": None, "force": False, "list": False, "fps": 120.0,
        "start": None, "end": None, "name": None, "amplitude": None, "time_stretch": None, "no_auto": False,
        "backend": "auto", "smooth": RetargetOptions.smooth, "bvh_scale": None, "bvh_up": "y", "robot": None,
        "max_time_stretch": RetargetOptions.max_time_stretch, "max_seconds": RetargetOptions.max_seconds}
KINDS = {"source": str, "format": ("deepmimic", "bvh"), "out": str, "force": bool, "list": bool, "fps": float,
         "start": float, "end": float, "name": str, "amplitude": float, "time_stretch": float, "no_auto": bool,
         "backend": ("auto", "mink", "dls"), "smooth": float, "bvh_scale": float, "bvh_up": ("y", "z"), "robot": str,
         "max_time_stretch": float, "max_seconds": float}
HELP = {
    "source": "a clip file, or a DeepMimic clip name in pybullet_data (humanoid3d_jump)",
    "format": "deepmimic or bvh (default: from the suffix)",
    "out": "write the clip (.npz) if it passes the validator",
    "force": "write out= even if the validator complains",
    "list": "list the DeepMimic clips of the installed pybullet_data",
    "fps": "frames per second of the clip written",
    "start": "where to begin, in s of the source clip",
    "end": "where to stop, in s of the source clip",
    "name": "the clip's name",
    "amplitude": "fraction of the leg-length scaling kept (default: auto)",
    "time_stretch": "slow down beyond Froude (default: auto)",
    "no_auto": "do not rebuild slower/smaller for servo limits",
    "backend": "IK: auto, mink or dls",
    "smooth": "s, low-pass sigma",
    "bvh_scale": "metres per BVH unit (default: guessed)",
    "bvh_up": "the BVH's up axis: y or z",
    "robot": "the robot profile (conf/robot: bez, thesis_pd) whose servo speeds and torques the clip must fit",
    "max_time_stretch": "the most the automatic slow-down may slow the clip (then it is refused)",
    "max_seconds": "wall-clock budget of the automatic rounds (then the clip is refused)",
}


def run(options: dict, robot=None) -> int:
    """bezlab-retarget with its options (`KEYS`, as checked by bezlab.cli.parse_keys): 0 if the clip
    validates (and is written where out= is given), 1 if it was refused or has problems. `robot` is
    the config of the profile `robot=` names (composed by bezlab.cli, which reads the configs)."""
    args = {**KEYS, **options}
    if args["list"]:
        clips = S.list_deepmimic_clips()
        if not clips:
            print("no pybullet_data found (pip install -e '.[retarget]' installs pybullet)")
        for c in clips:
            print(f"{c.stem}\t{c}")
        return 0
    if not args["source"]:
        raise SystemExit("bezlab-retarget: give a source clip: source=<clip file or DeepMimic name> (or list=true)")
    try:  # a file that is no clip of either format: a usage error naming it, not a traceback
        human = S.read_source(args["source"], args["format"], scale=args["bvh_scale"], up=args["bvh_up"])
    except (ValueError, FileNotFoundError) as err:
        raise SystemExit(f"bezlab-retarget: {err}") from None
    opts = RetargetOptions(fps=args["fps"], amplitude=args["amplitude"], time_stretch=args["time_stretch"],
                           auto_limits=not args["no_auto"], backend=args["backend"], smooth=args["smooth"],
                           start=args["start"], end=args["end"], max_time_stretch=args["max_time_stretch"],
                           max_seconds=args["max_seconds"])
    try:
        res = retarget(human, opts, name=args["name"], verbose=True, robot=robot, profile=args["robot"])
    except RetargetError as err:  # refused, with the joint, frame and speed it needed
        if err.clip is not None:  # what the best attempt would have been (airborne time, foot clearance)
            print(json.dumps({"best_attempt": clip_summary(err.clip)}, default=float))
        print(f"refused: {err}")
        return 1
    summary = clip_summary(res.clip)
    info = {k: res.info[k] for k in ("ik_backend", "length_scale", "amplitude", "effective_scale", "froude_time_scale",
                                     "time_stretch", "time_scale", "flights")}
    print(json.dumps({"summary": summary, "retarget": info}, default=float))
    if res.problems:
        print(f"validator: {len(res.problems)} problem(s)" + (f" for robot={args['robot']}" if args["robot"] else "") + ":")
        for p in res.problems:
            print(f"  - {p}")
    else:
        print("validator: no problems" + (f" for robot={args['robot']}" if args["robot"] else ""))
    if args["out"]:
        if res.problems and not args["force"]:
            print(f"not writing {args['out']} (use force=true to write it anyway)")
            return 1
        path = res.clip.save(Path(args["out"]))
        print(f"wrote {path}")
    return 0 if not res.problems else 1

"""bezlab-retarget: retarget a human motion-capture clip onto Bez and write it if it validates.

    bezlab-retarget --list                                        # DeepMimic clips in pybullet_data
    bezlab-retarget humanoid3d_walk --format deepmimic --out walk.npz
    bezlab-retarget capture.bvh --format bvh --out mine.npz       # CMU/SFU-style BVH

The method is `bezlab.motion.retarget.core.retarget` (the module docstring walks through the steps).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from bezlab.motion.retarget import sources as S
from bezlab.motion.retarget.core import RetargetError, RetargetOptions, retarget
from bezlab.motion.validate import clip_summary

DESCRIPTION = ("Retarget human motion capture onto Bez: "
               "`bezlab-retarget <source> --format deepmimic|bvh --out clip.npz`.")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="bezlab-retarget", description=DESCRIPTION)
    ap.add_argument("source", nargs="?", help="a clip file, or a DeepMimic clip name in pybullet_data (humanoid3d_jump)")
    ap.add_argument("--format", choices=("deepmimic", "bvh"), default=None, help="default: from the suffix")
    ap.add_argument("--out", type=Path, default=None, help="write the clip (.npz) if it passes the validator")
    ap.add_argument("--force", action="store_true", help="write --out even if the validator complains")
    ap.add_argument("--list", action="store_true", help="list the DeepMimic clips of the installed pybullet_data")
    ap.add_argument("--fps", type=float, default=120.0)
    ap.add_argument("--start", type=float, default=None, help="s of the source clip")
    ap.add_argument("--end", type=float, default=None, help="s of the source clip")
    ap.add_argument("--name", default=None)
    ap.add_argument("--amplitude", type=float, default=None, help="fraction of the leg-length scaling kept (default: auto)")
    ap.add_argument("--time-stretch", type=float, default=None, help="slow down beyond Froude (default: auto)")
    ap.add_argument("--no-auto", action="store_true", help="do not rebuild slower/smaller for servo limits")
    ap.add_argument("--backend", choices=("auto", "mink", "dls"), default="auto")
    ap.add_argument("--smooth", type=float, default=RetargetOptions.smooth, help="s, low-pass sigma")
    ap.add_argument("--bvh-scale", type=float, default=None, help="metres per BVH unit (default: guessed)")
    ap.add_argument("--bvh-up", choices=("y", "z"), default="y")
    args = ap.parse_args(argv)
    if args.list:
        clips = S.list_deepmimic_clips()
        if not clips:
            print("no pybullet_data found (pip install -e '.[retarget]' installs pybullet)")
        for c in clips:
            print(f"{c.stem}\t{c}")
        return 0
    if not args.source:
        ap.error("give a source clip (or --list)")
    try:  # a file that is no clip of either format: a usage error naming it, not a traceback
        human = S.read_source(args.source, args.format, scale=args.bvh_scale, up=args.bvh_up)
    except (ValueError, FileNotFoundError) as err:
        ap.error(str(err))
    opts = RetargetOptions(fps=args.fps, amplitude=args.amplitude, time_stretch=args.time_stretch,
                           auto_limits=not args.no_auto, backend=args.backend, smooth=args.smooth,
                           start=args.start, end=args.end)
    try:
        res = retarget(human, opts, name=args.name, verbose=True)
    except RetargetError as err:  # refused, with the joint, frame and speed it needed
        print(f"refused: {err}")
        return 1
    summary = clip_summary(res.clip)
    info = {k: res.info[k] for k in ("ik_backend", "length_scale", "amplitude", "effective_scale", "froude_time_scale",
                                     "time_stretch", "time_scale", "flights")}
    print(json.dumps({"summary": summary, "retarget": info}, default=float))
    if res.problems:
        print(f"validator: {len(res.problems)} problem(s):")
        for p in res.problems:
            print(f"  - {p}")
    else:
        print("validator: no problems")
    if args.out:
        if res.problems and not args.force:
            print(f"not writing {args.out} (use --force to write it anyway)")
            return 1
        path = res.clip.save(args.out)
        print(f"wrote {path}")
    return 0 if not res.problems else 1


if __name__ == "__main__":
    sys.exit(main())

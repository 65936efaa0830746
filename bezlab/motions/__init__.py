"""Scripted motions (keyframes): the team's pre-RL kick and get-ups, and a player that runs
them in a BezEnv as if they were a policy."""

from bezlab.motions.keyframes import (KeyframeMotion, KeyframePlayer, available_motions, load_motion,
                                      read_motion, write_motion)

__all__ = ["KeyframeMotion", "KeyframePlayer", "available_motions", "load_motion", "read_motion",
           "write_motion"]

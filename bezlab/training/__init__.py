"""Training pieces used by `bezlab-train`: models, checkpoints, episode statistics."""

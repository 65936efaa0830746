"""Training pieces used by `bezlab-train`: checkpoints, the run directory (lock, resume), sweeps,
episode statistics. The networks are `bezlab.nn`, the losses `bezlab.objectives`."""

"""Evaluation with the thesis's metrics: shared episode runner, per-task tables, transfer to held-out
physics, and the style judge of AMP policies (`style`)."""

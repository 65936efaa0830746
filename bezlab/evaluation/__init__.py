"""Evaluation with the thesis's metrics: shared episode runner, per-task tables."""

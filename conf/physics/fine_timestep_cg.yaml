# @package _global_
# Held-out physics: another timestep and solver (1/480 s, 4 substeps per control step; CG solver).
sim: {substeps: 4, solver: cg, iterations: 100}

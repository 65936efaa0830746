#!/usr/bin/env bash
# The thesis's 33 kick and 6 walk experiments at one budget per family, then their reports.
# Stoppable: run it again and finished jobs are skipped, unfinished ones continue (the sweep
# dirs are fixed). kick_22 ("+ checkpoint") trains after kick_21 in the same sweep by itself.
#
#   bash experiments/sweeps/thesis.sh [SWEEPS_DIR (default sweeps)] [FRAMES (default 500000)]
#
# Two jobs at a time on the joblib launcher, each on one core (sim.nthread=1, update_threads=1),
# one seed for every experiment and a second seed for kick_8, kick_24 and walk_3, which gives the
# seed spread the report's significance rule needs.
set -euo pipefail
cd "$(dirname "$0")/../.."
SWEEPS=${1:-sweeps}
FRAMES=${2:-500000}
PY=${PYTHON:-.venv/bin/python}
COMMON=(frames="$FRAMES" record.steps=0 eval.episodes=10 hydra/launcher=joblib hydra.launcher.n_jobs=2
        sim.nthread=1 update_threads=1)

"$PY" -m bezlab.train -m '+experiment/kick=glob(*,exclude=kick_base)' seed=0 "${COMMON[@]}" hydra.sweep.dir="$SWEEPS/kick"
"$PY" -m bezlab.train -m '+experiment/walk=glob(*,exclude=walk_base)' seed=0 "${COMMON[@]}" hydra.sweep.dir="$SWEEPS/walk"
"$PY" -m bezlab.train -m '+experiment/kick=kick_8,kick_24' seed=1 "${COMMON[@]}" hydra.sweep.dir="$SWEEPS/kick"
"$PY" -m bezlab.train -m '+experiment/walk=walk_3' seed=1 "${COMMON[@]}" hydra.sweep.dir="$SWEEPS/walk"

"$PY" -m bezlab.report path="$SWEEPS/kick" out=experiments/results name=kick_sweep
"$PY" -m bezlab.report path="$SWEEPS/walk" out=experiments/results name=walk_sweep

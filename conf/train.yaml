# bezlab-train: PPO on a Bez task. Compose with groups, e.g.
#   bezlab-train task=walk algo=ppo_isaac frames=20_000_000 logger=tensorboard
defaults:
  - env                  # task, sim, robot (conf/env.yaml)
  - algo: ppo
  - logger: csv
  - curriculum: none
  - _self_

num_envs: 128
seed: 0
frames: 3_000_000        # total environment steps (robots x control steps)
torch_threads: 1         # MuJoCo's batch threads take the cores while collecting
update_threads: 0        # torch threads during the PPO update, when MuJoCo's are idle (0: all cores)
resume: null             # a run directory or checkpoint.pt to continue from
resume_force: false      # resume from an older checkpoint than the run's latest (replacing it)
init_from: null          # a checkpoint whose policy (and normalisation) starts this run; policy:<name>: a shipped one
checkpoint_every: 20     # iterations between checkpoints (and one at the end)
collector:
  kind: sync             # sync: one process | multisync: MultiSyncCollector over `workers` processes
  workers: 2
eval:
  episodes: 10           # 0 skips the evaluation at the end
  seed: null             # the evaluation's seed; null: seed + 1000, so it never replays the training seed
record:
  steps: 600             # Rerun recording of one robot at the end (0: none)
  every: 0               # also record every this many iterations (0: only at the end)
hydra:
  run:                   # a resume goes on in the run's own directory (no new empty one)
    dir: ${bezlab_run_dir:${resume},outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}}
  output_subdir: ${bezlab_output_subdir:${resume}}   # .hydra, or .hydra/resume_<time> for a resume
  sweep:                 # a sweep job's folder is named by its overrides (kick_22__seed-1): jobs find each other
    subdir: ${bezlab_job_subdir:${hydra.overrides.task}}

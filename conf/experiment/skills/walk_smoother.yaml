# @package _global_
# Skill recipe: the default-servo walk of skills/walk_arrive_steady (its result: init_from_parent;
# policy:walk until 2026-12-21, run from it with the critic fitted to it: 0.66-0.67 m/s straight,
# 0.40-0.48 toward random goals, no fall in 160 attempts) trained on with the action-rate penalty twenty times heavier (-0.01 -> -0.2):
# at -0.04 (skills/walk_smooth) it cost 3 % of the return and did not smooth the legs. Its
# legs' actions change 0.15 a control step on average, against issue 12's 0.10 reference (the
# main job's walk); the speed targets have 10 % to spare straight, little toward random goals.
# Target (issue 12): leg |da| <= 0.10 and <= 14 % saturated, >= 0.6 m/s straight, >= 0.4 m/s
# toward random goals, fell <= 1/10.
experiment:
  name: skills/walk_smoother
  parent: skills/walk_arrive_steady
  init_from_parent: true
  change: "from walk_arrive_steady's result (policy:walk until 2026-12-21, run with its fitted critic): action_rate -0.01 -> -0.2, 1.5 M frames"
  note: "1.5 M frames, 8.4 min beside a few evaluations (one thread, sim.nthread=1; AMD EPYC, 2 vCPU), from policy:walk (its fitted critic included): eval seed 1000 0.678 m/s straight, 0.425 toward random goals, fell 0/10 and 0/10; seed 7 0.678 / 0.397, fell 0 and 0; seed 2 (40) 0.677 / 0.445, fell 0/40 and 3/40; leg |da| 0.130, 5.3-5.5 % saturated (policy:walk: 0.661-0.667 / 0.398-0.475, no fall in 60 and 60, |da| 0.15, 7.7 %). Held out (seed 7): strict_servo 0.578 / 0.332, fell 10/10 and 2/10; low_friction 0.694 / 0.371, fell 0 and 1; soft_contacts 0.625 / 0.369, fell 10/10 and 1/10: 2 % faster straight and a seventh smoother, but 3 turning falls in 40 and still over the 0.10 reference; held-out falls as before; not shipped"
  claim: ""
  changes: [frames, task.rewards.action_rate.weight]
init_from: null  # the parent's result (init_from_parent); its 2026-12-21 run read it as policy:walk, with the critic fitted to it
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 0
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.3
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -60.0}
    action_rate: {weight: -0.2}
  terminations:
    goal_reached: {time_out: true}

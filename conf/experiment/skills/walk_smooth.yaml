# @package _global_
# Skill recipe: the default-servo walk of skills/walk_arrive_steady (its result: init_from_parent;
# policy:walk until 2026-12-21, run from it with the critic fitted to it: 0.66-0.67 m/s straight,
# 0.40-0.48 toward random goals, no fall in 160 attempts) trained on with the action-rate penalty four times heavier (-0.01 -> -0.04). Its
# legs' actions change 0.15 a control step on average, against issue 12's 0.10 reference (the
# main job's walk); the speed targets have 10 % to spare straight, little toward random goals.
# Target (issue 12): leg |da| <= 0.10 and <= 14 % saturated, >= 0.6 m/s straight, >= 0.4 m/s
# toward random goals, fell <= 1/10.
experiment:
  name: skills/walk_smooth
  parent: skills/walk_arrive_steady
  init_from_parent: true
  change: "from walk_arrive_steady's result (policy:walk until 2026-12-21, run with its fitted critic): action_rate -0.01 -> -0.04, 1.5 M frames"
  note: "1.5 M frames, 8.6 min beside the test suite (one thread, sim.nthread=1; AMD EPYC, 2 vCPU), from policy:walk (its fitted critic included): eval seed 1000 0.598 m/s straight, 0.353 toward random goals, fell 0/10 and 1/10; leg |da| 0.146, 10.6 % saturated (policy:walk there: 0.661 / 0.429, |da| 0.15, 7.7 %): the penalty cost 13.5 of an episode's ~400 return (the squared change summed over 18 actions is ~1.2 a step), too little to smooth the legs, enough to slow the walk; not kept"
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
    action_rate: {weight: -0.04}
  terminations:
    goal_reached: {time_out: true}

# @package _global_
# Skill recipe: skills/walk_smoothest_steady (leg |da| 0.100, 8 % saturated, 0.62 m/s straight,
# 0.39-0.44 toward random goals, no turning fall in 60) trained on with the same rewards for 1.5 M
# frames more: its fall penalty had just doubled; does the random-goal walk win back its speed?
# Target (issue 12): leg |da| <= 0.10 and <= 14 % saturated, >= 0.6 m/s straight, >= 0.4 m/s
# toward random goals, fell <= 1/10.
experiment:
  name: skills/walk_smoothest_steady_more
  parent: skills/walk_smoothest_steady
  init_from_parent: true
  change: "walk_smoothest_steady once more, from its own result, 1.5 M frames"
  note: "1.5 M frames, 7.7 min beside the test suite (one thread, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_smoothest_steady's run (init_from=its checkpoint): eval seed 1000 0.651 m/s straight, 0.455 toward random goals, fell 0/10 and 1/10; seed 7 0.649 / 0.413, fell 0 and 0; seed 7 (40) 0.655 / 0.462, fell 0/40 and 1/40; seed 2 (40) 0.652 / 0.491, fell 0/40 and 0/40; leg |da| 0.078, 10.2-10.3 % saturated (walk_smoothest_steady: 0.616-0.623 / 0.392-0.441, |da| 0.100). Held out (seed 7): strict_servo 0.444 / 0.342, fell 4/10 and 3/10; low_friction 0.661 / 0.411, fell 0 and 2; soft_contacts 0.722 / 0.396, fell 10/10 and 2/10 (the walk it replaced: 10/10 and 2/10, 0 and 1, 10/10 and 4/10). Every training-physics target of issue 12 met on seeds 7, 1000 and 2, the smoothness reference (0.10, 14 %) included: shipped as policy:walk (2026-12-21, until the night: replaced by walk_symmetric_steady)"
  claim: ""
  changes: []
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 0
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}

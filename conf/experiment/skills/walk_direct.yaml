# @package _global_
# Skill recipe: the default walk in one run from scratch, with the rewards its three-stage chain
# (walk -> walk_arrive -> walk_arrive_steady, 9 M frames, 71 min) ended on: the goal a time-out
# (reaching it ends the attempt but keeps the value of walking on), the forward-velocity reward
# paid up to 0.7 m/s, fall -60, and the thesis's curriculum from a straight goal to mixed goals
# (70 % random once Bez reaches the straight goal in 80 % of its episodes).
# Target (issue 12): >= 0.6 m/s straight (LORM 0.488), >= 0.4 m/s toward random goals, fell <= 1/10,
# in one command of <= 60 min.
defaults:
  - override /curriculum: walk_mixed_goal
  - _self_

experiment:
  name: skills/walk_direct
  parent: skills/walk
  init_from_parent: false
  change: "walk from scratch with walk_arrive_steady's rewards (goal a time-out, fall -60, 70 % random goals after the straight stage), 4.5 M frames"
  note: "4.5 M frames, 25.8 min beside one training (AMD EPYC, one thread each), from scratch: eval seed 7 0.597 m/s straight, 0.400 toward random goals, fell 0/10 and 0/10; seed 1000 0.586 / 0.436, fell 0 and 0; seed 2 (40) 0.580 / 0.470, fell 0/40 and 4/40; leg |da| 0.14, 0.8 % saturated (policy:walk, the 71-min chain: 0.661-0.667 / 0.398-0.475, no falls): in a third of the time, 10 % slower straight, just under the 0.6 target; not shipped"
  claim: ""
  changes: [frames, task.params.fixed_share, task.rewards.fall.weight, task.terminations.goal_reached.time_out]
frames: 4_500_000
task:
  params:
    fixed_share: 0.3
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -60.0}
  terminations:
    goal_reached: {time_out: true}
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)

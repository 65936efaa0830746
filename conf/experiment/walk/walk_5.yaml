# @package _global_
# Walk experiment 5 (thesis appendix, "Walking Motion Experiments"): 3 + 100*goal + new distance height
# Note in the table: (none)
defaults:
  - walk_3
  - _self_

experiment:
  name: walk_5
  parent: walk_3
  init_from_parent: false
  change: "3 + 100*goal + new distance height"
  note: ""
  claim: ""
  changes: [task.rewards.goal_reached.weight, task.rewards.height.weight]
task:
  rewards:
    goal_reached: {weight: 100.0}   # 100 * goal
    # "new distance height": read as a penalty on the torso's distance from its ready height
    height: {weight: -1.0, target: 0.325}

# @package _global_
# Kick experiment 15 (thesis appendix, "Kicking Motion Experiments"): 13 + feet
# Note in the table: Stabilization is a little worse but does attempt flat feet more

defaults:
  - kick_13
  - _self_

experiment:
  name: kick_15
  parent: kick_13
  init_from_parent: false
  change: "13 + feet"
  note: "Stabilization is a little worse but does attempt flat feet more"
  claim: ""
  changes: [robot.feet, task.observations.foot_contacts.noise, task.rewards.ground.weight]
# "feet": the foot-pressure-sensor foot (soccerbot_box_sensor.urdf, the cleats), its 8 contact
# values in the observation, and the ground reward at 0.01 (experiment 17 scales it to 0.02)
robot:
  feet: cleats
task:
  observations:
    foot_contacts: {noise: 0.0}
  rewards:
    ground: {weight: 0.01}

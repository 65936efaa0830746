# @package _global_
# Kick experiment 25 (thesis appendix, "Kicking Motion Experiments"): 24 + feet
# Note in the table: (none)

defaults:
  - kick_24
  - _self_

experiment:
  name: kick_25
  parent: kick_24
  init_from_parent: false
  change: "24 + feet"
  note: ""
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

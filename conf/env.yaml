# The environment: a task, the physics and the robot. `bezlab.make_env` composes this file.
defaults:
  - task: walk
  - sim: default
  - robot: bez
  - randomization: none
  - physics: none        # a held-out profile on top of sim and robot (conf/physics/)
  - _self_

num_envs: 64
seed: 0

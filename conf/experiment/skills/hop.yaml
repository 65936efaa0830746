# @package _global_
# Skill recipe: repeated hops from a task reward (no AMP), the source of the jump reference clip
# that Bez can really perform (bezlab.evaluation.record: a rollout of this policy, kept only if
# played back through the physics it flies, lands and stays up). Pays every control step with both
# feet off the floor (airborne), staying up (alive, upright) and a little forward speed toward the
# goal 1 m ahead (the thesis's jump moves forward); a fall costs what 50 flights earn.
defaults:
  - override /task: jump
  - _self_

experiment:
  name: skills/hop
  parent: null
  init_from_parent: false
  change: "jump task, task reward only: airborne 1.0, alive 0.5, upright 0.3, forward speed capped at 0.2 m/s, fall -50"
  note: "jump/jump_hop (airborne 1.0, alive 0.2, 2 M frames): 1.6 flights, 0.059 m rise, 1.4 m backwards, fell 4/10; with velocity_forward 1.0: 3.8 flights, fell 10/10 by 1.2 s"
  claim: ""
  changes: []
frames: 3_000_000
task:
  rewards:
    airborne: {weight: 1.0}
    alive: {weight: 0.5}
    upright: {weight: 0.3}
    velocity_forward: {weight: 0.5, max_speed: 0.2}
    fall: {weight: -50.0, height: '${task.fall_height}'}
    action_rate: {weight: -0.01}
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)

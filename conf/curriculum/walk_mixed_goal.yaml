# The thesis's walk curriculum, keeping the first stage's skill: a fixed goal straight ahead until
# Bez reaches it in 80 % of the episodes (three iterations running), then half the episodes with
# that goal and half with a random goal in the 2 x 2 m box (task.params.goal_mode: mixed).
stages:
  - name: straight_goal
    set: {task.params.goal_mode: fixed}
  - name: mixed_goal
    when: {metric: episode/term_rate/goal_reached, above: 0.8, patience: 3}
    set: {task.params.goal_mode: mixed}
schedules: []

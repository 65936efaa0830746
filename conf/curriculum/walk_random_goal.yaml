# Thesis walk curriculum: a fixed goal straight ahead until Bez reaches it in 80 % of the
# episodes (three iterations running), then a random goal in a 2 x 2 m box around the start.
stages:
  - name: straight_goal
    set: {task.params.goal_mode: fixed}
  - name: random_goal
    when: {metric: episode/term_rate/goal_reached, above: 0.8, patience: 3}
    set: {task.params.goal_mode: random}
schedules: []

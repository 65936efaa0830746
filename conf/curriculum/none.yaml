# No curriculum: one stage, the task as configured.
stages: []
schedules: []

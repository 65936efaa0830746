# @package _global_
# Held-out physics: a slippery carpet, friction 0.5 instead of 1.0.
sim: {floor_friction: 0.5}

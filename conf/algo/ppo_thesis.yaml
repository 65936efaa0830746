# The thesis's hyperparameter table, as printed (Table "Hyperparameter for Neural network").
# Note GAE-lambda 0.99 and gamma 0.95 are swapped relative to the original code (ppo_isaac).
defaults:
  - ppo
  - _self_
hidden: [400, 200, 100]
activation: relu
minibatch: 32768
epochs: 5
lmbda: 0.99
gamma: 0.95
clip_epsilon: 0.2
lr: 3.0e-4
kl_target: null
critic_coef: 0.001
entropy_coef: 0.0

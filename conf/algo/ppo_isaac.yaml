# The original Isaac Gym / rl_games values (reference isaacgym_cfg/bez_walk_ppo.yaml): ELU,
# gamma 0.99, tau (lambda) 0.95, adaptive lr with KL 0.008, horizon 32, minibatch 32768,
# 5 mini-epochs, critic_coef 2, grad norm 1, reward scale 0.01. Run it with num_envs=4096.
# Not carried over: bounds_loss_coef 0.001 (its job here, keeping the pre-tanh mean where a
# saturated action's log-prob can be recomputed, is algo.loc_bound's), value normalisation and
# clipped value loss.
defaults:
  - ppo
  - _self_
activation: elu
horizon: 32
minibatch: 32768
epochs: 5
gamma: 0.99
lmbda: 0.95
clip_epsilon: 0.2
lr: 3.0e-4
kl_target: 0.008
critic_coef: 2.0
entropy_coef: 0.0
max_grad_norm: 1.0
reward_scale: 0.01
init_std: 1.0

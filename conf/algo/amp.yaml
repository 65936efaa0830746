# PPO + Adversarial Motion Priors (Peng et al. 2021): the reward is
# task_weight * task reward + style_weight * max(0, 1 - 0.25 (D(s, s') - 1)^2), D a discriminator
# of reference transitions (clips in bezlab/motion/data) against the policy's. The env gets its
# ("amp_obs") automatically. Jump: task=jump algo=amp. Walk with a style: task=walk algo=amp
# algo.amp.clips=[walk] algo.amp.task_weight=0.5 algo.amp.style_weight=0.5
defaults:
  - ppo
  - _self_
name: amp
amp:
  clips: [jump]
  hidden: [256, 128]          # Peng et al.: 1024-512; smaller for a 2-core CPU
  lr: 1.0e-4
  loss_type: lsq              # lsq (+1 data / -1 policy) | bce
  gradient_penalty_coef: 5.0  # on motion-data samples (w_gp / 2 with w_gp = 10)
  logit_reg_coef: 0.05
  weight_decay_coef: 1.0e-4
  reward_scale: 1.0
  buffer_size: 100000         # policy transitions replayed to the discriminator
  batch: 512
  task_weight: 0.0
  style_weight: 1.0
  discriminator_from: null    # a run dir or checkpoint: start from its discriminator
  train_discriminator: true   # false: hold the discriminator fixed (a stationary style reward)

# PPO tuned to learn on a 2-core CPU (bezlab's default). The thesis and the original code's
# values are the presets algo=ppo_thesis and algo=ppo_isaac.
name: ppo
hidden: [400, 200, 100]
lstm_hidden: null          # e.g. 128: the policy reads its observation through an LSTM
activation: elu
init_std: 0.3             # initial policy std (before the tanh squashing)
init_from_std: null       # with init_from: reset the policy's std to this (a fine-tune that explores less); null keeps the saved std
init_from_optim: false    # with init_from a run's checkpoint: start Adam's moments from its saved ones (a fresh Adam's first update jumps: KL ~0.2)
init_action_gain: 0.01    # scale of the initial output layer: start near the ready pose
horizon: 32               # control steps per robot per batch (frames per batch = num_envs x horizon)
epochs: 5
minibatch: 4096
gamma: 0.99
lmbda: 0.95
clip_epsilon: 0.2
lr: 3.0e-4
kl_target: 0.008          # adaptive learning rate (rl_games' rule); null keeps lr fixed
lr_min: 1.0e-5
lr_max: 1.0e-2
lr_schedule: constant     # linear: lr's ceiling (lr_max; lr itself without kl_target) falls to lr_min by the run's last frame
critic_coef: 1.0
critic_warmup: 0           # first updates that train the critic only (init_from a policy without one)
entropy_coef: 0.0
loss_critic_type: l2
max_grad_norm: 1.0
clip_grad: joint           # joint: one gradient norm over actor and critic; per_network: each clipped alone
update_precision: auto    # the update's hidden layers: float32, bfloat16 (CPU autocast: 2-3x faster matmuls where the CPU has native bf16) or auto (bfloat16 on such a CPU, else float32)
normalize_advantage: true
reward_scale: 1.0         # rewards are multiplied by this before the value estimate
symmetry_coef: 0.0        # mirror-symmetry loss (bezlab.objectives.symmetry): the mirrored state gets the mirrored action; 0 = off
loc_bound: 5.0             # the pre-tanh action mean held inside ±5 (5 tanh(loc / 5)), so that a saturated action's log-prob can be recomputed (past ~7 it cannot, and PPO blows up); null = no bound (policies trained before 2026-12-24 have none)
loc_bound_fallback: 5.0    # with loc_bound null: where the mean blows past ±6 and an update goes non-finite, the bezlab-train job goes on from its last checkpoint with loc_bound=5 (a warning says so; null = stop there)

"""PPO + AMP on the walk with a style clip, from bezlab's public API only.

    .venv/bin/python experiments/examples/ppo_amp_walk.py --frames 200000

The reward is 0.5 x the walk's task reward + 0.5 x the style reward of a discriminator that
tells the built-in walk clip from the policy's transitions.
"""
import argparse

from torchrl.collectors import Collector

import bezlab
from bezlab.envs.factory import compose_config
from bezlab.nn.models import make_actor_critic
from bezlab.objectives.amp import AMPStyle
from bezlab.objectives.ppo import PPO

parser = argparse.ArgumentParser()
parser.add_argument("--frames", type=int, default=200_000)
parser.add_argument("--robots", type=int, default=32)
args = parser.parse_args()

algo = compose_config("train", ["algo=amp", "algo.amp.clips=[walk]", "algo.amp.task_weight=0.5",
                                "algo.amp.style_weight=0.5", "algo.hidden=[64,64]", "algo.minibatch=512"]).algo
env = bezlab.make_env("walk", args.robots, amp=True, seed=0)          # adds ("amp_obs")
actor, critic, norm = make_actor_critic(env.obs_dim, env.action_spec, algo)
amp = AMPStyle(algo.amp, env.control_dt, seed=0)                        # discriminator + replay
ppo = PPO(actor, critic, norm, algo, extensions=[amp])                  # AMP shapes the reward
collector = Collector(env, actor, frames_per_batch=args.robots * algo.horizon, total_frames=args.frames)
for i, batch in enumerate(collector):
    metrics = ppo.update(batch)                                         # style reward, GAE, PPO, D steps
    collector.update_policy_weights_()
    print(f"{(i + 1) * batch.numel():>8} frames  style {metrics['amp/style_reward']:.3f}  "
          f"task {metrics['amp/task_reward']:.3f}  kl {metrics['kl']:.4f}")
collector.shutdown()

"""AMP is seen to imitate: on a clip Bez can perform (the built-in `hop`, recorded in the physics),
a short AMP run moves measurably closer to the clip than PPO on the task reward alone, by the
interpretable measures of bezlab.evaluation.imitation (rad of joint angle, m of foot height).
Both runs start half their robots in frames of the clip (reference-state initialisation, as AMP
trains), so that the style reward is the only difference between them."""

import pytest

from bezlab.envs.factory import compose_config
from bezlab.evaluation.imitation import imitation_scores
from bezlab.evaluation.style import policy_transitions
from bezlab.evaluation.policy import load_policy
from bezlab.train import train

pytestmark = pytest.mark.slow  # two short trainings

BASE = ["task=jump", "num_envs=32", "algo.horizon=16", "algo.minibatch=512", "algo.hidden=[64,64]",
        "eval.episodes=0", "record.steps=0", "task.episode_length_s=2.0", "frames=49152",
        "+task.events.reference_state={mode: reset, clips: [hop], share: 0.5}"]


def scores_after_training(run_dir, overrides):
    train(compose_config("train", BASE + overrides), run_dir)
    env, actor, _ = load_policy(str(run_dir), 16, ["+task.amp_observation=true"], seed=5)  # not the training seed
    return imitation_scores(policy_transitions(env, actor, 100, deterministic=True), ["hop"])


def test_amp_on_a_feasible_clip_gets_closer_to_it_than_ppo_on_the_task_reward(tmp_path):
    ppo = scores_after_training(tmp_path / "ppo", ["task.rewards.alive.weight=1.0"])  # stay up, no style
    amp = scores_after_training(tmp_path / "amp", ["algo=amp", "algo.amp.clips=[hop]", "algo.amp.hidden=[64,64]"])
    # measured at 49 k frames on an AMD EPYC, seeds 0 / 1 / 2: joint W1 0.225 / 0.235 / 0.236 vs
    # 0.343 / 0.464 / 0.420 rad, feet 0.011 / 0.018 / 0.019 vs 0.026 / 0.034 / 0.034 m. (Without
    # the clip starts the runs were chaotic: AMP's joint W1 came out 0.43 vs 0.44 on seed 0, 0.26
    # vs 0.47 on another machine.) Coverage is left out: the clip starts give both runs its poses.
    assert amp["joint_w1_rad"] < 0.8 * ppo["joint_w1_rad"], (amp, ppo)
    assert amp["feet_height_w1_m"] < ppo["feet_height_w1_m"], (amp, ppo)

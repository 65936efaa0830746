"""bezlab-train: PPO on a Bez task, in one loop that reads top to bottom.

    bezlab-train                                   # walk, CPU default (conf/train.yaml)
    bezlab-train algo=ppo_isaac num_envs=4096      # the original code's hyperparameters
    bezlab-train resume=outputs/2026-12-13/10-00-00  # continue a killed run
    bezlab-train -m algo.lr=1e-4,3e-4 seed=0,1     # a Hydra multirun sweep

Writes into the Hydra run directory: checkpoint.pt (atomically, every `checkpoint_every`
iterations and at the end), CSV/TensorBoard/W&B metrics, eval.json/eval.md and rollout.rrd.
"""

from __future__ import annotations

import time
from pathlib import Path

import hydra
import torch
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig, OmegaConf, open_dict
from torchrl.collectors import Collector, MultiSyncCollector
from torchrl.modules import set_recurrent_mode
from torchrl.objectives import ClipPPOLoss
from torchrl.objectives.value import GAE
from torchrl.record.loggers import get_logger
from tqdm import tqdm

from bezlab.curricula import Curriculum
from bezlab.envs.factory import config_dir, env_from_config
from bezlab.training import checkpoint
from bezlab.training.amp import AMPStyle
from bezlab.training.episodes import EpisodeTracker
from bezlab.training.models import lstm_of, make_actor_critic, recurrent_env


def make_collector(cfg: DictConfig, env, actor, frames: int):
    """A TorchRL collector: in this process (sync) or over worker processes (multisync)."""
    per_batch = cfg.num_envs * cfg.algo.horizon
    kind = cfg.collector.kind
    if kind == "sync":
        return Collector(env, actor, frames_per_batch=per_batch, total_frames=frames,
                         auto_register_policy_transforms=False)
    if kind == "multisync":
        workers = int(cfg.collector.workers)
        if cfg.curriculum.get("stages") or cfg.curriculum.get("schedules"):
            raise ValueError("a curriculum changes the env of this process only: use collector.kind=sync with it")
        plain = OmegaConf.to_container(cfg, resolve=True)
        makers = [EnvMaker(plain, seed=int(cfg.seed) + 1 + i) for i in range(workers)]
        return MultiSyncCollector(makers, actor, frames_per_batch=per_batch * workers,
                                  total_frames=frames, auto_register_policy_transforms=False)
    raise ValueError(f"collector.kind must be one of ['sync', 'multisync'], got {kind!r}")


class EnvMaker:
    """Picklable env factory for worker processes; each worker gets its own seed."""

    def __init__(self, cfg: dict, seed: int):
        self.cfg, self.seed = cfg, seed

    def __call__(self):
        torch.set_num_threads(1)
        cfg = OmegaConf.create(self.cfg)
        env = env_from_config(cfg, seed=self.seed)
        actor, _, _ = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)  # for an LSTM's primer
        return recurrent_env(env, actor)


def drop_logged_after(log_dir: Path, frames: int) -> None:
    """Remove CSV metric rows logged after `frames` (a killed run's batches past its last
    checkpoint): the resumed run logs those frames again, and each step should appear once."""
    for path in log_dir.rglob("*.csv"):
        lines = path.read_text().splitlines(keepends=True)
        kept = [line for line in lines if not line.strip() or float(line.split(",", 1)[0]) <= frames]
        if len(kept) != len(lines):
            path.write_text("".join(kept))


def adapt_lr(optim, kl: float, algo) -> float:
    """rl_games' adaptive rule: shrink lr when KL overshoots 2x the target, grow it below half."""
    lr = optim.param_groups[0]["lr"]
    if algo.kl_target is not None:
        if kl > 2.0 * algo.kl_target:
            lr = max(lr / 1.5, algo.lr_min)
        elif kl < 0.5 * algo.kl_target:
            lr = min(lr * 1.5, algo.lr_max)
        for group in optim.param_groups:
            group["lr"] = lr
    return lr


def train(cfg: DictConfig, run_dir: Path) -> dict:
    """Run PPO as configured; return the final metrics. Used by the Hydra app and the tests."""
    run_dir.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(int(cfg.torch_threads))
    torch.manual_seed(cfg.seed)
    resume = checkpoint.load(cfg.resume) if cfg.resume else None

    amp_cfg = cfg.algo.get("amp")
    if amp_cfg is not None:  # the discriminator reads ("amp_obs") from the env
        with open_dict(cfg):
            cfg.task.amp_observation = True
    base_env = env_from_config(cfg)
    actor, critic, norm = make_actor_critic(base_env.obs_dim, base_env.action_spec, cfg.algo)
    env = recurrent_env(base_env, actor)  # adds the LSTM's state to the env for an LSTM policy
    recurrent = lstm_of(actor) is not None
    if cfg.init_from and not resume:  # warm start: an earlier stage's policy and normalisation
        start = checkpoint.load(cfg.init_from)
        actor.load_state_dict(start["actor"])
        critic.load_state_dict(start["critic"])
    loss_fn = ClipPPOLoss(actor, critic, clip_epsilon=cfg.algo.clip_epsilon,
                          entropy_coeff=cfg.algo.entropy_coef, critic_coeff=cfg.algo.critic_coef,
                          loss_critic_type=cfg.algo.loss_critic_type,
                          normalize_advantage=cfg.algo.normalize_advantage)
    advantage = GAE(gamma=cfg.algo.gamma, lmbda=cfg.algo.lmbda, value_network=critic)
    optim = torch.optim.Adam(loss_fn.parameters(), lr=cfg.algo.lr)
    amp = AMPStyle(amp_cfg, base_env.sim.control_dt, cfg.seed) if amp_cfg is not None else None

    frames_done, iteration, minutes_before = 0, 0, 0.0
    if resume:  # same frame count, optimiser state and normalisation as when it stopped
        actor.load_state_dict(resume["actor"])
        critic.load_state_dict(resume["critic"])
        optim.load_state_dict(resume["optim"])
        frames_done, iteration = resume["frames"], resume["iteration"]
        minutes_before = resume.get("minutes", 0.0)
        if amp is not None:
            amp.load_state_dict(resume["amp"])
    remaining = int(cfg.frames) - frames_done
    if remaining <= 0:
        raise ValueError(f"frames={cfg.frames} is already reached ({frames_done} done)")

    if resume and cfg.logger.backend == "csv":
        drop_logged_after(run_dir / "train", frames_done)
    logger = get_logger(cfg.logger.backend, logger_name=str(run_dir), experiment_name="train",
                        **({"project": cfg.logger.project} if cfg.logger.backend == "wandb" else {}))
    workers = int(cfg.collector.workers) if cfg.collector.kind == "multisync" else 1
    tracker = EpisodeTracker(cfg.num_envs * workers, [t.name for t in base_env.reward_terms],
                             [t.name for t in base_env.term_terms])
    curriculum = Curriculum(cfg.curriculum, base_env)
    if resume and "curriculum" in resume:
        curriculum.load_state_dict(resume["curriculum"])
    collector = make_collector(cfg, env, actor, remaining)

    def save(final: bool = False, path: Path = run_dir / "checkpoint.pt") -> None:
        checkpoint.save_atomic({
            "actor": actor.state_dict(), "critic": critic.state_dict(), "optim": optim.state_dict(),
            "frames": frames_done, "iteration": iteration, "final": final,
            "config": OmegaConf.to_container(cfg, resolve=True), "obs_dim": base_env.obs_dim,
            "curriculum": curriculum.state_dict(),
            "minutes": minutes_before + (time.perf_counter() - start_time) / 60,
            **({"amp": amp.state_dict()} if amp is not None else {}),
        }, path)

    start_time, last_return, metrics = time.perf_counter(), float("nan"), {}
    t_last = start_time
    bar = tqdm(total=int(cfg.frames), initial=frames_done, unit="frames", dynamic_ncols=True)
    for batch in collector:
        t_collected = time.perf_counter()
        frames_done += batch.numel()
        iteration += 1
        episodes = tracker.update(batch.reshape(-1, batch.shape[-1]))  # [robots, T] over workers
        last_return = episodes.get("episode/return", last_return)
        for event in curriculum.update(frames_done, episodes):  # stage switches, schedules
            bar.write(f"curriculum: {event}")
            logger.log_scalar("curriculum/stage_switch", float(curriculum.index), step=frames_done)
            save(path=run_dir / f"stage_{curriculum.index - 1}_{curriculum.stages[curriculum.index - 1].name}.pt")

        # PPO update: normalisation statistics, GAE, then epochs of shuffled minibatches.
        amp_metrics = amp.add_style_reward(batch) if amp is not None else {}  # style reward
        norm.update(batch["observation"])
        batch["next", "reward"] = batch["next", "reward"] * cfg.algo.reward_scale
        with torch.no_grad():
            advantage(batch)
        # minibatches of single steps, or of whole robot rows [b, T] for a recurrent policy
        data = batch.reshape(-1, batch.shape[-1]) if recurrent else batch.reshape(-1)
        rows = max(1, cfg.algo.minibatch // data.shape[-1]) if recurrent else cfg.algo.minibatch
        kls = []
        for _ in range(cfg.algo.epochs):
            for idx in torch.randperm(data.shape[0]).split(rows):
                with set_recurrent_mode(recurrent):
                    out = loss_fn(data[idx])
                loss = sum(v for k, v in out.items() if k.startswith("loss_"))
                optim.zero_grad()
                loss.backward()
                grad_norm = torch.nn.utils.clip_grad_norm_(loss_fn.parameters(), cfg.algo.max_grad_norm)
                optim.step()
                kls.append(float(out["kl_approx"]))
                if amp is not None:  # a discriminator step beside each PPO minibatch
                    amp_metrics |= amp.update()
            lr = adapt_lr(optim, sum(kls[-3:]) / len(kls[-3:]), cfg.algo)
        collector.update_policy_weights_()

        now = time.perf_counter()
        metrics = {
            **episodes, "frames": frames_done, "iteration": iteration,
            "fps": batch.numel() / (now - t_last),  # collection and update together
            "loss/objective": float(out["loss_objective"].detach()),
            "loss/critic": float(out["loss_critic"].detach()),
            "kl": sum(kls) / len(kls), "lr": lr, "grad_norm": float(grad_norm),
            "policy_std": float(batch["scale"].mean()),
            "update_s": now - t_collected, "minutes": minutes_before + (now - start_time) / 60,
            **curriculum.values(), **amp_metrics,
        }
        t_last = now
        for key, value in metrics.items():
            logger.log_scalar(key, float(value), step=frames_done)
        bar.update(batch.numel())
        bar.set_postfix(fps=f"{metrics['fps']:.0f}", ret=f"{last_return:.2f}", kl=f"{metrics['kl']:.4f}")
        if iteration % cfg.checkpoint_every == 0:
            save()
        if cfg.record.every and iteration % cfg.record.every == 0:
            record_during_training(cfg, actor, run_dir / f"rollout_{iteration:05d}.rrd")
    collector.shutdown()
    bar.close()
    save(final=True)
    metrics["return"] = last_return
    return metrics


def record_during_training(cfg: DictConfig, actor, path: Path) -> None:
    """A deterministic rollout of the current policy on one fresh robot, to a Rerun file."""
    from torchrl.envs.utils import ExplorationType, set_exploration_type

    from bezlab.viz.recorder import record_rollout

    env = env_from_config(OmegaConf.merge(cfg, {"num_envs": 1}), seed=cfg.seed)
    with set_exploration_type(ExplorationType.DETERMINISTIC):
        record_rollout(env, actor, str(path), steps=cfg.record.steps)


def run_dir_of(cfg: DictConfig) -> Path:
    if cfg.resume:
        path = Path(cfg.resume)
        return path.parent if path.is_file() else path
    return Path(HydraConfig.get().runtime.output_dir)


@hydra.main(config_path=str(config_dir()), config_name="train", version_base=None)
def main(cfg: DictConfig) -> float:
    from bezlab.cli import run_eval, run_play
    from bezlab.evaluation.metrics import markdown_table

    run_dir = run_dir_of(cfg)
    if cfg.resume:  # the killed run's config, with this command line's overrides on top
        saved = OmegaConf.create(checkpoint.load(cfg.resume)["config"])
        cfg = OmegaConf.merge(saved, OmegaConf.from_dotlist(
            [o.lstrip("+~") for o in HydraConfig.get().overrides.task if not o.startswith("~")]))
    metrics = train(cfg, run_dir)
    ckpt = run_dir / "checkpoint.pt"
    print(f"trained {metrics['frames']} frames in {metrics['minutes']:.1f} min; "
          f"last episode return {metrics['return']:.3f}; checkpoint {ckpt}")
    if cfg.eval.episodes > 0:
        task, results = run_eval(str(ckpt), cfg.eval.episodes, out=str(run_dir / "eval"), seed=cfg.seed)
        print(markdown_table(task, results))
    if cfg.record.steps > 0:
        summary = run_play(str(ckpt), cfg.record.steps, str(run_dir / "rollout.rrd"), seed=cfg.seed)
        print(f"recording: rerun {summary['path']}")
    return float(metrics["return"])


if __name__ == "__main__":
    main()

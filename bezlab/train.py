"""bezlab-train: PPO on a Bez task, in one loop that reads top to bottom.

    bezlab-train                                   # walk, CPU default (conf/train.yaml)
    bezlab-train algo=ppo_isaac num_envs=4096      # the original code's hyperparameters
    bezlab-train resume=outputs/2026-12-13/10-00-00  # continue a killed run
    bezlab-train -m algo.lr=1e-4,3e-4 seed=0,1     # a Hydra multirun sweep

Writes into the Hydra run directory: checkpoint.pt (atomically, every `checkpoint_every`
iterations and at the end), CSV/TensorBoard/W&B metrics, eval.json/eval.md and rollout.rrd.
"""

from __future__ import annotations

import contextlib
import copy
import logging
import os
import time
from datetime import datetime
from pathlib import Path

import hydra
import torch
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig, OmegaConf, open_dict
from torchrl.collectors import Collector, MultiSyncCollector
from torchrl.record.loggers import get_logger
from tqdm import tqdm

from bezlab.curricula import Curriculum
from bezlab.curricula.curriculum import rewards_it_sets
from bezlab.envs.factory import compose_config, config_dir, env_from_config
from bezlab.nn.models import lstm_of, make_actor_critic, recurrent_env
from bezlab.objectives.amp.extension import AMPStyle
from bezlab.objectives.ppo import PPO
from bezlab.objectives.symmetry import Symmetry, SymmetryLoss
from bezlab.schema import check_train
from bezlab.training import checkpoint, sweep
from bezlab.training.episodes import EpisodeTracker
from bezlab.training.warm_start import check_optimizer_source, load_weights, warm_start, warm_start_optimizer
from bezlab.training.run_dir import (RunLock, check_resume_source, drop_logged_after, resumed_config,
                                      run_overrides)

log = logging.getLogger("bezlab.train")
# Above this share of unstable robot-steps in a batch, warn; above UNSTABLE_STOP for
# UNSTABLE_PATIENCE batches running, stop: nothing is learned from physics that keeps blowing up.
UNSTABLE_WARN, UNSTABLE_STOP, UNSTABLE_PATIENCE = 0.01, 0.5, 3
LOC_BLOWN = 6.0  # a pre-tanh action mean past this when the update went non-finite: the round trip broke


class MeanBlowUp(FloatingPointError):
    """A non-finite update of an unbounded policy whose pre-tanh action mean had gone past
    LOC_BLOWN (`loc`): the one stop `algo.loc_bound_fallback` can mend by bounding the mean."""

    def __init__(self, message: str, loc: float):
        super().__init__(message)
        self.loc = loc


def _resume_run_dir(resume, default: str) -> str:
    """hydra.run.dir: a resumed run goes on in its own directory, not in a new empty one."""
    if resume in (None, "", "None", "null"):
        return default
    path = Path(str(resume))
    return str(path.parent if path.suffix == ".pt" else path)


def _resume_subdir(resume) -> str:
    """hydra.output_subdir: a resume keeps the run's first .hydra/ and adds its own beside it."""
    if resume in (None, "", "None", "null"):
        return ".hydra"
    return f".hydra/resume_{datetime.now():%Y-%m-%d_%H-%M-%S}"


OmegaConf.register_new_resolver("bezlab_run_dir", _resume_run_dir, replace=True)
OmegaConf.register_new_resolver("bezlab_output_subdir", _resume_subdir, replace=True)
OmegaConf.register_new_resolver("bezlab_job_subdir", sweep.job_subdir, replace=True)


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

EVAL_SEED_OFFSET = 1000  # the end-of-run evaluation's seed is the training seed + this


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


def train(cfg: DictConfig, run_dir: Path, overrides: list[str] | None = None,
          launched: list[str] | None = None) -> dict:
    """Run PPO as configured; return the final metrics. Used by the Hydra app and the tests.
    `overrides` (the command line that made the run) is saved with each checkpoint, so that a
    resume can recompose the same config; `launched` (default: `overrides`) is the command line a
    sweep knows the run by. The config is checked before anything runs, and the run directory is
    held by one writer at a time."""
    check_train(cfg)
    run_dir = Path(run_dir)
    with RunLock(run_dir):
        return _train(cfg, run_dir, overrides, launched)


def init_source(init_from: str) -> str:
    """The checkpoint `init_from` names: a run dir or checkpoint file, or `policy:<name>`, a
    pretrained skill shipped in the package (bezlab.policies)."""
    if str(init_from).startswith("policy:"):
        from bezlab import policies

        return str(policies.path(str(init_from).split(":", 1)[1]))
    return str(init_from)


@contextlib.contextmanager
def torch_threads(n: int):
    """torch's intra-op thread count set to `n` inside the block, restored after it."""
    before = torch.get_num_threads()
    torch.set_num_threads(n)
    try:
        yield
    finally:
        torch.set_num_threads(before)


def _train(cfg: DictConfig, run_dir: Path, overrides: list[str] | None, launched: list[str] | None) -> dict:
    torch.set_num_threads(int(cfg.torch_threads))
    update_threads = int(cfg.get("update_threads", 0)) or os.cpu_count() or 1
    torch.manual_seed(cfg.seed)
    resume = checkpoint.load(cfg.resume) if cfg.resume else None
    if resume:  # never replace a later checkpoint, nor shorten the run's logs, unless told to
        check_resume_source(cfg.resume, resume, run_dir, bool(cfg.resume_force))
    start = checkpoint.load(init_source(cfg.init_from)) if cfg.init_from and not resume else None
    if cfg.algo.get("init_from_optim") and not resume:  # before any simulation: a source without moments
        check_optimizer_source(start, cfg.init_from)

    amp_cfg = cfg.algo.get("amp")
    with open_dict(cfg):
        if amp_cfg is not None:  # the discriminator reads ("amp_obs") from the env
            cfg.task.amp_observation = True
        # terms the curriculum switches on later are computed (and in the specs) from the start
        cfg.task.keep_rewards = sorted({*cfg.task.get("keep_rewards", []), *rewards_it_sets(cfg.curriculum)})
    base_env = env_from_config(cfg)
    actor, critic, norm = make_actor_critic(base_env.obs_dim, base_env.action_spec, cfg.algo, base_env.privileged_dim)
    for module in (actor, critic, norm):  # the env's device: sim.backend=warp on a GPU trains there end to end
        module.to(base_env.device)
    env = recurrent_env(base_env, actor)  # adds the LSTM's state to the env for an LSTM policy
    recurrent = lstm_of(actor) is not None
    if start is not None:  # warm start: an earlier stage's policy and normalisation
        warm_start(actor, critic, start, cfg, base_env.obs_dim, f"init_from={cfg.init_from}")
    amp = None
    if amp_cfg is not None:  # a discriminator to start from is read here, where the run dirs are
        judge = checkpoint.load(amp_cfg.discriminator_from) if amp_cfg.get("discriminator_from") else None
        amp = AMPStyle(amp_cfg, base_env.control_dt, cfg.seed, robot=cfg.robot, start=judge, device=base_env.device)
    extensions = [amp] if amp is not None else []
    if cfg.algo.get("symmetry_coef"):  # the same gait of both legs: a mirrored state gets the mirrored action
        maps = base_env.mirror_maps()
        extensions.append(Symmetry(SymmetryLoss(actor.module[0], maps["observation"], maps["action"],
                                                cfg.algo.symmetry_coef, base_env.free_joints)))
    ppo = PPO(actor, critic, norm, cfg.algo, extensions=extensions, recurrent=recurrent)
    if start is not None and cfg.algo.get("init_from_optim"):
        warm_start_optimizer(ppo.optim, start, f"init_from={cfg.init_from}")
    start = None  # spent: the source checkpoint's tensors need not live through the training

    frames_done, iteration, minutes_before = 0, 0, 0.0
    if resume:  # same frame count, optimiser state and normalisation as when it stopped
        load_weights(actor, resume["actor"], f"resume={cfg.resume}")
        load_weights(critic, resume["critic"], f"resume={cfg.resume}")
        ppo.optim.load_state_dict(resume["optim"])
        ppo.updates = int(resume.get("updates", resume["iteration"]))  # a critic warm-up is not redone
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
                             [t.name for t in base_env.term_terms], device=base_env.device)
    curriculum = Curriculum(cfg.curriculum, base_env)
    if resume and "curriculum" in resume:
        curriculum.load_state_dict(resume["curriculum"])
    curriculum.apply_schedules(frames_done)  # a bad path fails here; a resumed run starts where it was
    collector = make_collector(cfg, env, actor, remaining)
    plain_cfg = OmegaConf.to_container(cfg, resolve=True)  # plain containers: loads with weights_only
    if overrides is None and resume is not None:
        overrides = resume.get("overrides")
    # the command line that first launched the run: a sweep knows its job by it, also after a
    # resume that changed something (`resume=<run> algo.loc_bound=5`)
    launched = (resume.get("launched") or resume.get("overrides")) if resume is not None else (launched or overrides)

    def save(final: bool = False, path: Path = run_dir / "checkpoint.pt") -> None:
        for name, module in (("actor", actor), ("critic", critic)):  # never write a broken policy
            params = torch.cat([p.detach().reshape(-1) for p in module.parameters()])
            if not torch.isfinite(params).all():
                raise FloatingPointError(f"non-finite {name} parameters at iteration {iteration}: not saved; "
                                         f"the last good checkpoint is {run_dir / 'checkpoint.pt'}")
        checkpoint.save_atomic({
            "actor": actor.state_dict(), "critic": critic.state_dict(), "optim": ppo.optim.state_dict(),
            "frames": frames_done, "iteration": iteration, "updates": ppo.updates, "final": final,
            "config": plain_cfg, "overrides": overrides, "launched": launched, "obs_dim": base_env.obs_dim,
            "curriculum": curriculum.state_dict(),
            "minutes": minutes_before + (time.perf_counter() - start_time) / 60,
            **({"amp": amp.state_dict()} if amp is not None else {}),
        }, path)

    log.info("run %s: task %s, algo %s (update in %s), %d robots, %d of %d frames to go%s", run_dir, cfg.task.name,
             cfg.algo.name, "bfloat16" if ppo.autocast is not None else "float32", cfg.num_envs, remaining,
             int(cfg.frames), f" (resumed from {cfg.resume} at {frames_done})" if resume else "")
    progress = progress_logger()
    start_time, last_return, metrics, unstable_run = time.perf_counter(), float("nan"), {}, 0
    t_last = start_time
    bar = tqdm(total=int(cfg.frames), initial=frames_done, unit="frames", dynamic_ncols=True)
    try:
        for batch in collector:
            t_collected = time.perf_counter()
            frames_done += batch.numel()
            iteration += 1
            episodes = tracker.update(batch.reshape(-1, batch.shape[-1]))  # [robots, T] over workers
            last_return = episodes.get("episode/return", last_return)
            for event in curriculum.update(frames_done, episodes):  # stage switches, schedules
                bar.write(f"curriculum: {event}")
                log.info("curriculum: %s", event)
                logger.log_scalar("curriculum/stage_switch", float(curriculum.index), step=frames_done)
                save(path=run_dir / f"stage_{curriculum.index - 1}_{curriculum.stages[curriculum.index - 1].name}.pt")

            # Physics that blew up (reset by the env, never rewarded): say so, stop if it persists.
            unstable_rate = float(batch["next", "unstable"].float().mean())
            logger.log_scalar("unstable/rate", unstable_rate, step=frames_done)  # logged even if it stops here
            unstable_run = unstable_run + 1 if unstable_rate > UNSTABLE_STOP else 0
            if unstable_rate > UNSTABLE_WARN:
                message = (f"{unstable_rate:.1%} of the robot-steps of iteration {iteration} were physically "
                           "unstable (reset, unscored): check the robot/sim config")
                bar.write(f"warning: {message}")
                log.warning(message)
            if unstable_run >= UNSTABLE_PATIENCE:
                raise RuntimeError(f"stopped: over {UNSTABLE_STOP:.0%} of the robot-steps were unstable in "
                                   f"{UNSTABLE_PATIENCE} iterations running; the physics config blows up")

            # PPO update: extensions shape the reward (AMP's style), normaliser, GAE, minibatch epochs
            try:
                ppo.progress = frames_done / int(cfg.frames)  # lr_schedule's clock (frames, so a resume keeps it)
                with torch_threads(update_threads):  # the update has the cores MuJoCo used for collecting
                    update = ppo.update(batch)
            except FloatingPointError as err:
                loc = float(batch["loc"].abs().max())
                last = (f"the last good checkpoint is {run_dir / 'checkpoint.pt'}" if (run_dir / "checkpoint.pt").exists()
                        else "no checkpoint was written yet")
                stopped = f"{err} at iteration {iteration}: training stopped before the policy was changed by it; {last}"
                if loc > LOC_BLOWN and cfg.algo.get("loc_bound") is None:
                    raise MeanBlowUp(
                        f"{stopped}. The policy's pre-tanh action mean reached {loc:.1f}: past ~7 a saturated action's "
                        "log-prob cannot be recomputed in float32 and PPO's ratio and gradient are noise; go on with "
                        f"resume={run_dir} algo.loc_bound=5 (it holds the mean inside ±5, which leaves the actions "
                        "nearly as they were; a bezlab-train job does so itself with algo.loc_bound_fallback=5)",
                        loc) from None
                raise FloatingPointError(f"{stopped}. Look for a reward term or weight that overflows, or a learning "
                                         "rate that is too high.") from None
            collector.update_policy_weights_()

            now = time.perf_counter()
            metrics = {
                **episodes, "frames": frames_done, "iteration": iteration,
                "fps": batch.numel() / (now - t_last),  # collection and update together
                **update, "update_s": now - t_collected, "minutes": minutes_before + (now - start_time) / 60,
                **curriculum.values(),
            }
            t_last = now
            for key, value in metrics.items():
                logger.log_scalar(key, float(value), step=frames_done)
            progress.info("iteration %d: %d frames, return %.3f, fps %.0f, kl %.4f, unstable %.2f%%", iteration,
                          frames_done, last_return, metrics["fps"], metrics["kl"], 100 * unstable_rate)
            bar.update(batch.numel())
            bar.set_postfix(fps=f"{metrics['fps']:.0f}", ret=f"{last_return:.2f}", kl=f"{metrics['kl']:.4f}")
            if iteration % cfg.checkpoint_every == 0:
                save()
            if cfg.record.every and iteration % cfg.record.every == 0:
                record_during_training(cfg, actor, run_dir / f"rollout_{iteration:05d}.rrd")
    finally:
        collector.shutdown()
        bar.close()
    save(final=True)
    log.info("finished: %d frames, %d iterations, last episode return %.3f", frames_done, iteration, last_return)
    metrics["return"] = last_return
    return metrics


def progress_logger() -> logging.Logger:
    """A line per iteration into the run's log file (Hydra's train.log) and not onto the console,
    where the progress bar already shows it."""
    progress = logging.getLogger("bezlab.train.progress")
    progress.propagate = False
    progress.setLevel(logging.INFO)
    progress.handlers = [h for h in logging.getLogger().handlers if isinstance(h, logging.FileHandler)]
    return progress


def record_during_training(cfg: DictConfig, actor, path: Path) -> None:
    """A deterministic rollout of the current policy on one fresh robot, to a Rerun file."""
    from torchrl.envs.utils import ExplorationType, set_exploration_type

    from bezlab.viz.recorder import record_rollout

    # one robot on MuJoCo's C engine, with a CPU copy of the actor if it trains on a GPU
    env = env_from_config(OmegaConf.merge(cfg, {"num_envs": 1, "sim": {"backend": "c"}}), seed=cfg.seed)
    if next(actor.parameters()).device != env.device:
        actor = copy.deepcopy(actor).to(env.device)
    with set_exploration_type(ExplorationType.DETERMINISTIC):
        record_rollout(env, actor, str(path), steps=cfg.record.steps)


def run_dir_of(cfg: DictConfig) -> Path:
    if cfg.resume:
        path = Path(cfg.resume)
        return path.parent if path.is_file() else path
    return Path(HydraConfig.get().runtime.output_dir)


def run(cfg: DictConfig, run_dir: Path, overrides: list[str], sweep_dir: Path | None = None) -> float:
    """One job, start to end: skip it if it is finished, go on if it is not, train its parent
    experiment first if it starts from it, train, then evaluate and record. Returns the return."""
    if not cfg.resume:  # a sweep launched again into its own dir
        if sweep_dir is not None:  # in a sweep, a parallel job may be training it as its parent;
            sweep.wait_until_free(run_dir)  # alone, a busy dir is an error at once (RunLock below)
        saved = sweep.saved_run(run_dir, overrides)
        if sweep.is_finished(saved, int(cfg.frames)):
            print(f"already finished: {run_dir} ({saved['frames']} frames); skipped")
            log.info("already finished: skipped")
            return float("nan")
        if saved is not None:
            print(f"continuing the unfinished run in {run_dir} from {saved['frames']} frames")
            with open_dict(cfg):
                cfg.resume = str(run_dir)
    if cfg.resume:  # recompose the run's config: its own command line, then this one's on top
        resume = cfg.resume
        cfg, overrides = resumed_config(resume, checkpoint.load(resume), overrides,
                                        lambda o: compose_config("train", o))
        with open_dict(cfg):  # a sweep's job or a fallback resumes with no resume= on its command line
            cfg.resume = resume
    elif (cfg.get("experiment") or {}).get("init_from_parent") and not cfg.init_from:
        parent = sweep.parent_checkpoint(cfg, overrides, sweep_dir, lambda c, d, o: run(c, d, o, sweep_dir),
                                         lambda o: compose_config("train", o))
        with open_dict(cfg):
            cfg.init_from = parent
    try:
        metrics = train(cfg, run_dir, run_overrides(overrides) if overrides is not None else None)
    except MeanBlowUp as err:
        if cfg.algo.get("loc_bound_fallback") is None:
            log.error("training stopped: %s: %s", type(err).__name__, err)
            raise
        return _run_bounded(cfg, run_dir, overrides, sweep_dir, err)
    except Exception as err:  # the run's log says why it ended (bezlab-report shows the last line)
        log.error("training stopped: %s: %s", type(err).__name__, err)
        raise
    return _after_training(cfg, run_dir, metrics)


def _after_training(cfg: DictConfig, run_dir: Path, metrics: dict) -> float:
    """A trained job's summary, its evaluation (on another seed than training's) and recording."""
    from bezlab.cli import run_eval, run_play
    from bezlab.evaluation.metrics import markdown_table

    ckpt = run_dir / "checkpoint.pt"
    print(f"trained {metrics['frames']} frames in {metrics['minutes']:.1f} min; "
          f"last episode return {metrics['return']:.3f}; checkpoint {ckpt}")
    if cfg.eval.episodes > 0:
        eval_seed = cfg.seed + EVAL_SEED_OFFSET if cfg.eval.seed is None else int(cfg.eval.seed)
        if eval_seed == cfg.seed:
            log.warning("eval.seed=%d is the training seed: the evaluation replays training conditions", eval_seed)
        task, results = run_eval(str(ckpt), cfg.eval.episodes, out=str(run_dir / "eval"), seed=eval_seed)
        log.info("evaluation on seed %d", eval_seed)
        print(markdown_table(task, results))
    if cfg.record.steps > 0:
        summary = run_play(str(ckpt), cfg.record.steps, str(run_dir / "rollout.rrd"), seed=cfg.seed)
        print(f"recording: rerun {summary['path']}")
    return float(metrics["return"])


def _run_bounded(cfg: DictConfig, run_dir: Path, overrides: list[str] | None, sweep_dir: Path | None,
                 err: MeanBlowUp) -> float:
    """The job again after an unbounded policy's mean blew up, with `algo.loc_bound` set to
    `algo.loc_bound_fallback`: from its last checkpoint (what `resume=<run> algo.loc_bound=5`
    does by hand), or from its start where none was written. The saved command line gets the
    bound, so a later resume keeps it; a sweep still knows the job by the one that launched it."""
    bound = f"algo.loc_bound={float(cfg.algo.loc_bound_fallback):g}"
    resumable = (run_dir / "checkpoint.pt").exists()
    message = (f"the policy's pre-tanh action mean reached {err.loc:.1f} and the update went non-finite: going on "
               f"with {bound} (algo.loc_bound_fallback) from {'the last checkpoint' if resumable else 'the start'}")
    print(f"warning: {message}")
    log.warning(message)
    if resumable:
        with open_dict(cfg):
            cfg.resume = str(run_dir)
        return run(cfg, run_dir, [*(overrides or []), bound], sweep_dir)
    if cfg.logger.backend == "csv":
        drop_logged_after(run_dir / "train", 0)  # the blown try's rows: the new start logs its own
    launched = run_overrides(overrides) if overrides is not None else None
    with open_dict(cfg):
        cfg.algo.loc_bound = float(cfg.algo.loc_bound_fallback)
    try:  # a run with no command line (from Python) keeps none: a resume then reads its saved config
        metrics = train(cfg, run_dir, None if launched is None else [*launched, bound], launched)
    except Exception as again:
        log.error("training stopped: %s: %s", type(again).__name__, again)
        raise
    return _after_training(cfg, run_dir, metrics)


@hydra.main(config_path=str(config_dir()), config_name="train", version_base=None)
def main(cfg: DictConfig) -> float:
    hydra_cfg = HydraConfig.get()
    multirun = hydra_cfg.mode == RunMode.MULTIRUN
    return run(cfg, run_dir_of(cfg), list(hydra_cfg.overrides.task),
               Path(hydra_cfg.sweep.dir) if multirun else None)

if __name__ == "__main__":
    main()

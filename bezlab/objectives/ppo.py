"""PPO as an object (rsl_rl's shape, TorchRL's parts): `PPO(actor, critic, norm, algo).update(batch)`.

One update on a collected batch [N, T]: each extension shapes the reward (AMP's style reward,
RND's curiosity...), the observation normaliser takes the batch's statistics, the critic values
every step in one pass and TorchRL's `GAE` writes advantages and value targets from them, then
`epochs` of shuffled minibatches of `ClipPPOLoss` (its `loss_*` entries summed), gradient
clipping, one `Adam` step each, and after each epoch rl_games' KL-adaptive learning rate, under
a ceiling that `algo.lr_schedule: linear` lowers to lr_min as `ppo.progress` goes to 1. An
extension is any object with

    shape_reward(batch) -> dict of metrics   # before GAE: may rewrite ("next", "reward")
    update() -> dict of metrics              # after each PPO minibatch (e.g. a discriminator step)
    policy_loss(minibatch) -> dict of loss_* tensors  # optional: added to PPO's loss (symmetry)
    state_dict() / load_state_dict(state)    # saved with the run's checkpoint

`algo.update_precision` bfloat16 runs the loss's hidden layers under CPU autocast (weights,
optimiser, output layers and log-probs stay float32): on a CPU with native bf16 (`avx512_bf16`,
AMX) their matmuls run 2-3x faster. Rounded hidden layers still move a sampled action's log-prob
by a few hundredths (ratio std 0.03 at policy std 0.2, 0.08 at 0.12), so the update takes its
ratio against log-probs it recomputes itself (`behaviour_log_prob`). `auto` picks bf16 where the
CPU has it.

A non-finite loss or gradient raises `FloatingPointError` before the optimiser step, so the
policy is never changed by it.

    ppo = PPO(actor, critic, norm, cfg.algo, extensions=[AMPStyle(...)])
    for batch in collector:
        metrics = ppo.update(batch)
        collector.update_policy_weights_()
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import torch
from tensordict import TensorDictBase
from torchrl.modules import set_recurrent_mode
from torchrl.objectives import ClipPPOLoss
from torchrl.objectives.value import GAE

from bezlab.schema import CHOICES


def adapt_lr(optim: torch.optim.Optimizer, kl: float, algo: Mapping, ceiling: float | None = None) -> float:
    """rl_games' adaptive rule: shrink lr when KL overshoots 2x the target, grow it below half,
    never above `ceiling` (default lr_max). Without a KL target lr is fixed, at `ceiling` if given."""
    lr = optim.param_groups[0]["lr"]
    top = algo["lr_max"] if ceiling is None else ceiling
    if algo["kl_target"] is not None:
        if kl > 2.0 * algo["kl_target"]:
            lr = max(lr / 1.5, algo["lr_min"])
        elif kl < 0.5 * algo["kl_target"]:
            lr = lr * 1.5
        lr = min(lr, top)  # grown or not: a falling ceiling (lr_schedule=linear) pulls it down too
    elif ceiling is not None:
        lr = ceiling
    for group in optim.param_groups:
        group["lr"] = lr
    return lr


def lr_ceiling(algo: Mapping, progress: float) -> float | None:
    """The learning rate's ceiling at `progress` (the run's share of frames done, 0-1):
    `lr_schedule` linear falls from lr_max (lr without a KL target) to lr_min by the last frame
    (CleanRL's anneal_lr), so a run's last updates only polish; constant: None (no schedule)."""
    schedule = algo.get("lr_schedule", "constant")
    if schedule not in CHOICES["algo.lr_schedule"]:
        raise ValueError(f"algo.lr_schedule must be one of {list(CHOICES['algo.lr_schedule'])}, got {schedule!r}")
    if schedule == "constant":
        return None
    top = algo["lr_max"] if algo["kl_target"] is not None else algo["lr"]
    return top + (algo["lr_min"] - top) * min(max(progress, 0.0), 1.0)


def native_bf16() -> bool:
    """Whether this CPU multiplies bf16 matrices natively (oneDNN's check: avx512_bf16 or AMX)."""
    try:
        return torch.backends.mkldnn.is_available() and bool(torch.ops.mkldnn._is_mkldnn_bf16_supported())
    except (AttributeError, RuntimeError):  # a torch build without the check: assume not
        return False


def update_dtype(precision: str | None, device) -> torch.dtype | None:
    """The autocast dtype of the update for `algo.update_precision` (None: plain float32).
    auto: bfloat16 on a CPU with native bf16 matmuls (oneDNN's check), float32 elsewhere."""
    precision = precision or "float32"
    if precision not in CHOICES["algo.update_precision"]:
        raise ValueError(f"algo.update_precision must be one of {list(CHOICES['algo.update_precision'])}, "
                         f"got {precision!r}")
    cpu = torch.device(device).type == "cpu"
    if precision == "auto":
        precision = "bfloat16" if cpu and native_bf16() else "float32"
    if precision == "bfloat16" and not cpu:
        raise ValueError("algo.update_precision=bfloat16 is for the CPU update; on a GPU use float32 or auto")
    return torch.bfloat16 if precision == "bfloat16" else None


def autocast(dtype: torch.dtype | None):
    """The CPU autocast context of an update in `dtype` (`update_dtype`'s); None: plain float32."""
    return torch.autocast("cpu", dtype=dtype or torch.bfloat16, enabled=dtype is not None)


def check_finite(what: str, value: torch.Tensor) -> None:
    """FloatingPointError naming `what` if `value` (a scalar tensor) is NaN or inf."""
    if not torch.isfinite(value).all():
        raise FloatingPointError(f"non-finite {what} ({float(value):.3g})")


def minibatches(data: TensorDictBase, rows: int):
    """Shuffled minibatches of `rows` rows; a minibatch that holds the whole batch is the batch
    itself (a shallow copy for the loss to write into: shuffling a mean's terms changes nothing)."""
    if rows >= data.shape[0]:
        return [data.clone(False)]
    return (data[idx] for idx in torch.randperm(data.shape[0], device=data.device).split(rows))


LOG_GROUPS = ("reward_terms", "termination_terms", "randomization")  # the env's per-term logs


class PPO:
    """Clipped PPO with GAE over a TorchRL actor/critic; `update(batch)` returns its metrics."""

    def __init__(self, actor, critic, norm, algo: Mapping, extensions: Sequence = (), recurrent: bool = False):
        self.actor, self.critic, self.norm, self.algo = actor, critic, norm, algo
        self.extensions = list(extensions)
        self.recurrent = recurrent
        # updates that train the critic alone (a fresh critic under a pretrained actor would
        # otherwise push the actor with advantages that mean nothing yet)
        self.critic_warmup, self.updates = int(algo.get("critic_warmup", 0) or 0), 0
        self.progress = 0.0  # the run's share of frames done, set by the loop: lr_schedule reads it
        lr_ceiling(algo, 0.0)  # a bad lr_schedule fails here, before any simulation
        # without an entropy bonus the loss skips the TanhNormal's sampled entropy estimate (a
        # zero-weighted term still cost a sample, a log-prob and their backward every minibatch)
        self.loss = ClipPPOLoss(actor, critic, clip_epsilon=algo["clip_epsilon"],
                                entropy_bonus=bool(algo["entropy_coef"]),
                                entropy_coeff=algo["entropy_coef"], critic_coeff=algo["critic_coef"],
                                loss_critic_type=algo["loss_critic_type"],
                                normalize_advantage=algo["normalize_advantage"])
        # GAE reads the values `values()` writes: the critic runs once over the batch's T steps,
        # not twice over T (TorchRL's default evaluates s_t and s_t+1 apart)
        self.gae = GAE(gamma=algo["gamma"], lmbda=algo["lmbda"], value_network=None)
        # fused: one kernel over all parameters (3x faster a step on CPU than the per-tensor loop)
        self.optim = torch.optim.Adam(self.loss.parameters(), lr=algo["lr"], fused=True)
        self._clip_groups = self.clip_groups(algo.get("clip_grad", "joint"))
        device = next(iter(self.loss.parameters())).device
        self.autocast = update_dtype(algo.get("update_precision"), device)

    @torch.no_grad()
    def values(self, batch: TensorDictBase) -> None:
        """Write V(s_t) and V(s_t+1) into a batch [N, T]. Within an episode s_t+1 is the next
        step's s_t, so the critic reads the root observations once and the "next" ones only where
        an episode ended (a reset follows) and at the batch's last step."""
        keys = self.critic.in_keys
        value = self.critic(batch.select(*keys))["state_value"]
        # time is the batch's last dim ([robots, T] or [workers, robots, T])
        next_value = torch.cat([value[..., 1:, :], torch.zeros_like(value[..., :1, :])], dim=-2)
        ended = batch["next", "done"].squeeze(-1).clone()
        ended[..., -1] = True
        next_value[ended] = self.critic(batch["next"].select(*keys)[ended])["state_value"]
        batch["state_value"], batch["next", "state_value"] = value, next_value

    def advantage(self, batch: TensorDictBase) -> None:
        """Write the GAE advantage and value target into a batch [N, T]."""
        self.values(batch)
        with torch.no_grad():
            self.gae(batch)

    @torch.no_grad()
    def behaviour_log_prob(self, data: TensorDictBase) -> None:
        """Rewrite the batch's log-probs of its actions as the update's own arithmetic gives them
        at the weights that collected it. In bf16 a log-prob is off by a few hundredths (more as
        the std shrinks: std 0.12, a ratio std of 0.08 against float32's), so a ratio taken
        against the collector's float32 value would be noise before any step; against this one
        it starts at 1 and measures the update's change (RLHF trainers recompute them likewise)."""
        key = self.loss.tensor_keys.sample_log_prob
        with set_recurrent_mode(self.recurrent), autocast(self.autocast):
            dist = self.actor.get_dist(data.select(*self.actor.in_keys, strict=False))
            data[key] = dist.log_prob(data["action"]).to(data[key].dtype)

    def clip_groups(self, mode: str) -> list[list[torch.Tensor]]:
        """The parameter groups whose gradient norms are clipped one by one. `joint` (rsl_rl's
        way): actor and critic together. `per_network`: each alone, so that a critic whose loss
        is huge (a fall costing -1200) neither scales the actor's gradient down to nothing nor,
        when its loss drops, lets Adam's slow second moment turn the actor's returning
        gradient into a giant step (skills/kick_critic_steadiest diverged that way, KL 5-30)."""
        if mode not in CHOICES["algo.clip_grad"]:  # PPO is built from unchecked configs too
            raise ValueError(f"algo.clip_grad must be one of {list(CHOICES['algo.clip_grad'])}, got {mode!r}")
        params = list(self.loss.parameters())
        if mode == "joint":
            return [params]
        critic = {id(p) for p in self.loss.critic_network_params.values(True, True)}
        return [[p for p in params if id(p) not in critic], [p for p in params if id(p) in critic]]

    def update(self, batch: TensorDictBase) -> dict[str, float]:
        """Shape rewards, normalise, GAE, then epochs of minibatches; the batch is [N, T]."""
        algo = self.algo
        metrics: dict[str, float] = {}
        for ext in self.extensions:
            metrics |= ext.shape_reward(batch)
        warming = self.updates < self.critic_warmup
        if self.autocast is not None:  # before the normaliser moves: the weights that collected it
            self.behaviour_log_prob(batch)
        if not warming:  # a warm-up leaves the policy as it was, its observation normaliser included
            self.norm.update(batch["observation"])
        for key, norm in getattr(self.critic, "extra_norms", {}).items():  # the critic's privileged group
            norm.update(batch[key])
        batch["next", "reward"] = batch["next", "reward"] * algo["reward_scale"]
        self.advantage(batch)
        # minibatches of single steps, or of whole robot rows [b, T] for a recurrent policy
        data = batch.reshape(-1, batch.shape[-1]) if self.recurrent else batch.reshape(-1)
        # the loss reads the step, its advantage and value target: not the next step nor the
        # per-term logs, which would otherwise be copied into every minibatch (a third the cost)
        data = data.exclude("next", *LOG_GROUPS)
        rows = max(1, algo["minibatch"] // data.shape[-1]) if self.recurrent else algo["minibatch"]
        kls = []
        for _ in range(algo["epochs"]):
            for minibatch in minibatches(data, rows):
                with set_recurrent_mode(self.recurrent), autocast(self.autocast):
                    out = self.loss(minibatch)
                    if not warming:  # extension losses train the actor, which a warm-up leaves alone
                        for ext in self.extensions:
                            out.update(ext.policy_loss(minibatch) if hasattr(ext, "policy_loss") else {})
                loss = sum(v for k, v in out.items() if k.startswith("loss_") and (k == "loss_critic" or not warming))
                check_finite("loss", loss.detach())
                self.optim.zero_grad()
                loss.backward()
                grad_norm = self.clip_gradients()
                check_finite("gradient norm", grad_norm)
                self.optim.step()
                kls.append(float(out["kl_approx"]))
                for ext in self.extensions:
                    metrics |= ext.update()
            lr = (self.optim.param_groups[0]["lr"] if warming  # the actor did not move: no KL to adapt to
                  else adapt_lr(self.optim, sum(kls[-3:]) / len(kls[-3:]), algo, lr_ceiling(algo, self.progress)))
        self.updates += 1
        return {**metrics, "loss/objective": float(out["loss_objective"].detach()),
                "loss/critic": float(out["loss_critic"].detach()), "kl": sum(kls) / len(kls), "lr": lr,
                "grad_norm": float(grad_norm), "policy_std": float(batch["scale"].mean()),
                # past ~7 a saturated action's log-prob no longer survives atanh (algo.loc_bound)
                "policy/loc_max": float(batch["loc"].abs().max())}

    def clip_gradients(self) -> torch.Tensor:
        """Clip each group's gradient norm to `algo.max_grad_norm`; the largest norm before."""
        return max(torch.nn.utils.clip_grad_norm_(group, self.algo["max_grad_norm"]) for group in self._clip_groups)

    def state_dict(self) -> dict:
        return {"optim": self.optim.state_dict(), "extensions": [e.state_dict() for e in self.extensions]}

    def load_state_dict(self, state: Mapping) -> None:
        self.optim.load_state_dict(state["optim"])
        for ext, s in zip(self.extensions, state.get("extensions", [])):
            ext.load_state_dict(s)

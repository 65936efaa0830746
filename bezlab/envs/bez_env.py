"""BezEnv: N Bez robots in one batch-locked TorchRL environment.

One `step` writes joint targets for all robots, advances MuJoCo `sim.substeps` physics steps
(`sim.backend`: `c`, MuJoCo's C engine on a thread pool, or `warp`, MuJoCo Warp), and returns
the observation, the weighted sum of the reward terms, every term's weighted value under
`("reward_terms", name)`, and done flags (`reward_terms` and `termination_terms` are left out
for a task that has none of them).
An action is [N, 18] floating point (cast to float32, clipped to [-1, 1]); a robot whose action
row is not finite is handled as one whose physics blew up: reset, flagged `unstable`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Bounded, Categorical, Composite, Unbounded
from torchrl.envs import EnvBase

from bezlab.envs import live_params
from bezlab.envs.events import Events, ResetStart
from bezlab.envs.randomization import DomainRandomizer, imu_bias_columns
from bezlab.envs.backends import make_sim, resolved, sim_device
from bezlab.envs.sim import build_model
from bezlab.envs.state import BezState, read_state
from bezlab.envs.tasks import TASKS
from bezlab.envs.terms import binding
from bezlab.envs.terms.observations import mirror_rule
from bezlab.envs.terms.registry import config_number
from bezlab.motion.features import AMP_OBS_DIM, amp_observation_from_sim
from bezlab.robot import constants as C
from bezlab.robot.symmetry import mirror_columns

# A robot whose speed exceeds this is numerically exploding: reset it rather than go on.
MAX_SPEED = 1e3


class BezEnv(EnvBase):
    """Batch-locked env of `num_envs` robots; `cfg` holds `task`, `sim` and `robot` (conf/).

    Its tensors live on the physics' device (`sim.backend=c`: the CPU; `warp`: `cuda` when warp
    sees a GPU, else the CPU), from the engine's state through the terms to the output: `device`
    None takes that device, any other must name it. `seed=None` seeds 0, so that an env built
    without a seed is reproducible; `env.set_seed(None)` later draws a fresh nondeterministic seed.
    """

    batch_locked = True
    _has_frame_skip = True  # sim.substeps are MuJoCo steps; no FrameSkipTransform on top

    def __init__(self, cfg: Mapping, num_envs: int, seed: int | None = None, device: str | None = None):
        if not isinstance(num_envs, int) or num_envs <= 0:
            raise ValueError(f"num_envs must be a positive integer, got {num_envs!r}")
        task_cfg, sim_cfg, robot_cfg = cfg["task"], cfg["sim"], cfg["robot"]
        if task_cfg["name"] not in TASKS:
            raise ValueError(f"unknown task {task_cfg['name']!r}; available: {sorted(TASKS)}")
        physics_device = sim_device(sim_cfg)
        if device is not None and resolved(device) != physics_device:  # a relabelled copy would hide the copies
            raise ValueError(f"device={device!r}: BezEnv's tensors live where its physics runs, here "
                             f"{str(physics_device)!r} (sim.backend={sim_cfg.get('backend', 'c')}); "
                             "pass device=None or that device")
        super().__init__(device=physics_device, batch_size=torch.Size([num_envs]))
        on = self._on = dict(device=physics_device)
        self._run_type_checks = False
        self.num_envs = num_envs
        self.task = TASKS[task_cfg["name"]](task_cfg)
        self._configure_terms(task_cfg)
        self.frozen = [C.joint_index(j) for j in task_cfg.get("frozen_joints", []) or []]
        self._free = torch.ones(C.NUM_JOINTS, **on)  # 0 for frozen joints: their target is the ready pose
        self._free[self.frozen] = 0.0
        self.action_scale = config_number(task_cfg["action_scale"], "task.action_scale")
        if not 0 < self.action_scale <= math.pi:
            raise ValueError(f"task.action_scale must lie in (0, pi], got {self.action_scale}")
        self.contact_height = config_number(task_cfg["contact_height"], "task.contact_height")
        self.reset_cfg = binding.params(task_cfg["reset"], "task.reset")
        self.joint_noise, self.yaw_range = (config_number(self.reset_cfg.get(k, 0.0), f"task.reset.{k}")
                                            for k in ("joint_noise", "yaw_range"))
        self.sim = sim = make_sim(build_model(robot_cfg, sim_cfg, with_ball=self.task.uses_ball), sim_cfg, num_envs)
        episode_s = config_number(task_cfg["episode_length_s"], "task.episode_length_s")
        self.max_steps = int(round(episode_s / self.sim.control_dt))
        self.gen = torch.Generator(**on).manual_seed(0 if seed is None else seed)
        self.randomizer = DomainRandomizer(cfg.get("randomization"), self.sim, self.gen)
        self.events = Events(task_cfg.get("events"), num_envs, self.sim.control_dt, sim.device)
        self.events.check(self)
        cutoff = task_cfg.get("action_filter_hz")
        if cutoff is not None and config_number(cutoff, "task.action_filter_hz") <= 0:
            raise ValueError(f"task.action_filter_hz must be positive or null, got {cutoff}")
        # first-order low-pass on the action: y += alpha (a - y), alpha = 1 - exp(-2 pi fc dt)
        self.filter_alpha = None if cutoff is None else 1.0 - math.exp(-2 * math.pi * float(cutoff) * self.sim.control_dt)
        self.unstable_resets = 0  # robots reset because their physics blew up
        # AMP: the discriminator's view of each robot state, beside the policy's observation
        self.amp_observation = bool(task_cfg.get("amp_observation", False))

        n = num_envs
        self.ready_pose = torch.tensor(C.ready_pose_vector(), dtype=torch.float32, **on)
        self.lower, self.upper = (torch.tensor(a, dtype=torch.float32, **on) for a in (sim.lower, sim.upper))
        self.start_xy, self.start_heading = torch.zeros(n, 2, **on), torch.zeros(n, **on)  # each robot's own start
        self.task.allocate(n, sim.device)  # the task's buffers: goals, ball starts
        self.action = torch.zeros(n, C.NUM_JOINTS, **on)
        self.prev_action = torch.zeros(n, C.NUM_JOINTS, **on)
        self.episode_step = torch.zeros(n, dtype=torch.long, **on)  # control steps since each robot's reset
        self.filtered_action = torch.zeros(n, C.NUM_JOINTS, **on)
        self.prev_lin_vel: torch.Tensor | None = None
        self.state: BezState | None = None
        # targets of the last control steps, for actuation latency: the ready pose at the start
        self._target_history = [self.ready_pose.expand(n, -1).clone() for _ in range(self.randomizer.max_latency)]
        self._reset_robots(torch.arange(n, **on))
        self.state = self._read()
        self._make_specs()
        if seed is not None:
            self.set_seed(seed)

    # ---------------------------------------------------------------- configuration
    @property
    def control_dt(self) -> float:
        """Seconds per env step (one control step: `sim.substeps` physics steps)."""
        return self.sim.control_dt

    @property
    def goal_xy(self) -> torch.Tensor:
        """Each robot's goal in the floor plane, [N, 2] m (the task's buffer)."""
        return self.task.goal_xy

    @property
    def ball_start_xy(self) -> torch.Tensor:
        """Where each robot's ball started, [N, 2] m (the task's buffer; zeros without a ball)."""
        return self.task.ball_start_xy

    @property
    def applied_action(self) -> torch.Tensor:
        """The action the last step set the joint targets from, [N, 18]: the policy's own, or its
        low-passed copy where `task.action_filter_hz` is set (what the servos were commanded)."""
        return self.action if self.filter_alpha is None else self.filtered_action

    @property
    def fall_height(self) -> float:
        """The torso height below which Bez has fallen, as configured (its `fall` termination,
        else its `fall` reward), else the thesis's 0.275 m."""
        for term in [*self.term_terms, *self.reward_terms]:
            if term.name == "fall" and "height" in term.params:
                return float(term.params["height"])
        return C.FALL_HEIGHT

    @property
    def action_scale(self) -> float:
        """Joint target = ready pose + action_scale * action (frozen joints stay at the ready pose)."""
        return self._action_scale

    @action_scale.setter
    def action_scale(self, value: float) -> None:
        self._action_scale = float(value)
        self._action_gain = self._action_scale * self._free

    def set_reward_weight(self, index: int, weight: float) -> None:
        """The weight of reward term `index` (of `reward_terms`), from the next step on."""
        self.reward_weights[index] = float(weight)
        self._reward_w = torch.tensor(self.reward_weights, device=self.device)

    def _configure_terms(self, task_cfg: Mapping) -> None:
        self.obs_terms, self._noise_per_term = binding.observations(task_cfg)
        self.critic_terms = binding.critic_observations(task_cfg)
        self.reward_terms, self.reward_weights = binding.rewards(task_cfg)
        self._reward_w = torch.tensor(self.reward_weights, device=self.device)  # [terms], multiplies the stacked values
        self.term_terms, time_out = binding.terminations(task_cfg)
        self._term_time_out = torch.tensor(time_out, dtype=torch.bool, device=self.device)
        self._reward_names = [t.name for t in self.reward_terms]
        self._term_names = [t.name for t in self.term_terms]

    def _make_specs(self) -> None:
        n = self.num_envs
        sizes = [term(self.state).shape[-1] for term in self.obs_terms]
        self.obs_dim, self.obs_sizes = sum(sizes), sizes
        # sensor noise: the observation columns of the noisy terms and each column's std
        stds = torch.cat([torch.full((k,), std, **self._on) for k, std in zip(sizes, self._noise_per_term)])
        self._noisy_cols = stds.nonzero().squeeze(-1)
        self._noisy_std = stds[self._noisy_cols]
        self.gyro_columns, self.accel_columns = imu_bias_columns(self.obs_terms, sizes)
        self.privileged_dim = sum(term(self.state).shape[-1] for term in self.critic_terms)
        # no empty groups: SerialEnv and ParallelEnv refuse specs with an empty Composite
        self.observation_spec = Composite(
            observation=Unbounded((n, self.obs_dim)),
            **({"reward_terms": Composite({t.name: Unbounded((n, 1)) for t in self.reward_terms}, shape=(n,))}
               if self.reward_terms else {}),
            **({"termination_terms": Composite(
                {t.name: Categorical(2, (n, 1), dtype=torch.bool) for t in self.term_terms}, shape=(n,))}
               if self.term_terms else {}),
            unstable=Unbounded((n, 1), dtype=torch.bool),
            **({"critic_observation": Unbounded((n, self.privileged_dim))} if self.critic_terms else {}),
            **({"randomization": Composite({k: Unbounded((n, v.shape[-1])) for k, v in self.randomizer.values.items()},
                                           shape=(n,))} if self.randomizer.values else {}),
            **({"amp_obs": Unbounded((n, AMP_OBS_DIM))} if self.amp_observation else {}),
            shape=(n,),
        )
        self.action_spec = Bounded(-1.0, 1.0, (n, C.NUM_JOINTS))
        self.reward_spec = Unbounded((n, 1))
        self.done_spec = Composite(
            {k: Categorical(2, (n, 1), dtype=torch.bool) for k in ("done", "terminated", "truncated")},
            shape=(n,))
        if self.device.type != "cpu":
            for name in ("observation_spec", "action_spec", "reward_spec", "done_spec"):
                setattr(self, name, getattr(self, name).to(self.device))

    @property
    def free_joints(self) -> torch.Tensor:
        """[18] booleans: the joints the action moves (frozen ones hold the ready pose)."""
        return self._free.bool()

    def mirror_maps(self) -> dict[str, tuple[torch.Tensor, torch.Tensor]]:
        """How the observation and the action reflect left-right: {"observation": (index, sign),
        "action": (index, sign)}, the mirror image of `x` being `sign * x[..., index]` (rules in
        bezlab.envs.terms.observations.MIRROR_RULES); a term without a rule is an error."""
        blocks = [(mirror_rule(t.name), k) for t, k in zip(self.obs_terms, self.obs_sizes)]
        maps = {"observation": mirror_columns(blocks), "action": mirror_columns([("joints", C.NUM_JOINTS)])}
        return {key: (torch.tensor(i, device=self.device), torch.tensor(s, device=self.device))
                for key, (i, s) in maps.items()}

    def set_param(self, path: str, value) -> None:
        """Change a task parameter while running (curricula, schedules); the paths it takes are
        bezlab.envs.live_params.set_param's. Takes effect at the next step or reset."""
        live_params.set_param(self, path, value)

    # ---------------------------------------------------------------- state
    def _keep(self, **values) -> None:
        """Set per-step attributes directly: nn.Module.__setattr__ costs ~10 µs a call, and these
        tensors are plain state, never buffers or parameters."""
        self.__dict__.update(values)

    def _read(self) -> BezState:
        s = read_state(self.sim, self.prev_lin_vel, self.contact_height, goal_xy=self.goal_xy,
                       start_xy=self.start_xy, action=self.action, prev_action=self.prev_action,
                       episode_step=self.episode_step, ball_start_xy=self.ball_start_xy)
        s.extras["ready_pose"] = self.ready_pose
        s.extras["randomization"] = self.randomizer.values  # what each robot's episode was drawn with
        self._keep(prev_lin_vel=s.lin_vel_world)
        return s

    def _observe(self, s: BezState, noise: bool = True) -> torch.Tensor:
        obs = torch.cat([term(s) for term in self.obs_terms], dim=-1)
        if noise and len(self._noisy_cols):  # one draw for all noisy columns, added in one op
            draw = torch.randn(self.num_envs, len(self._noisy_cols), generator=self.gen, **self._on)
            obs.index_add_(1, self._noisy_cols, draw * self._noisy_std)
        bias = self.randomizer.imu_bias()
        if noise and bias is not None:  # a per-episode IMU bias (domain randomisation)
            if self.gyro_columns:
                obs[:, self.gyro_columns] += bias[:, :3]
            if self.accel_columns:
                obs[:, self.accel_columns] += bias[:, 3:]
        return obs

    def _reset_robots(self, ids: torch.Tensor) -> None:
        """Ready pose plus noise, feet on the floor; the task places goal and ball."""
        n = len(ids)
        if n == 0:
            return
        sim, on, gen = self.sim, self._on, self.gen
        joints = self.ready_pose + self.joint_noise * torch.randn(n, C.NUM_JOINTS, generator=gen, **on)
        joints = torch.minimum(torch.maximum(joints, self.lower), self.upper)
        yaw = (torch.rand(n, generator=gen, **on) * 2 - 1) * self.yaw_range
        qpos, qvel = sim.standing_start(n)
        qpos[:, sim.idx.joint_qpos] = joints.to(sim.dtype)
        r = sim.root_qpos
        qpos[:, r + 3] = torch.cos(yaw / 2).to(sim.dtype)
        qpos[:, r + 6] = torch.sin(yaw / 2).to(sim.dtype)
        self.start_xy[ids] = qpos[:, r:r + 2].float()
        self.start_heading[ids] = yaw
        self.task.reset(self, ids, gen)
        self.randomizer.resample(ids)
        if sim.has_ball:
            b = sim.ball_qpos
            qpos[:, b:b + 2] = self.ball_start_xy[ids].to(sim.dtype)
        self.events.reset(self, ids, ResetStart(qpos, qvel, yaw), gen)
        sim.reset(ids, qpos, qvel)
        sim.tensors.ctrl[ids] = self.ready_pose.to(sim.dtype)
        sim.tensors.mocap_pos[ids, 0, :2] = self.goal_xy[ids].to(sim.dtype)
        self.action[ids] = 0.0
        self.prev_action[ids] = 0.0
        self.filtered_action[ids] = 0.0
        for past in self._target_history:  # a reset robot's servos start from the ready pose
            past[ids] = self.ready_pose
        self.episode_step[ids] = 0
        for term in (*self.reward_terms, *self.term_terms):  # stateful terms start afresh
            term.reset(ids)
        if self.prev_lin_vel is not None:
            self.prev_lin_vel[ids] = 0.0

    # ---------------------------------------------------------------- EnvBase API
    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs) -> TensorDictBase:
        mask = None if tensordict is None else tensordict.get("_reset", None)
        ids = torch.arange(self.num_envs, **self._on) if mask is None else mask.reshape(-1).nonzero().squeeze(-1)
        self._reset_robots(ids)
        self.state = self._read()
        return self._output(self.state, torch.zeros(self.num_envs, dtype=torch.bool, **self._on))

    def _output(self, s: BezState, unstable: torch.Tensor, values: torch.Tensor | None = None,
                fired: torch.Tensor | None = None, **done_and_reward) -> TensorDict:
        """The step's TensorDict; `values` [N, reward terms] and `fired` [N, terminations]."""
        n = self.num_envs
        if values is None:  # a reset: no reward yet, nothing done
            values = torch.zeros(n, len(self.reward_terms), **self._on)
            fired = torch.zeros(n, len(self.term_terms), dtype=torch.bool, **self._on)
            zeros = torch.zeros(n, 1, dtype=torch.bool, **self._on)
            done_and_reward = {"done": zeros, "terminated": zeros.clone(), "truncated": zeros.clone()}
        group = lambda d: TensorDict._new_unsafe(d, batch_size=self.batch_size)  # noqa: E731
        out = {"observation": self._observe(s), "unstable": unstable[:, None], **done_and_reward}
        if self.critic_terms:
            out["critic_observation"] = torch.cat([term(s) for term in self.critic_terms], dim=-1)
        if self._reward_names:  # groups without terms are left out, as in the specs
            out["reward_terms"] = group(dict(zip(self._reward_names, values.split(1, -1))))
        if self._term_names:
            out["termination_terms"] = group(dict(zip(self._term_names, fired.split(1, -1))))
        if self.randomizer.values:  # what each robot's episode was drawn with (absent when off)
            out["randomization"] = group({k: v.clone() for k, v in self.randomizer.values.items()})
        if self.amp_observation:
            out["amp_obs"] = amp_observation_from_sim(self.sim).to(self.device)  # on a GPU: from host copies
        # the values are fresh tensors of the specs' shapes: skip TensorDict's per-entry checks
        return TensorDict._new_unsafe(out, batch_size=self.batch_size)

    def _checked_action(self, action: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor | None]:
        """The action as the env's own float32 [N, 18] copy in [-1, 1] (detached: a policy's
        output may require grad), and a mask of the rows that were not finite (None when every
        row is; those rows are zeroed so that MuJoCo never sees a NaN). Checked before anything is stored, so
        that a bad action leaves the env as it was."""
        expected = (self.num_envs, C.NUM_JOINTS)
        if tuple(action.shape) != expected:
            raise ValueError(f"action must be a float32 tensor of shape [N, {C.NUM_JOINTS}] = {list(expected)}, "
                             f"got shape {list(action.shape)}")
        if not action.is_floating_point():
            raise ValueError(f"action must be a float32 tensor of shape {list(expected)}, got dtype {action.dtype}")
        action = action.detach().to(self.device, torch.float32)
        # clamp copies (a NaN stays NaN; +-inf becomes +-1, so check finiteness before it)
        if math.isfinite(float(action.sum())):  # one reduction in the common case
            return action.clamp(-1.0, 1.0), None
        bad = ~torch.isfinite(action).all(-1)
        return action.masked_fill(bad[:, None], 0.0).clamp(-1.0, 1.0), bad

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        action, bad_action = self._checked_action(tensordict.get("action"))
        self._keep(prev_action=self.action, action=action)
        if self.filter_alpha is not None:
            self._keep(filtered_action=self.filtered_action + self.filter_alpha * (action - self.filtered_action))
            action = self.filtered_action
        target = torch.addcmul(self.ready_pose, action, self._action_gain)
        target = self.randomizer.delayed(target, self._target_history)
        self.sim.tensors.ctrl.copy_(target.clamp(self.lower, self.upper))
        failed = self.sim.step()
        self.episode_step += 1
        self.randomizer.maybe_push(self.episode_step)
        if self.events.on_interval:
            self.events.step(self, self.gen)
        s = self._read()
        # NaN, inf or an exploding speed anywhere: amax propagates NaN, and NaN < x is False
        any_unstable = bad_action is not None or len(failed) > 0 or not bool(s.qvel.abs().amax() < MAX_SPEED)
        if any_unstable:  # reset blown-up robots now so that nothing non-finite leaves the env
            sane = s.qvel.abs().amax(dim=1) < MAX_SPEED
            sane[failed] = False
            if bad_action is not None:  # a non-finite action: treated as a blow-up of that robot
                sane &= ~bad_action
            unstable = ~sane
            self.unstable_resets += int(unstable.sum())
            self._reset_robots(unstable.nonzero().squeeze(-1))
            s = self._read()
        else:
            unstable = torch.zeros(self.num_envs, dtype=torch.bool, **self._on)
        self._keep(state=s)
        n = self.num_envs
        # [N, terms]: each term's weighted value in one tensor, its column views go to the output
        values = (torch.stack([t(s) for t in self.reward_terms], -1) * self._reward_w
                  if self.reward_terms else torch.zeros(n, 0, **self._on))
        fired = (torch.stack([t(s) for t in self.term_terms], -1) if self.term_terms
                 else torch.zeros(n, 0, dtype=torch.bool, **self._on))
        truncated = self.episode_step[:, None] >= self.max_steps
        if any_unstable:  # their transition is not the policy's doing: no reward, no terminal
            values = values.masked_fill(unstable[:, None], 0.0)
            fired = fired & ~unstable[:, None]
            truncated = truncated | unstable[:, None]
        terminated = (fired & ~self._term_time_out).any(-1, keepdim=True)
        truncated = truncated | (fired & self._term_time_out).any(-1, keepdim=True)
        return self._output(s, unstable, values=values, fired=fired, reward=values.sum(-1, keepdim=True),
                            terminated=terminated, truncated=truncated, done=terminated | truncated)

    def _set_seed(self, seed: int | None) -> None:
        """Seed the env's generator; None draws a fresh nondeterministic seed (torch's
        Generator.seed()), as `set_seed(None)` means "unseeded" rather than "seed 0"."""
        if seed is None:
            self.gen.seed()
        else:
            self.gen.manual_seed(int(seed))

"""Reward terms: `(state, **params) -> tensor [N]`. The config key is the function's name;
its weight (sign included) and parameters sit beside it in `task.rewards`."""

from __future__ import annotations

import torch

from bezlab.envs.state import BezState
from bezlab.envs.terms.registry import Registry
from bezlab.robot import constants as C

REWARDS = Registry("reward")
reward = REWARDS.register


def _speed_to_goal(s: BezState) -> torch.Tensor:
    """unit(goal - robot) . torso linear velocity xy (m/s)."""
    return (s.to_goal * s.lin_vel_world[:, :2]).sum(-1) / s.goal_distance.clamp_min(1e-6)


@reward
def velocity_forward(s: BezState, max_speed: float | None = None) -> torch.Tensor:
    """VelocityForwardReward: unit(goal - robot) . torso linear velocity xy (m/s), capped at
    `max_speed` if given (so that diving at the goal pays no more than walking to it)."""
    v = _speed_to_goal(s)
    return v if max_speed is None else v.clamp(max=max_speed)


@reward
def overspeed(s: BezState, max_speed: float = 1.1) -> torch.Tensor:
    """Speed toward the goal past `max_speed` (m/s), 0 below; weight it negative so running past it costs."""
    return (_speed_to_goal(s) - max_speed).clamp_min(0.0)


@reward
def start_speed(s: BezState, seconds: float = 1.0, max_speed: float | None = None) -> torch.Tensor:
    """Speed toward the goal (capped at `max_speed`) in the first `seconds` of the episode, 0 after: pays a quick start."""
    starting = (s.episode_step.float() * s.dt < seconds).float()
    return velocity_forward(s, max_speed) * starting


@reward
def upright(s: BezState) -> torch.Tensor:
    """Cosine of the torso's tilt: 1 upright, 0 lying."""
    return -s.gravity[:, 2]


@reward
def flat_orientation(s: BezState) -> torch.Tensor:
    """Squared sine of the torso's tilt (gravity's x, y in the torso frame): 0 upright, ~tilt^2 when
    leaning; weight it negative. Unlike `upright` (a cosine) it is steep at small tilts."""
    return (s.gravity[:, :2] ** 2).sum(-1)


@reward
def posture(s: BezState) -> torch.Tensor:
    """Squared distance of the joints from the ready pose (rad^2); weight it negative."""
    d = s.joint_pos - s.extras["ready_pose"]
    return (d * d).sum(-1)


@reward
def height(s: BezState, target: float = 0.325) -> torch.Tensor:
    """Absolute distance of the torso height from `target` (m); weight it negative."""
    return (s.torso_pos[:, 2] - target).abs()


@reward
def alive(s: BezState) -> torch.Tensor:
    """1 on every step."""
    return s.torso_pos.new_ones(s.num_envs)


@reward
def fall(s: BezState, height: float = 0.275) -> torch.Tensor:
    """1 on the step the torso drops below `height`; weight it negative to punish falls."""
    return (s.torso_pos[:, 2] < height).float()


@reward
def goal_reached(s: BezState, distance: float = 0.1) -> torch.Tensor:
    """1 when the torso is within `distance` of the goal in the floor plane (the win bonus)."""
    return (s.goal_distance < distance).float()


@reward
def action_rate(s: BezState) -> torch.Tensor:
    """Squared change of the action since the last step; weight it negative."""
    d = s.action - s.prev_action
    return (d * d).sum(-1)


@reward
def action_l2(s: BezState) -> torch.Tensor:
    """Squared action (0 at the ready pose, 1 per joint at its bound); weight it negative."""
    return (s.action * s.action).sum(-1)


@reward
def action_saturated(s: BezState, bound: float = C.ACTION_SATURATED) -> torch.Tensor:
    """Share of the joints whose |action| is at or above `bound` (bezlab-eval's saturation); weight it negative."""
    return (s.action.abs() >= bound).float().mean(-1)


@reward
def torque(s: BezState) -> torch.Tensor:
    """Sum of squared servo torques (N^2 m^2); weight it negative."""
    return (s.joint_torque**2).sum(-1)


@reward
def torque_reserve(s: BezState, share: float = 0.8) -> torch.Tensor:
    """Mean over the servos of the drive torque above `share` of stall, over the rest (0 below, 1 at stall); weight it negative."""
    load = s.joint_torque.abs() / s.stall_torque
    return ((load - share).clamp(min=0.0) / (1.0 - share)).mean(-1)


@reward
def yaw_rate(s: BezState) -> torch.Tensor:
    """Squared torso angular velocity about z; weight it negative."""
    return s.ang_vel[:, 2] ** 2


@reward
def airborne(s: BezState) -> torch.Tensor:
    """1 when no sole corner touches the floor (both feet in the air): a jump's flight phase."""
    return (~s.feet_down.any(-1)).float()


@reward
def foot_clearance(s: BezState, height: float = 0.03) -> torch.Tensor:
    """In single support, the swing foot's lowest sole corner above the floor, up to `height` (m), over `height`."""
    down = s.feet_down
    lift = s.sole_height.view(-1, 2, 4).amin(-1).clamp(0.0, height) / height
    return (lift * ~down * down.flip(-1)).sum(-1)  # the foot in the air while the other stands


@reward
class feet_air_time:
    """Per landing foot, seconds it spent in the air minus `threshold` (legged_gym's stepping
    reward); stateful: each robot's air times start at 0 when it is reset."""

    def __init__(self, threshold: float = 0.25):
        self.threshold = threshold
        self.air_time: torch.Tensor | None = None  # [N, 2] seconds since each foot left the floor

    def __call__(self, s: BezState) -> torch.Tensor:
        touching = s.feet_down
        if self.air_time is None or self.air_time.shape[0] != s.num_envs:
            self.air_time = s.torso_pos.new_zeros(s.num_envs, 2)
        landing = touching & (self.air_time > 0)  # down now, in the air the step before
        reward = ((self.air_time - self.threshold) * landing).sum(-1)
        self.air_time = torch.where(touching, 0.0, self.air_time + s.dt)
        return reward

    def reset(self, ids: torch.Tensor) -> None:
        if self.air_time is not None:
            self.air_time[ids] = 0.0

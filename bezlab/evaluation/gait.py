"""How a robot's feet meet the floor over an attempt: the share of steps on both feet, the share
in flight (neither foot down), and touchdowns per second. A fast, short-stanced gait on a soft
floor shows itself here: policy:walk_thesis_pd lands 11 feet a second, in flight 3 % of its
attempt's steps on the nominal floor and 9 % on physics=soft_contacts, where it falls 10/10."""

from __future__ import annotations

import torch

from bezlab.envs.state import feet_down


class GaitCounter:
    """Accumulates, per robot, the control steps on both feet, the steps with neither foot down,
    the flight phases begun (a jump's count), and the touchdowns (a foot down that was up the step
    before), over the steps marked live. A foot is down when any of its sole corners touches
    (bezlab.envs.state.feet_down)."""

    def __init__(self, n: int):
        self.double, self.flight, self.touchdowns = torch.zeros(n), torch.zeros(n), torch.zeros(n)
        self.flights = torch.zeros(n)  # flight phases begun; one in the air from the start counts
        # [N, 2] feet down the step before; at the start both, so the first step is no touchdown and
        # a robot in the air from it has begun a flight
        self.prev = torch.ones(n, 2, dtype=torch.bool)

    def update(self, foot_contact: torch.Tensor, live: torch.Tensor) -> None:
        """One control step: foot_contact [N, 8] (+1 / -1 per sole corner, left foot first), live [N]."""
        down = feet_down(foot_contact)
        in_air = ~down.any(-1)
        self.double += (live & down.all(-1)).float()
        self.flight += (live & in_air).float()
        self.flights += (live & in_air & self.prev.any(-1)).float()
        self.touchdowns += (live[:, None] & down & ~self.prev).sum(-1).float()
        self.prev = down

    def result(self, steps: torch.Tensor, duration_s: torch.Tensor) -> dict[str, torch.Tensor]:
        """Per robot: double_support and flight (shares of its live steps), flights (phases),
        touchdowns_per_s."""
        per_step = steps.clamp_min(1)
        return {"double_support": self.double / per_step, "flight": self.flight / per_step,
                "flights": self.flights, "touchdowns_per_s": self.touchdowns / duration_s.clamp_min(1e-6)}

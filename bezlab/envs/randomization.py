"""Domain randomisation: physics and sensor parameters drawn per robot at every reset.

Configured under `randomization:` (conf/randomization/). Each entry names a distribution:

    mass: {dist: gaussian, mean: 1.0, std: 0.1}     # scale of every body's mass
    friction: {dist: uniform, low: 0.7, high: 1.3}  # scale of the floor/foot friction
    nominal_share: 0.25    # a quarter of the resets keep the nominal physics (every value unchanged)

A curriculum can move a range while training (`randomization.contact_time.high`, see `set`).

Physics values go into the batch's per-simulation model fields (`sim.expand`, torch views of
MuJoCo's `mujoco.batch.Batch.expand` or of MuJoCo Warp's per-world model arrays, on their device),
so robot i runs on its own masses, friction, gravity and servos. The values drawn are in the
env's output under `("randomization", name)` [N, k]. Disabled (`enabled: false`) nothing is
expanded and the nominal model runs unchanged.
"""

from __future__ import annotations

from collections.abc import Mapping

import torch


# each distribution's two numbers, the bounds a curriculum may move (DomainRandomizer.set)
BOUNDS = {"gaussian": ("mean", "std"), "uniform": ("low", "high")}
DISTRIBUTIONS = tuple(BOUNDS)
# name -> (number of values per robot, the value that means "unchanged")
PARAMS = {
    "mass": (1, 1.0),          # scale of all body masses
    "com": (3, 0.0),           # torso centre-of-mass offset, m
    "friction": (1, 1.0),      # scale of sliding friction of every geom
    "contact_time": (1, 1.0),  # scale of every geom's contact time constant (solref[0]): >1 is softer
    "gravity": (3, 0.0),       # added to gravity, m/s^2
    "kp": (1, 1.0),            # scale of servo position gains
    "torque": (1, 1.0),        # scale of servo stall torque
    "speed": (1, 1.0),         # scale of servo no-load speed (back-EMF damping = stall / speed)
    "fatigue": (1, 1.0),       # one scale of gain, stall torque and no-load speed together (times kp/torque/speed)
    "frictionloss": (1, 1.0),  # scale of every servo joint's dry friction (gear wear, a cold gearbox)
    "latency": (1, 0.0),       # actuation delay, whole control steps (uniform integer draw)
    "imu_bias": (6, 0.0),      # gyro (3) and accelerometer (3) bias, held for the episode
    "push": (2, 0.0),          # xy velocity kick added every `push.interval_s`, m/s
}


def draw(spec: Mapping, shape: tuple, gen: torch.Generator, field: str) -> torch.Tensor:
    """Samples of one configured distribution."""
    dist = spec.get("dist", "gaussian")
    if dist == "gaussian":
        return float(spec.get("mean", 0.0)) + float(spec.get("std", 0.0)) * torch.randn(shape, generator=gen,
                                                                                        device=gen.device)
    if dist == "uniform":
        low, high = float(spec["low"]), float(spec["high"])
        return low + (high - low) * torch.rand(shape, generator=gen, device=gen.device)
    raise ValueError(f"randomization.{field}.dist must be one of {list(DISTRIBUTIONS)}, got {dist!r}")


def checked_share(value) -> float:
    """`randomization.nominal_share` as a float in [0, 1], else a ValueError naming it."""
    share = float(value)
    if not 0.0 <= share <= 1.0:
        raise ValueError(f"randomization.nominal_share must be in [0, 1], got {value}")
    return share


class DomainRandomizer:
    """Draws and applies the configured parameters for the robots being reset."""

    def __init__(self, cfg: Mapping | None, sim, gen: torch.Generator):
        cfg = dict(cfg or {})
        self.enabled = bool(cfg.pop("enabled", False))
        # the draws' corner where every value is at its nominal end (the profile a policy is
        # evaluated in) is otherwise almost never trained: a fine-tune on the draws forgets it
        self.nominal_share = checked_share(cfg.pop("nominal_share", 0.0) or 0.0)
        unknown = set(cfg) - set(PARAMS)
        if unknown:
            raise ValueError(f"randomization has unknown entries {sorted(unknown)}; allowed: {sorted(PARAMS)}")
        self.cfg = {k: dict(v) for k, v in cfg.items() if v is not None} if self.enabled else {}
        self.sim, self.gen, n = sim, gen, sim.num_envs
        self.values = {k: torch.full((n, PARAMS[k][0]), PARAMS[k][1], device=gen.device) for k in self.cfg}
        for k, spec in self.cfg.items():  # fail on a bad distribution before any physics
            draw(spec, (1, PARAMS[k][0]), torch.Generator(), k)
        m = sim.model
        self.nominal = {k: torch.as_tensor(v, dtype=sim.dtype, device=sim.device).clone() for k, v in (
            ("mass", m.body_mass), ("ipos", m.body_ipos), ("friction", m.geom_friction), ("solref", m.geom_solref),
            ("gravity", m.opt.gravity), ("gain", m.actuator_gainprm), ("bias", m.actuator_biasprm),
            ("force", m.actuator_forcerange), ("damping", m.dof_damping),
            ("frictionloss", m.dof_frictionloss))}
        self.max_latency = int(self.cfg.get("latency", {}).get("high", 0)) if "latency" in self.cfg else 0
        self.push_every = None
        if "push" in self.cfg:
            self.push_every = max(1, int(round(float(self.cfg["push"].pop("interval_s", 4.0)) / sim.control_dt)))

    def set(self, path: str, value: float) -> None:
        """Move one configured range while training (curricula): `<param>.<low|high|mean|std>` or
        `nominal_share`. Robots draw from it at their next reset, so a schedule widens the draws
        as the policy copes (a ground curriculum) without touching the episodes under way."""
        key = path.split(".")
        if key == ["nominal_share"]:
            self.nominal_share = checked_share(value)
            return
        if len(key) != 2 or key[0] not in self.cfg:
            raise ValueError(f"cannot set randomization.{path}: the configured entries are {sorted(self.cfg)} "
                             "(each <entry>.<low|high|mean|std>) and nominal_share")
        dist = self.cfg[key[0]].get("dist", "gaussian")  # draw's default
        if key[1] not in BOUNDS[dist]:
            raise ValueError(f"randomization.{path}: a {dist} entry has {list(BOUNDS[dist])}")
        if key == ["latency", "high"] and float(value) > self.max_latency:
            raise ValueError(f"randomization.latency.high: the delay buffer holds {self.max_latency} steps, "
                             "sized at the start; configure latency.high at its largest and schedule below it")
        self.cfg[key[0]][key[1]] = float(value)

    def resample(self, ids: torch.Tensor) -> None:
        """New parameters for robots `ids` (called at their reset)."""
        if not self.cfg or len(ids) == 0:
            return
        nominal = (torch.rand(len(ids), generator=self.gen, device=self.gen.device) < self.nominal_share
                   if self.nominal_share else None)
        for k, spec in self.cfg.items():
            if k == "push":  # drawn at each push, not at the reset
                continue
            v = draw(spec, (len(ids), PARAMS[k][0]), self.gen, k)
            v = v.round() if k == "latency" else v
            if nominal is not None:
                v[nominal] = PARAMS[k][1]
            self.values[k][ids] = v
        self._write(ids)

    def _write(self, ids: torch.Tensor) -> None:
        b, nom, n = self.sim, self.nominal, len(ids)
        v = {k: x[ids].to(b.dtype) for k, x in self.values.items()}
        per_robot = lambda name: nom[name].repeat(n, *[1] * nom[name].dim())  # noqa: E731  [n, ...] copies
        if "mass" in v:
            b.expand("body_mass")[ids] = nom["mass"] * v["mass"]
        if "com" in v:
            ipos = per_robot("ipos")
            ipos[:, b.torso_body] += v["com"]
            b.expand("body_ipos")[ids] = ipos
        if "friction" in v:
            fr = per_robot("friction")
            fr[:, :, 0] *= v["friction"]
            b.expand("geom_friction")[ids] = fr
        if "contact_time" in v:
            # MuJoCo mixes two geoms' solref by their solmix; all geoms share one here, so the
            # contact's time constant is the drawn scale times the nominal one
            solref = per_robot("solref")
            solref[:, :, 0] *= v["contact_time"]
            b.expand("geom_solref")[ids] = solref
        if "gravity" in v:
            b.expand("opt.gravity")[ids] = nom["gravity"] + v["gravity"]
        if {"kp", "torque", "speed", "fatigue"} & v.keys():
            a, dof = b.idx.actuators, b.idx.joint_dof
            one = torch.ones(n, 1, dtype=b.dtype, device=b.device)
            # a tired or hot servo loses gain, torque and speed at once: independent draws would
            # reach the corner where all three are low (physics=strict_servo) a fraction of a percent
            # of the time, fatigue every time it draws low
            tired = v.get("fatigue", one)
            kp, tq, sp = (v.get(k, one) * tired for k in ("kp", "torque", "speed"))
            gain, bias = per_robot("gain"), per_robot("bias")
            gain[:, a, 0] *= kp
            bias[:, a, 1] *= kp
            b.expand("actuator_gainprm")[ids] = gain
            b.expand("actuator_biasprm")[ids] = bias
            b.expand("actuator_forcerange")[ids] = nom["force"][None] * tq[:, :, None]
            # back-EMF damping stall/speed scales with torque/speed; passive damping is small beside it
            damping = per_robot("damping")
            damping[:, dof] *= tq / sp
            b.expand("dof_damping")[ids] = damping
        if "frictionloss" in v:
            fl = per_robot("frictionloss")
            fl[:, b.idx.joint_dof] *= v["frictionloss"]
            b.expand("dof_frictionloss")[ids] = fl
        if {"mass", "com"} & v.keys():
            b.set_const(ids)

    def delayed(self, target: torch.Tensor, history: list) -> torch.Tensor:
        """The joint targets each robot's servos receive after its latency (control steps)."""
        if not self.max_latency:
            return target
        history.insert(0, target)
        del history[self.max_latency + 1:]
        lag = self.values["latency"][:, 0].long().clamp(max=len(history) - 1)
        stacked = torch.stack(history)  # [L+1, N, 18], newest first
        return stacked[lag, torch.arange(target.shape[0], device=target.device)]

    def imu_bias(self) -> torch.Tensor | None:
        return self.values.get("imu_bias")

    def maybe_push(self, episode_step: torch.Tensor) -> None:
        """Kick robots whose episode step is a multiple of the push interval."""
        if self.push_every is None:
            return
        due = ((episode_step % self.push_every) == 0) & (episode_step > 0)
        if due.any():
            ids = due.nonzero().squeeze(-1)
            kick = draw(self.cfg["push"], (len(ids), 2), self.gen, "push")
            self.values["push"][ids] = kick
            self.sim.push(ids, kick)


def imu_bias_columns(obs_terms, sizes) -> tuple[list[int], list[int]]:
    """Columns of ang_vel (gyro) and imu_accel in the observation, for the IMU bias."""
    cols, start = {}, 0
    for term, k in zip(obs_terms, sizes):
        cols[term.name] = list(range(start, start + k))
        start += k
    return cols.get("ang_vel", []), cols.get("imu_accel", [])


"""The knobs of a retargeting (`RetargetOptions`), apart from the passes that read them
(`core`, `build`, `feet`, `human` all take one), so that none of those imports another for it."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class RetargetOptions:
    fps: float = 120.0
    amplitude: float | None = None      # S / s; None: 1, reduced automatically for clips with flight
    horizontal: float | None = None     # extra factor on horizontal displacements; None: 1 (auto with flight)
    time_stretch: float | None = None   # extra slow-down; None: 1, raised automatically without flight
    auto_limits: bool = True            # rebuild slower / smaller until servo speed and acceleration fit
    speed_margin: float = 0.9           # aim at this fraction of the servo speed and acceleration bounds
    max_rounds: int = 8
    max_time_stretch: float = 8.0       # the automatic slow-down stops here (slower is no longer the motion)
    max_duration: float = 120.0         # s of robot time a retargeted clip may last
    max_seconds: float = 120.0          # wall-clock budget of the rounds
    min_amplitude: float = 0.05         # the automatic amplitude goes no lower
    min_horizontal: float = 0.3         # the automatic horizontal factor (clips with flight) goes no lower
    smooth: float = 0.015               # s (robot time): sigma of the zero-phase Gaussian low-pass
    max_smooth: float = 0.035           # s: the most the automatic rounds raise it to (near flights)
    contact_height: float = 0.03        # leg lengths above a point's resting height
    contact_speed: float = 0.5          # leg lengths per second
    pivot_lift: float = 0.04            # leg lengths: a would-be flight in which a foot never rises this high
                                        # is a pivot on that foot (it stays in contact)
    despin: bool = True                 # undo the turn of a foot in contact (a flat lock cannot pivot)
    min_phase: float = 0.05             # s (human time): shorter contact or swing runs are merged
    pitch_deadband: float = 0.05        # rad of human foot pitch ignored in contact (flat foot)
    swing_clearance: float = 0.008      # m: a swinging sole rises at least this high
    flight_clearance: float = 0.005     # m: the same in a flight (both feet off; the body rises too)
    hop_clearance: float = 0.0015       # m: the same for a foot landing where it took off
    snap: float = 0.002                 # m: a foot landing closer than this to its take-off lands there
    heading_smooth: float = 0.3         # s (human time): sigma of the heading kept at full scale
    swing_ramp: float = 0.3             # part of a swing spent lifting (and lowering) to the clearance
    flight_ramp: float = 0.5            # the same for a swing in a flight (short: a smooth bump)
    slip_clearance: float = 0.0045      # m: a sole lower than this moves only vertically (validator: 4 mm)
    flight_window: float = 0.15         # s (human time) around a flight kept at the Froude rate
    flight_blend: float = 0.06          # s of contact on each side of a flight to blend the COM in
    min_foot_distance: float = 0.075    # m between foot centres across the heading (feet 0.07 wide)
    lean_passes: int = 3                # rebuilds of the body leaning less where a stance foot is missed
    ballistic: bool = True              # put the COM on a parabola in flights
    debug: bool = False
    backend: str = "auto"               # "mink", "dls" or "auto" (mink when installed)
    ik_iterations: int = 30
    max_ik_step: float | None = 0.2     # rad a joint may move between IK frames (None: unbounded); well under
                                        # the validator's 0.5 rad flip bound, well over what a servo moves
    toe_height: float | None = None     # m the toe point sits above the floor (None: from the source)
    start: float | None = None          # s of the human clip
    end: float | None = None

"""Bez1 as MJCF, written from the URDF figures (see `bezlab.robot.constants`).

Corrections to the URDF figures, each a config switch where it changes the physics:
- bicep mass: every URDF says 0.000213 kg, but its inertia (Ixx 2.8e-4 kg·m² over a
  0.04 x 0.048 x 0.123 m box) needs about 0.19-0.21 kg: a g/kg unit slip. With
  `fix_bicep_mass` (default) it is 0.213 kg; total mass 3.253 kg instead of the URDF's 2.828 kg.
- calve COM z is written "-0.0150123e-3" and ankle COM "-0.020939e-3 0 0.011313e-3": the e-3
  is a slip (the ankle carries two MX-28s like the hip_front, whose COM is (-0.0209, 0, -0.0113));
  we use -0.0150123 and (-0.020939, 0, 0.011313) with `fix_com_slips` (default); without it, the
  URDF's figures as written (the thesis's Isaac Gym model read them so).
- hip_side's collision box is 0.05 mm thick in the URDF; kept, it only meets other bodies.
Collision geometry is the URDF's boxes ("smallest bounding boxes" as in the thesis); contacts
between a body and its parent are off (MuJoCo's filterparent), and the grandparent pairs that
overlap at the joints (hip_side/thigh, calve/foot, torso/hip_front) are excluded explicitly.
"""

from __future__ import annotations

from dataclasses import dataclass

from bezlab.robot import constants as C


@dataclass(frozen=True)
class Link:
    """One URDF link with the joint that attaches it to its parent (left side for limbs)."""

    name: str
    parent: str
    joint: str | None
    pos: tuple[float, float, float]
    axis: tuple[float, float, float]
    mass: float
    com: tuple[float, float, float]
    inertia: tuple[float, float, float, float, float, float]  # ixx iyy izz ixy ixz iyz
    box_pos: tuple[float, float, float]
    box_size: tuple[float, float, float]  # full lengths, as in the URDF


BICEP_MASS_URDF = 0.000213
BICEP_MASS_FIXED = 0.213

# Left limbs; the right side mirrors y, and the yaw/roll axes flip sign as in the URDF.
LEFT_LEG = (
    Link("hip_side", "torso", "leg_motor_0", (0.0135, 0.035, -0.156), (0, 0, -1), 0.009364,
         (0.0003695, 0, 0.01689), (2e-6, 5e-6, 4e-6, 0, 0, 0), (0, 0, 0.03), (0.0485, 0.022, 0.00005)),
    Link("hip_front", "hip_side", "leg_motor_1", (0, 0, 0), (1, 0, 0), 0.153186,
         (-0.02093, 0, -0.011313), (4.1e-5, 1.18e-4, 1.06e-4, 0, -2e-6, 0), (-0.02187, 0, -0.01332),
         (0.083747, 0.04885, 0.0506)),
    Link("thigh", "hip_front", "leg_motor_2", (0, 0, 0), (0, -1, 0), 0.021438,
         (0.0019422, 0.0001419, -0.0469409), (2.5e-5, 1.6e-5, 1.0e-5, 2e-6, 0, 0), (0, 0, -0.0445),
         (0.022, 0.048, 0.111)),
    Link("calve", "thigh", "leg_motor_3", (0, 0, -0.089), (0, -1, 0), 0.086547,
         (0, -3.259e-7, -0.0150123), (5.4e-5, 4.6e-5, 1.9e-5, 0, 0, -1e-6), (0, 0, -0.03385),
         (0.031883, 0.048, 0.105683)),
    Link("ankle", "calve", "leg_motor_4", (0, 0, -0.0865), (0, -1, 0), 0.153186,
         (-0.020939, 0, 0.011313), (4.1e-5, 1.18e-4, 1.06e-4, 0, 2e-6, 0), (-0.02014, 0, 0.01031),
         (0.090769, 0.042, 0.0506)),
    Link("foot", "ankle", "leg_motor_5", (0, 0, 0), (1, 0, 0), 0.023216,
         (-0.020939, 0, 0.011313), (6e-6, 1.8e-5, 2.2e-5, 0, 0, 0), (0.00225, 0.00401, -0.0205),
         (0.09, 0.07, 0.003)),
)
LEFT_ARM = (
    Link("bicep", "torso", "arm_motor_0", (-0.0157, 0.0725, 0), (0, -1, 0), BICEP_MASS_FIXED,
         (0, 0.02579, -0.04955), (2.824e-4, 2.744e-4, 2.433e-5, 0, 0, 1.165e-5), (0, 0.0245, -0.05001),
         (0.04, 0.04776, 0.123)),
    Link("forearm", "bicep", "arm_motor_1", (0, 0, -0.10), (0, -1, 0), 0.0457,
         (0, 0.0245, -0.0546097), (1.13e-4, 1.07e-4, 1.2e-5, 0, 1e-6, 0), (-0.0055, 0.0255, -0.06),
         (0.035, 0.049, 0.144)),
)
TORSO = Link("torso", "world", None, (0, 0, 0), (0, 0, 0), 1.529, (0.0082498, -0.001744, -0.0522479),
             (4.323e-3, 5.198e-3, 3.567e-3, 5.549e-6, 3.96e-5, -1.509e-5), (0, 0, -0.052),
             (0.130, 0.145, 0.152))
NECK = Link("neck", "torso", "head_motor_0", (0.024, 0, 0.05875), (0, 0, 1), 0.011294,
            (0, -0.0006476, 0.0092453), (5.489e-6, 1.433e-6, 4.955e-6, 0, 0, 0), (0, 0, 0.0165),
            (0.022, 0.0523, 0.033))
HEAD = Link("head", "neck", "head_motor_1", (0, 0, 0.024), (0, 1, 0), 0.282,
            (0.0237166, 0.0018096, 0.0255966), (2.06e-4, 2.057e-4, 1.603e-4, 1.06e-6, -5.73e-5, 2.534e-6),
            (-0.013, 0, 0.025), (0.0712, 0.094, 0.0779))
SENSOR_MASS = 0.01  # imu_link on the torso and camera on the head, fixed joints in the URDF
CAMERA_POS = (0.015, 0.00145, 0.0474)

SOLE_Z = -0.022  # sole below the ankle axes (flat foot plate)
# Cleats of soccerbot_box_sensor.urdf: 4 per foot, 5 g, 0.01 x 0.01 x 0.002 m at z -0.023.
CLEAT_X = (0.04225, -0.0375)
CLEAT_Y_LEFT = (0.034, -0.026)
CLEAT_MASS = 0.005
CLEAT_Z = -0.023


def _mirror(link: Link, side: str) -> Link:
    """The link on `side`: the URDF mirrors y, and the yaw and roll axes change sign."""
    name = f"{side}_{link.name}"
    parent = link.parent if link.parent == "torso" else f"{side}_{link.parent}"
    joint = f"{side}_{link.joint}"
    if side == "left":
        return Link(name, parent, joint, link.pos, link.axis, link.mass, link.com, link.inertia,
                    link.box_pos, link.box_size)
    fy = lambda v: (v[0], -v[1], v[2])  # noqa: E731
    ixx, iyy, izz, ixy, ixz, iyz = link.inertia
    axis = link.axis if link.axis[1] else tuple(-a for a in link.axis)
    return Link(name, parent, joint, fy(link.pos), axis, link.mass, fy(link.com),
                (ixx, iyy, izz, -ixy, ixz, -iyz), fy(link.box_pos), link.box_size)


# the URDF's COMs as written, e-3 slips included (fix_com_slips=False)
URDF_COM = {"calve": (0, -3.259e-7, -0.0150123e-3), "ankle": (-0.020939e-3, 0, 0.011313e-3)}


def links(fix_bicep_mass: bool = True, fix_com_slips: bool = True) -> list[Link]:
    """All 19 massive links of Bez, parents before children."""
    out = [TORSO]
    leg = LEFT_LEG if fix_com_slips else tuple(
        Link(**{**link.__dict__, "com": URDF_COM.get(link.name, link.com)}) for link in LEFT_LEG)
    for side in ("left", "right"):
        out += [_mirror(link, side) for link in leg + LEFT_ARM]
    out += [NECK, HEAD]
    if not fix_bicep_mass:
        out = [Link(**{**l.__dict__, "mass": BICEP_MASS_URDF}) if l.name.endswith("bicep") else l
               for l in out]
    return out


def _v(values) -> str:
    return " ".join(f"{float(x):.9g}" for x in values)


def foot_corners(feet: str, side: str) -> list[tuple[float, float, float]]:
    """The four contact corners of one foot (fl, fr, bl, br) in the foot frame."""
    sign = 1 if side == "left" else -1
    if feet == "cleats":
        ys = sorted((sign * y for y in CLEAT_Y_LEFT), reverse=True)
        return [(x, y, CLEAT_Z - 0.001) for x in CLEAT_X for y in ys]
    cx, cy = 0.00225, sign * 0.00401
    return [(cx + dx, cy + dy, SOLE_Z) for dx in (0.045, -0.045) for dy in (0.035, -0.035)]


def _body_xml(link: Link, children: dict[str, list[Link]], feet: str, indent: int) -> str:
    pad = "  " * indent
    ixx, iyy, izz, ixy, ixz, iyz = link.inertia
    lines = [f'{pad}<body name="{link.name}" pos="{_v(link.pos)}">']
    if link.joint is None:
        lines.append(f'{pad}  <freejoint name="root"/>')
    else:
        cls = C.GROUP_SERVO["legs" if "_leg_" in link.joint else "arms"]
        lo, hi = C.JOINT_LIMITS[link.joint]
        lines.append(f'{pad}  <joint name="{link.joint}" class="{cls}" axis="{_v(link.axis)}" '
                     f'range="{lo:.9g} {hi:.9g}"/>')
    lines.append(f'{pad}  <inertial pos="{_v(link.com)}" mass="{link.mass:.9g}" '
                 f'fullinertia="{_v((ixx, iyy, izz, ixy, ixz, iyz))}"/>')
    half = tuple(max(s / 2, 1e-5) for s in link.box_size)
    lines.append(f'{pad}  <geom name="{link.name}" type="box" pos="{_v(link.box_pos)}" size="{_v(half)}"/>')
    if link.name == "torso":
        lines.append(f'{pad}  <site name="{C.IMU_SITE}" pos="0 0 0" size="0.005"/>')
        lines.append(f'{pad}  <body name="imu_link"><inertial pos="0 0 0" mass="{SENSOR_MASS}" diaginertia="1e-9 1e-9 1e-9"/></body>')
    if link.name == "head":
        lines.append(f'{pad}  <body name="camera" pos="{_v(CAMERA_POS)}"><inertial pos="0 0 0" '
                     f'mass="{SENSOR_MASS}" diaginertia="1e-9 1e-9 1e-9"/></body>')
    if link.name.endswith("_foot"):
        side = link.name.split("_")[0]
        if feet == "cleats":
            sign = 1 if side == "left" else -1
            for i, (x, y) in enumerate((x, sign * y) for x in CLEAT_X for y in CLEAT_Y_LEFT):
                lines.append(f'{pad}  <body name="{side}_cleat_{i}" pos="{_v((x, y, CLEAT_Z))}">'
                             f'<inertial pos="0 0 0" mass="{CLEAT_MASS}" diaginertia="1e-7 1e-7 1e-7"/>'
                             f'<geom type="box" size="0.005 0.005 0.001"/></body>')
        for corner, p in zip(("fl", "fr", "bl", "br"), foot_corners(feet, side)):
            lines.append(f'{pad}  <site name="{side}_foot_{corner}" pos="{_v(p)}" size="0.004"/>')
    for child in children.get(link.name, []):
        lines.append(_body_xml(child, children, feet, indent + 1))
    lines.append(f"{pad}</body>")
    return "\n".join(lines)


def bez_mjcf(feet: str = "flat", ball: bool = True, fix_bicep_mass: bool = True,
             timestep: float = 1 / 240, floor_friction: float = 1.0, fix_com_slips: bool = True) -> str:
    """MJCF text of Bez on a floor, with an optional ball and a goal marker (mocap, no contact).

    Servo parameters in the default classes are placeholders; `bezlab.robot.servo` writes the
    configured values into the compiled model.
    """
    if feet not in ("flat", "cleats"):
        raise ValueError(f"robot.feet must be one of ['flat', 'cleats'], got {feet!r}")
    all_links = links(fix_bicep_mass, fix_com_slips)
    children: dict[str, list[Link]] = {}
    for link in all_links[1:]:
        children.setdefault(link.parent, []).append(link)
    robot = _body_xml(all_links[0], children, feet, 2)
    ball_xml = ""
    if ball:
        ball_xml = (f'    <body name="{C.BALL}" pos="0.2 0 {C.BALL_RADIUS}"><freejoint name="ball"/>'
                    f'<geom name="ball" type="sphere" size="{C.BALL_RADIUS}" mass="{C.BALL_MASS}" '
                    f'condim="6" friction="0.8 0.005 0.0002" rgba="1 0.5 0 1"/></body>\n')
    actuators = "\n".join(
        f'    <position name="{j}" joint="{j}" class="{C.GROUP_SERVO["legs" if "_leg_" in j else "arms"]}" '
        f'ctrlrange="{C.JOINT_LIMITS[j][0]:.9g} {C.JOINT_LIMITS[j][1]:.9g}"/>'
        for j in C.JOINT_NAMES
    )
    excludes = "\n".join(
        f'    <exclude body1="{side}_{a}" body2="{b if b == "torso" else side + "_" + b}"/>'
        for side in ("left", "right")
        for a, b in (("hip_side", "thigh"), ("calve", "foot"), ("hip_front", "torso"), ("ankle", "thigh"))
    )
    return f"""<mujoco model="bez1">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{timestep:.9g}" integrator="implicitfast"/>
  <size memory="256K"/>
  <default>
    <geom friction="{floor_friction} 0.005 0.0001" rgba="0.3 0.3 0.35 1"/>
    <site rgba="1 0 0 1" group="4"/>
    <default class="mx28"><joint damping="0.43" armature="0.005" frictionloss="0.05"/>
      <position kp="20" forcerange="-2.5 2.5"/></default>
    <default class="ax12"><joint damping="0.24" armature="0.003" frictionloss="0.03"/>
      <position kp="10" forcerange="-1.5 1.5"/></default>
  </default>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" friction="{floor_friction} 0.005 0.0001" rgba="0.2 0.5 0.2 1"/>
    <body name="{C.GOAL}" mocap="true" pos="2 0 0">
      <geom name="goal" type="cylinder" size="0.1 0.005" contype="0" conaffinity="0" rgba="1 1 0 0.6"/>
    </body>
{ball_xml}{robot}
  </worldbody>
  <contact>
{excludes}
  </contact>
  <actuator>
{actuators}
  </actuator>
</mujoco>
"""

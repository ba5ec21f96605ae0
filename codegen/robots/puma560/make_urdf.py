"""Write puma560.urdf from the PUMA 560 parameter table below.

Run ``python codegen/robots/puma560/make_urdf.py`` to rewrite the URDF; the
test suite checks that the committed file is what this script writes.

Sources
-------
Kinematics (standard DH), link masses, centres of mass and inertias:
    Armstrong, Khatib & Burdick (1986), as tabulated by the Robotics Toolbox
    for Python, ``roboticstoolbox.models.DH.Puma560`` (1.5.0).
Motor inertia Jm [kg m^2], gear ratio G, viscous B [N m s/rad] and Coulomb
Tc [N m] friction, motor side: Corke, same model.
Torque limits [N m]: Corke & Armstrong-Helouvry (1994), peak joint torques.

Referred to the joint side (gear ratio G, motor angle = G q):
    armature  = Jm G^2
    viscous   = B G^2
    Coulomb   = Tc |G|, with Tc the mean of the table's |Tc+| and |Tc-|
                because (6) is symmetric in the sign of qdot.

Assumptions (no table gives them):
    stiction  tau_sti = 0.5 tau_cou  (breakaway torque 1.5 x Coulomb)
    Stribeck  tau_dec = 1 / v_s^2 with Stribeck velocity v_s = 0.05 rad/s,
              i.e. 400 s^2/rad^2.
    velocity limit 4 rad/s on every joint (only used to bound sampling).

Frames
------
World frame = DH frame 0. URDF link i is DH frame i-1 rotated by q_i about
its z axis; DH frame i is then the constant transform
A_i = Tz(d_i) Tx(a_i) Rx(alpha_i) from it. The fixed link ``flange`` is DH
frame 6 (no tool). Link inertias, given in DH frame i about the centre of
mass, keep that orientation in the URDF's <inertial> frame.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

# Standard DH: a [m], d [m], alpha [rad] per joint.
DH_A = (0.0, 0.4318, 0.0203, 0.0, 0.0, 0.0)
DH_D = (0.67183, 0.0, 0.15005, 0.4318, 0.0, 0.0)
DH_ALPHA = (math.pi / 2, 0.0, -math.pi / 2, math.pi / 2, -math.pi / 2, 0.0)
QLIM = (
    (-2.792527, 2.792527),
    (-0.785398, 3.926991),
    (-3.926991, 0.785398),
    (-1.919862, 2.96706),
    (-1.745329, 1.745329),
    (-4.642576, 4.642576),
)

# Link mass [kg], centre of mass in DH frame i [m], inertia about the COM in
# DH frame i (Ixx, Iyy, Izz) [kg m^2]; the products of inertia are zero.
MASS = (0.0, 17.4, 4.8, 0.82, 0.34, 0.09)
COM = (
    (0.0, 0.0, 0.0),
    (-0.3638, 0.006, 0.2275),
    (-0.0203, -0.0141, 0.070),
    (0.0, 0.019, 0.0),
    (0.0, 0.0, 0.0),
    (0.0, 0.0, 0.032),
)
INERTIA = (
    (0.0, 0.35, 0.0),
    (0.13, 0.524, 0.539),
    (0.066, 0.086, 0.0125),
    (1.8e-3, 1.3e-3, 1.8e-3),
    (0.3e-3, 0.4e-3, 0.3e-3),
    (0.15e-3, 0.15e-3, 0.04e-3),
)

# Drive train, motor side.
JM = (200e-6, 200e-6, 200e-6, 33e-6, 33e-6, 33e-6)
GEAR = (-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686)
B_MOTOR = (1.48e-3, 0.817e-3, 1.38e-3, 71.2e-6, 82.6e-6, 36.7e-6)
TC_MOTOR = (
    (0.395, -0.435),
    (0.126, -0.071),
    (0.132, -0.105),
    (11.2e-3, -16.9e-3),
    (9.26e-3, -14.5e-3),
    (3.96e-3, -10.5e-3),
)
EFFORT = (97.6, 186.4, 89.4, 24.2, 20.1, 21.3)
VELOCITY_LIMIT = 4.0

STICTION_RATIO = 0.5
STRIBECK_VELOCITY = 0.05  # [rad/s]


def joint_params(i: int) -> dict[str, float]:
    """Joint-side drive parameters of joint i (0-based)."""
    g = GEAR[i]
    coulomb = 0.5 * (abs(TC_MOTOR[i][0]) + abs(TC_MOTOR[i][1])) * abs(g)
    return {
        "armature": JM[i] * g * g,
        "viscous": B_MOTOR[i] * g * g,
        "coulomb": coulomb,
        "stiction": STICTION_RATIO * coulomb,
        "stribeck": 1.0 / STRIBECK_VELOCITY**2,
    }


def _num(x: float) -> str:
    """Shortest round-trip text of a float, without '-0'."""
    return repr(0.0 if x == 0 else float(x))


def _vec(v) -> str:
    return " ".join(_num(x) for x in v)


def _const_transform(i: int) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """A_i = Tz(d) Tx(a) Rx(alpha) as URDF (xyz, rpy)."""
    return (DH_A[i], 0.0, DH_D[i]), (DH_ALPHA[i], 0.0, 0.0)


def _inertial(i: int) -> str:
    # COM of link i expressed in URDF link i: A_i applied to the DH-frame point.
    a, d, al = DH_A[i], DH_D[i], DH_ALPHA[i]
    cx, cy, cz = COM[i]
    xyz = (a + cx, math.cos(al) * cy - math.sin(al) * cz, d + math.sin(al) * cy + math.cos(al) * cz)
    ixx, iyy, izz = INERTIA[i]
    return (
        "    <inertial>\n"
        f'      <origin xyz="{_vec(xyz)}" rpy="{_vec((al, 0.0, 0.0))}"/>\n'
        f'      <mass value="{_num(MASS[i])}"/>\n'
        f'      <inertia ixx="{_num(ixx)}" ixy="0.0" ixz="0.0" iyy="{_num(iyy)}" iyz="0.0" izz="{_num(izz)}"/>\n'
        "    </inertial>\n"
    )


def urdf() -> str:
    """The PUMA 560 URDF as text."""
    out = [
        '<?xml version="1.0"?>\n',
        "<!-- Written by codegen/robots/puma560/make_urdf.py; edit the table there. -->\n",
        "<!-- The inertias are Armstrong, Khatib and Burdick (1986) as the Robotics Toolbox\n"
        "     tabulates them, kept as published: link1 has mass 0 and only its inertia about\n"
        "     joint 1's axis (nothing else of it acts on the chain), and link3's principal\n"
        "     moments (0.066, 0.086, 0.0125) break the triangle inequality. No rigid body has\n"
        "     them; nnosc generate warns about both (its strict option: an error). -->\n",
        '<robot name="puma560" xmlns:nnosc="urn:nnosc:urdf">\n',
        '  <link name="base_link"/>\n',
    ]
    for i in range(6):
        parent = "base_link" if i == 0 else f"link{i}"
        xyz, rpy = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0)) if i == 0 else _const_transform(i - 1)
        p = joint_params(i)
        out += [
            f'  <joint name="joint{i + 1}" type="revolute">\n',
            f'    <parent link="{parent}"/>\n',
            f'    <child link="link{i + 1}"/>\n',
            f'    <origin xyz="{_vec(xyz)}" rpy="{_vec(rpy)}"/>\n',
            '    <axis xyz="0.0 0.0 1.0"/>\n',
            f'    <limit lower="{_num(QLIM[i][0])}" upper="{_num(QLIM[i][1])}"'
            f' effort="{_num(EFFORT[i])}" velocity="{_num(VELOCITY_LIMIT)}"/>\n',
            f'    <dynamics damping="{_num(p["viscous"])}" friction="{_num(p["coulomb"])}"/>\n',
            f'    <nnosc:joint armature="{_num(p["armature"])}" stiction="{_num(p["stiction"])}"'
            f' stribeck="{_num(p["stribeck"])}"/>\n',
            "  </joint>\n",
            f'  <link name="link{i + 1}">\n',
            _inertial(i),
            "  </link>\n",
        ]
    xyz, rpy = _const_transform(5)
    out += [
        '  <joint name="flange_joint" type="fixed">\n',
        '    <parent link="link6"/>\n',
        '    <child link="flange"/>\n',
        f'    <origin xyz="{_vec(xyz)}" rpy="{_vec(rpy)}"/>\n',
        "  </joint>\n",
        '  <link name="flange"/>\n',
        "</robot>\n",
    ]
    return "".join(out)


def main(argv: list[str]) -> int:
    target = Path(argv[1]) if len(argv) > 1 else Path(__file__).with_name("puma560.urdf")
    target.write_text(urdf())
    print(f"wrote {target}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

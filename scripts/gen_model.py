#!/usr/bin/env python3
"""Writes model/kubir.xml: the KUBIR robot (thesis §2–§4; assumed values: model/README.md).

Every assumed dimension, mass and drive figure of the model lives in the
tables at the top of this file; model/README.md explains each one. The XML is
generated so that the four-bar loops close exactly at qpos0 (the MJCF
compiler takes each connect's second anchor from the qpos0 pose and does not
check it). Re-run after changing a value:  python3 scripts/gen_model.py
(`--out FILE` writes elsewhere: scripts/check-model.sh uses it to check that
the committed model/kubir.xml is exactly what this file generates).
"""
import argparse
import math
import os

# ---------------------------------------------------------------- geometry [m]
HIP_HALF_WIDTH = 0.10      # lateral distance hip-yaw axis to midline (0.20 between)
HIP_STACK = 0.04           # roll axis to pitch axis (D-H a2)
THIGH = 0.44               # hip pitch to knee (D-H a3)
SHANK = 0.44               # knee to ankle (D-H a4)
ANKLE_TO_SOLE = 0.10       # ankle axes to sole (D-H a6)
FOOT_LEN, FOOT_WID = 0.26, 0.16
HEEL_TO_ANKLE = 0.09
SOLE_PAD = 0.02            # sole box half-height
TOP_OF_HEAD = 0.72         # head top above the hip axes (straight-leg height 1.74)

# ---------------------------------------------------------------- masses [kg]
# from thesis §4.1's joint loads: foot 3, shank 3, thigh 5 (each including the
# linkage it carries); assumed (model/README.md): pelvis group 12 (pelvis + hip
# yaw/roll links + hip linkages), trunk 46, head 3, each arm 4.5; 92 in all.
HOUSING_MASS, NUT_MASS = 0.90, 0.15
M_FOOT = 3.0
M_SHANK = 3.0 - HOUSING_MASS - NUT_MASS   # ankle linkage rides on the shank
M_THIGH = 5.0 - HOUSING_MASS - NUT_MASS   # knee linkage rides on the thigh
M_YAW, M_ROLL = 1.0, 0.5                  # hip linkage rides on the roll link
M_PELVIS = 12.0 - 2 * (M_YAW + M_ROLL + HOUSING_MASS + NUT_MASS)
M_TRUNK = 46.0
M_NECK, M_EYE = 2.6, 0.2
ARM = [("armpit", 0.6), ("upper_arm", 1.6), ("forearm", 1.3), ("wrist", 0.6), ("hand", 0.4)]

# ---------------------------------------------------------------- four-bar (assumed)
A2, A3, A4, ALPHA = 0.03, 0.30, 0.07, math.radians(95.0)
LINKAGE_Y = 0.075          # linkage plane, outboard of the leg
# per joint: angle of JN at q = 0 measured in the x-z plane from +z towards +x
# (S is straight above J on the proximal link); beta = beta0 + sign*q
FOURBAR = {
    "thigh":       dict(phi_n0=math.radians(135.0), sign=+1),   # beta = 135 + q
    "knee":        dict(phi_n0=math.radians(-150.0), sign=-1),  # beta = 150 - q
    "ankle_pitch": dict(phi_n0=math.radians(100.0), sign=+1),   # beta = 100 + q
}

# ---------------------------------------------------------------- drives (Table 2.1/2.2)
LEAD = 0.002               # ball-screw lead l_b [m] (eq 4.4)
SCREW_EFF = 0.90           # ball-screw efficiency eta (eq 4.4)
GEARHEAD = 5.8
PEAK_FACTOR = 4.0          # assumed short-time peak / rated torque of the DC motors
SERVO_PEAK_FACTOR = 1.0    # RC servo figures are already their maximum torque
J_ROTOR = {"15V": 3.0e-6, "24V": 4.0e-6, "12V": 1.0e-6}   # assumed rotor inertia [kg m^2]
J_SCREW = 2.4e-6           # assumed screw inertia [kg m^2]
SCREW_N = 2 * math.pi * GEARHEAD / LEAD   # motor rad per metre of screw travel
SCREW_GEAR = SCREW_EFF * SCREW_N          # N of screw force per N m at the motor

# the RV reducers' ratios after the gearhead (the waist roll's belt adds 2:1)
RV_RATIO = {"waist_yaw": 71.0, "waist_roll": 50.5, "ankle_roll": 48.5}
# name: (motor, rated N m, reduction, is_servo)
DIRECT = {
    "waist_yaw":  ("15V", 0.077, GEARHEAD * RV_RATIO["waist_yaw"], False),
    "waist_roll": ("15V", 0.077, GEARHEAD * RV_RATIO["waist_roll"] * 2.0, False),
    "ankle_roll": ("15V", 0.077, GEARHEAD * RV_RATIO["ankle_roll"], False),
    "armpit":     ("12V", 0.0477, 100.0, False),
    "shoulder":   ("12V", 0.0477, 100.0, False),
    "elbow":      ("12V", 0.0477, 51.0, False),
    "wrist":      ("servo", 1.274, 1.0, True),
    "hand":       ("servo", 1.274, 1.0, True),
    "neck_pitch": ("servo", 1.274, 1.0, True),
    "eye_yaw":    ("servo", 1.274, 1.0, True),
}
LINKAGE_DRIVE = {"thigh": ("15V", 0.077), "knee": ("24V", 0.181), "ankle_pitch": ("24V", 0.181)}
SERVO_ARMATURE = 0.002

# ---------------------------------------------------------------- drive models (issue 25, MOTORS.md)
# The motor catalogue (model/motors.csv, one row per motor) is written into the
# model as numeric motor/<name> = MOTOR_FIELDS; each actuator's drive as
# text drive_motor/<actuator> and numeric drive/<actuator> = DRIVE_FIELDS.
# model/README.md cites every value with MOTORS.md's tag.
MOTOR_FIELDS = ("kind", "nominal_voltage", "kM", "kn", "R25", "I0", "J", "Rth1", "Rth2",
                "tau_w", "tau_m", "T_max", "nominal_torque", "max_speed", "servo_torque", "servo_speed")
DRIVE_FIELDS = ("supply_voltage", "current_limit", "ambient", "efficiency", "model_efficiency",
                "gearhead", "screw_lead", "model_rotor_inertia", "stage_torque_factor",
                "stage_torque_rating", "feed_force_intermittent", "axial_load_dynamic", "max_input_speed",
                "reducer_max_input_speed")
AMBIENT = 25.0             # [C] assumed room temperature
# [U] amplifier peak current: chosen so that kM x I_lim is today's peak_factor x rated torque
# (the ideal drive's ctrlrange), so that dc_motor and ideal differ only in speed, voltage and heat
def current_limit(motor, rated):
    return round(PEAK_FACTOR * rated / (MOTORS[motor]["kM"] * 1e-3), 1)
GP32_1STAGE_EFF = 0.80     # [F] GP 32 A/C 5.8:1 max. efficiency
GP32_1STAGE_INT = 1.25     # [F] GP 32 C 5.8:1 intermittent output torque [N m]
GP32_3STAGE_EFF = 0.70     # [F] GP 32 A/C 51:1
GP32_3STAGE_INT = 7.5      # [F] GP 32 C 51:1 intermittent output torque [N m]
GP32S_EFF = 0.75           # [F] GP 32 S 363973 gear + screw max. efficiency
GP32S_FEED_INT = 1255.0    # [F] GP 32 S intermittent feed force [N]
GP32S_AXIAL_DYN = 2700.0   # [F] GP 32 S max. axial load (dynamic) [N]
GP32_MAX_INPUT = 8000.0    # [F] GP 32 C / GP 32 S max. input speed [rpm]
RV_EFF = 0.80              # [U] RV / cycloid reducer efficiency, assumed
BELT_EFF = 0.95            # [U] the waist-roll belt stage, assumed
HD_EFF = 0.70              # [U] Harmonic Drive CSF-14-100 efficiency, assumed
HD_RATED = 7.8             # [F3] CSF-14-100 rated torque [N m] (its intermittent rating is [U])
# [U] the reducers' input-speed limits (MOTORS.md §5 found none), counted as overloads, never
# enforced; each an override (drive_overrides.<group>.reducer_max_input_speed):
# - Harmonic Drive: the CSF series' catalogue practice for size 14 with grease lubrication,
#   8500 rpm maximum input speed (3500 rpm the limit for the average); recalled, not read for
#   MOTORS.md; the HD sits on the motor shaft, so its input is the motor speed
HD_MAX_INPUT = 8500.0
# - RV: Nabtesco's RV-E tables rate an allowable maximum OUTPUT speed, not an input one; the
#   smallest frame, RV-6E (rated 58 N m, above the thesis's 40 / 30 N m outputs), allows
#   100 rpm out (recalled, not read for MOTORS.md); at the thesis's ratios that is an input
#   (after the 5.8:1 gearhead) of 100 x ratio rpm
RV_MAX_OUTPUT = 100.0
# joint kind: (motor, supply V, efficiency, gearhead ratio, screw lead,
#              stage_torque_factor (motor N m -> rated stage output N m), stage rating N m, max input rpm,
#              the RV / Harmonic Drive reducer's max input rpm, 0: no such reducer)
DRIVE = {
    "thigh":       ("RE35_273752", 15.0, GP32S_EFF, GEARHEAD, LEAD, 0, 0, GP32_MAX_INPUT, 0),
    "knee":        ("RE40_148867", 24.0, GP32S_EFF, GEARHEAD, LEAD, 0, 0, GP32_MAX_INPUT, 0),
    "ankle_pitch": ("RE40_148867", 24.0, GP32S_EFF, GEARHEAD, LEAD, 0, 0, GP32_MAX_INPUT, 0),
    "waist_yaw":   ("RE35_273752", 15.0, GP32_1STAGE_EFF * RV_EFF, GEARHEAD, 0,
                    GEARHEAD * GP32_1STAGE_EFF, GP32_1STAGE_INT, GP32_MAX_INPUT,
                    RV_MAX_OUTPUT * RV_RATIO["waist_yaw"]),
    "waist_roll":  ("RE35_273752", 15.0, GP32_1STAGE_EFF * RV_EFF * BELT_EFF, GEARHEAD, 0,
                    GEARHEAD * GP32_1STAGE_EFF, GP32_1STAGE_INT, GP32_MAX_INPUT,
                    RV_MAX_OUTPUT * RV_RATIO["waist_roll"]),
    "ankle_roll":  ("RE35_273752", 15.0, GP32_1STAGE_EFF * RV_EFF, GEARHEAD, 0,
                    GEARHEAD * GP32_1STAGE_EFF, GP32_1STAGE_INT, GP32_MAX_INPUT,
                    RV_MAX_OUTPUT * RV_RATIO["ankle_roll"]),
    "armpit":      ("RE30_12V", 12.0, HD_EFF, 0, 0, 100.0 * HD_EFF, HD_RATED, 0, HD_MAX_INPUT),
    "shoulder":    ("RE30_12V", 12.0, HD_EFF, 0, 0, 100.0 * HD_EFF, HD_RATED, 0, HD_MAX_INPUT),
    "elbow":       ("RE30_12V", 12.0, GP32_3STAGE_EFF, 51.0, 0, 51.0 * GP32_3STAGE_EFF, GP32_3STAGE_INT,
                    GP32_MAX_INPUT, 0),
    "wrist":       ("SERVO_1274", 0, 1.0, 0, 0, 0, 0, 0, 0),
    "hand":        ("SERVO_1274", 0, 1.0, 0, 0, 0, 0, 0, 0),
    "neck_pitch":  ("SERVO_1274", 0, 1.0, 0, 0, 0, 0, 0, 0),
    "eye_yaw":     ("SERVO_1274", 0, 1.0, 0, 0, 0, 0, 0, 0),
}


def read_motors():
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "model", "motors.csv")
    rows = [line for line in open(path, encoding="utf-8").read().splitlines()
            if line and not line.startswith("#")]
    head = rows[0].split(",")
    motors = {}
    for line in rows[1:]:
        cells = line.split(",", len(head) - 1)
        r = dict(zip(head, cells))
        m = {k: float(r[k]) for k in MOTOR_FIELDS if k != "kind"}
        m["kind"] = {"dc": 0.0, "servo": 1.0}[r["kind"]]
        motors[r["name"]] = m
    return motors


MOTORS = read_motors()


def motor_numeric(m):
    """SI units: kM N m/A, J kg m^2, nominal torque N m"""
    si = dict(m)
    si["kM"] = m["kM"] * 1e-3
    si["J"] = m["J"] * 1e-7
    si["nominal_torque"] = m["nominal_torque"] * 1e-3
    return [si[k] for k in MOTOR_FIELDS]


def drive_numeric(kind, rated, model_eff):
    motor, supply, eff, gh, lead, stage_factor, stage_rating, max_in, reducer_in = DRIVE[kind]
    m = MOTORS[motor]
    servo = m["kind"] == 1.0
    j_model = 0.0 if servo else J_ROTOR[LINKAGE_DRIVE[kind][0] if kind in LINKAGE_DRIVE else DIRECT[kind][0]]
    feed = GP32S_FEED_INT if lead else 0.0
    axial = GP32S_AXIAL_DYN if lead else 0.0
    ilim = 0.0 if servo else current_limit(motor, rated)
    vals = dict(supply_voltage=supply, current_limit=ilim, ambient=AMBIENT, efficiency=eff,
                model_efficiency=model_eff, gearhead=gh, screw_lead=lead, model_rotor_inertia=j_model,
                stage_torque_factor=stage_factor, stage_torque_rating=stage_rating,
                feed_force_intermittent=feed, axial_load_dynamic=axial, max_input_speed=max_in,
                reducer_max_input_speed=reducer_in)
    return motor, [vals[k] for k in DRIVE_FIELDS]

RANGES_DEG = {
    "waist_yaw": (-60, 60), "waist_roll": (-30, 30), "thigh": (-100, 30),
    "knee": (0, 120), "ankle_pitch": (-45, 45), "ankle_roll": (-30, 30),
    "armpit": (-10, 90), "shoulder": (-180, 60), "elbow": (-150, 0),
    "wrist": (-90, 90), "hand": (0, 60), "neck_pitch": (-40, 40), "eye_yaw": (-40, 40),
}


def f(x):
    return ("%.9f" % x).rstrip("0").rstrip(".") if abs(x) > 5e-10 else "0"


def vec(*xs):
    return " ".join(f(x) for x in xs)


def box_inertia(m, sx, sy, sz):
    return (m * (sy * sy + sz * sz) / 12, m * (sx * sx + sz * sz) / 12, m * (sx * sx + sy * sy) / 12)


def cyl_inertia_z(m, r, length):
    ixx = m * (3 * r * r + length * length) / 12
    return (ixx, ixx, m * r * r / 2)


def inertial(pos, m, diag):
    return '<inertial pos="%s" mass="%s" diaginertia="%s"/>' % (vec(*pos), f(m), vec(*diag))


def rot_y(phi, v):
    """rotate the (x, z) vector v by phi about +y (phi from +z towards +x)."""
    x, z = v
    return (x * math.cos(phi) + z * math.sin(phi), -x * math.sin(phi) + z * math.cos(phi))


def fourbar_block(side, joint, j_pos, ind):
    """Screw housing (child of the proximal link) for the loop at joint J.

    j_pos: J in the proximal link's frame (x, z); the proximal link and the
    distal link are aligned with the world at qpos0. Returns (xml for the
    housing body, N in world-aligned offsets from J, data for the numeric).
    """
    p = FOURBAR[joint]
    s = (j_pos[0], j_pos[1] + A3)                 # S straight above J
    n_rel = (A4 * math.sin(p["phi_n0"]), A4 * math.cos(p["phi_n0"]))  # N - J
    n = (j_pos[0] + n_rel[0], j_pos[1] + n_rel[1])
    beta0 = abs(p["phi_n0"])
    # triangle S-P-N: |SP| = d, |PN| = a2, angle at P = alpha
    d0 = 0.5 * (2 * A2 * math.cos(ALPHA) + math.sqrt(
        (2 * A2 * math.cos(ALPHA)) ** 2 + 4 * (A3 * A3 + A4 * A4 - A2 * A2 - 2 * A3 * A4 * math.cos(beta0))))
    sn = (n[0] - s[0], n[1] - s[1])
    l = math.hypot(*sn)
    gamma = math.asin(A2 * math.sin(ALPHA) / l)   # angle at S between SP and SN
    phi_sn = math.atan2(sn[0], sn[1])
    phi_u = phi_sn + gamma                         # screw axis direction S->P
    u = (math.sin(phi_u), math.cos(phi_u))
    pnut = (s[0] + d0 * u[0], s[1] + d0 * u[1])
    pin = (n[0] - pnut[0], n[1] - pnut[1])         # nut -> pin, world-aligned
    assert abs(math.hypot(*pin) - A2) < 1e-12, "bracket length"
    back = (-u[0], -u[1])
    cos_a = (pin[0] * back[0] + pin[1] * back[1]) / A2
    assert abs(cos_a - math.cos(ALPHA)) < 1e-12, "bracket angle"
    # pin in the housing frame (housing z axis = u, rotation about y by phi_u)
    pin_local = rot_y(-phi_u, pin)
    y = LINKAGE_Y if side == "left" else -LINKAGE_Y
    y_side = y  # linkage plane offset from the leg's own plane
    name = "%s_%s" % (side, joint)
    dmin = d_of(math.radians(1.0))
    dmax = d_of(math.radians(179.0))
    hi = cyl_inertia_z(HOUSING_MASS, 0.025, 0.20)
    qh = (math.cos(phi_u / 2), 0.0, math.sin(phi_u / 2), 0.0)
    xml = (
        f'{ind}<body name="{name}_housing" childclass="linkage" pos="{vec(s[0], y_side, s[1])}" quat="{vec(*qh)}">\n'
        f'{ind}  <joint name="{name}_pivot" type="hinge" axis="0 1 0"/>\n'
        f'{ind}  {inertial((0, 0, 0.08), HOUSING_MASS, hi)}\n'
        f'{ind}  <geom type="cylinder" fromto="0 0 -0.02 0 0 0.18" size="0.022"/>\n'
        f'{ind}  <site name="{name}_S" size="0.008"/>\n'
        f'{ind}  <body name="{name}_nut" pos="0 0 {f(d0)}">\n'
        f'{ind}    <joint name="{name}_screw" type="slide" axis="0 0 1" ref="{f(d0)}" limited="true" range="{vec(dmin, dmax)}" armature="{f(ARMATURE_SLIDE[joint])}" damping="{f(SLIDE_DAMPING)}"/>\n'
        f'{ind}    {inertial((0, 0, 0), NUT_MASS, (6e-5, 6e-5, 6e-5))}\n'
        f'{ind}    <geom class="nut" type="box" size="0.02 0.02 0.015"/>\n'
        f'{ind}    <geom type="capsule" fromto="0 0 0 {vec(pin_local[0], 0, pin_local[1])}" size="0.006"/>\n'
        f'{ind}    <site name="{name}_pin" pos="{vec(pin_local[0], 0, pin_local[1])}" size="0.007"/>\n'
        f'{ind}  </body>\n'
        f'{ind}</body>\n')
    lever = f'<geom class="linkage" type="capsule" fromto="{vec(0, y_side, 0)} {vec(n_rel[0], y_side, n_rel[1])}" size="0.01"/>'
    numeric = (name, [A2, A3, A4, ALPHA, beta0, p["sign"]])
    connect = (name, pin_local)
    return xml, lever, numeric, connect, (dmin, dmax)


def d_of(beta):
    c = 2 * A2 * math.cos(ALPHA)
    return 0.5 * (c + math.sqrt(c * c + 4 * (A3 * A3 + A4 * A4 - A2 * A2 - 2 * A3 * A4 * math.cos(beta))))


ARMATURE_SLIDE = {j: J_ROTOR[LINKAGE_DRIVE[j][0]] * SCREW_N ** 2 + J_SCREW * (2 * math.pi / LEAD) ** 2
                  for j in LINKAGE_DRIVE}
SLIDE_DAMPING = 50.0   # assumed viscous friction of nut and screw [N s/m]
HINGE_DAMPING = 0.5    # assumed joint friction of the direct drives [N m s/rad]


def armature_direct(kind):
    motor, _, red, servo = DIRECT[kind]
    return SERVO_ARMATURE if servo else J_ROTOR[motor] * red * red


def jnt(name, kind, axis, ind):
    lo, hi = RANGES_DEG[kind]
    return (f'{ind}<joint name="{name}" axis="{axis}" limited="true" range="{f(math.radians(lo))} {f(math.radians(hi))}"'
            f' armature="{f(armature_direct(kind))}" damping="{f(HINGE_DAMPING if not DIRECT[kind][3] else 0.05)}"/>\n')


def passive(name, kind, ind):
    lo, hi = RANGES_DEG[kind]
    return (f'{ind}<joint name="{name}" axis="0 1 0" limited="true" range="{f(math.radians(lo))} {f(math.radians(hi))}"'
            f' damping="0.1"/>\n')


def leg(side):
    sy = 1 if side == "left" else -1
    out, numerics, connects = [], [], []
    I = "    "
    yi = box_inertia(M_YAW, 0.08, 0.08, 0.04)
    ri = box_inertia(M_ROLL, 0.08, 0.06, 0.06)
    ti = cyl_inertia_z(M_THIGH, 0.06, THIGH)
    shi = cyl_inertia_z(M_SHANK, 0.045, SHANK)
    fi = box_inertia(M_FOOT, FOOT_LEN, FOOT_WID, 0.06)
    fx = -HEEL_TO_ANKLE + FOOT_LEN / 2
    hip_xml, hip_lever, hip_num, hip_con, _ = fourbar_block(side, "thigh", (0, -HIP_STACK), I * 3)
    knee_xml, knee_lever, knee_num, knee_con, _ = fourbar_block(side, "knee", (0, -THIGH), I * 4)
    ank_xml, ank_lever, ank_num, ank_con, _ = fourbar_block(side, "ankle_pitch", (0, -SHANK), I * 5)
    numerics += [hip_num, knee_num, ank_num]
    connects += [hip_con, knee_con, ank_con]
    out.append(f'{I}<body name="{side}_hip_yaw_link" pos="0 {f(sy * HIP_HALF_WIDTH)} 0">\n')
    out.append(jnt(f"{side}_waist_yaw", "waist_yaw", "0 0 1", I + "  "))
    out.append(f'{I}  {inertial((0, 0, 0.01), M_YAW, yi)}\n')
    out.append(f'{I}  <geom type="cylinder" fromto="0 0 -0.015 0 0 0.04" size="0.04" class="robot"/>\n')
    out.append(f'{I}  <body name="{side}_hip_roll_link">\n')
    out.append(jnt(f"{side}_waist_roll", "waist_roll", "1 0 0", I * 2))
    out.append(f'{I * 2}{inertial((0, 0, -0.02), M_ROLL, ri)}\n')
    out.append(f'{I * 2}<geom type="box" pos="0 0 -0.02" size="0.04 0.03 0.03" class="robot"/>\n')
    out.append(hip_xml)
    out.append(f'{I * 2}<body name="{side}_thigh_link" pos="0 0 {f(-HIP_STACK)}">\n')
    out.append(passive(f"{side}_thigh", "thigh", I * 3))
    out.append(f'{I * 3}{inertial((0, 0, -THIGH / 2), M_THIGH, ti)}\n')
    out.append(f'{I * 3}<geom type="capsule" fromto="0 0 -0.03 0 0 {f(-THIGH + 0.03)}" size="0.06" class="robot"/>\n')
    out.append(f'{I * 3}{hip_lever}\n')
    out.append(knee_xml)
    out.append(f'{I * 3}<body name="{side}_shank_link" pos="0 0 {f(-THIGH)}">\n')
    out.append(passive(f"{side}_knee", "knee", I * 4))
    out.append(f'{I * 4}{inertial((0, 0, -SHANK / 2), M_SHANK, shi)}\n')
    out.append(f'{I * 4}<geom type="capsule" fromto="0 0 -0.03 0 0 {f(-SHANK + 0.03)}" size="0.045" class="robot"/>\n')
    out.append(f'{I * 4}{knee_lever}\n')
    out.append(ank_xml)
    out.append(f'{I * 4}<body name="{side}_ankle_link" pos="0 0 {f(-SHANK)}">\n')
    out.append(passive(f"{side}_ankle_pitch", "ankle_pitch", I * 5))
    out.append(f'{I * 5}<inertial pos="0 0 0" mass="0.001" diaginertia="1e-6 1e-6 1e-6"/>\n')
    out.append(f'{I * 5}{ank_lever}\n')
    out.append(f'{I * 5}<body name="{side}_foot">\n')
    out.append(jnt(f"{side}_ankle_roll", "ankle_roll", "1 0 0", I * 6))
    out.append(f'{I * 6}{inertial((fx, 0, -0.07), M_FOOT - 0.001, fi)}\n')
    out.append(f'{I * 6}<geom name="{side}_sole" class="sole" type="box" pos="{vec(fx, 0, -ANKLE_TO_SOLE + SOLE_PAD)}" size="{vec(FOOT_LEN / 2, FOOT_WID / 2, SOLE_PAD)}"/>\n')
    out.append(f'{I * 6}<geom type="box" pos="0 0 -0.045" size="0.045 0.04 0.035" class="robot_visual"/>\n')
    out.append(f'{I * 6}<site name="{side}_sole" pos="0 0 {f(-ANKLE_TO_SOLE)}" size="0.01"/>\n')
    out.append(f'{I * 6}<site name="{side}_ankle_ft" pos="0 0 0" size="0.012"/>\n')
    # the foot's accelerometer at its COM: the F/T reading's inertia
    # compensation (the foot's m (a - g) below the sensor)
    out.append(f'{I * 6}<site name="{side}_foot_imu" pos="{vec(fx, 0, -0.07)}" size="0.01"/>\n')
    out.append(f'{I * 5}</body>\n{I * 4}</body>\n{I * 3}</body>\n{I * 2}</body>\n{I}  </body>\n{I}</body>\n')
    # the ankle pitch link is a tiny body: ankle pitch and roll axes intersect
    # (D-H a5 = 0); the foot carries the mass
    return "".join(out), numerics, connects


def arm(side):
    sy = 1 if side == "left" else -1
    I = "      "
    shoulder_z = 0.48
    ap_m, ua_m, fa_m, wr_m, ha_m = [m for _, m in ARM]
    out = []
    out.append(f'{I}<body name="{side}_armpit_link" pos="0 {f(sy * 0.25)} {f(shoulder_z)}">\n')
    out.append(jnt(f"{side}_armpit", "armpit", f"{sy} 0 0", I + "  "))
    out.append(f'{I}  {inertial((0, sy * 0.02, 0), ap_m, box_inertia(ap_m, 0.08, 0.08, 0.08))}\n')
    out.append(f'{I}  <geom type="sphere" pos="0 {f(sy * 0.02)} 0" size="0.05" class="robot"/>\n')
    out.append(f'{I}  <body name="{side}_upper_arm" pos="0 {f(sy * 0.04)} 0">\n')
    out.append(jnt(f"{side}_shoulder", "shoulder", "0 1 0", I * 2))
    out.append(f'{I * 2}{inertial((0, 0, -0.14), ua_m, cyl_inertia_z(ua_m, 0.04, 0.28))}\n')
    out.append(f'{I * 2}<geom type="capsule" fromto="0 0 -0.03 0 0 -0.25" size="0.04" class="robot"/>\n')
    out.append(f'{I * 2}<body name="{side}_forearm" pos="0 0 -0.28">\n')
    out.append(jnt(f"{side}_elbow", "elbow", "0 1 0", I * 2 + "  "))
    out.append(f'{I * 2}  {inertial((0, 0, -0.11), fa_m, cyl_inertia_z(fa_m, 0.035, 0.22))}\n')
    out.append(f'{I * 2}  <geom type="capsule" fromto="0 0 -0.02 0 0 -0.20" size="0.035" class="robot"/>\n')
    out.append(f'{I * 2}  <body name="{side}_wrist_link" pos="0 0 -0.23">\n')
    out.append(jnt(f"{side}_wrist", "wrist", "0 0 1", I * 3))
    out.append(f'{I * 3}{inertial((0, 0, -0.03), wr_m, box_inertia(wr_m, 0.06, 0.08, 0.06))}\n')
    out.append(f'{I * 3}<geom type="box" pos="0 0 -0.03" size="0.03 0.04 0.03" class="robot"/>\n')
    out.append(f'{I * 3}<body name="{side}_hand_link" pos="0.02 0 -0.06">\n')
    out.append(jnt(f"{side}_hand", "hand", "0 1 0", I * 3 + "  "))
    out.append(f'{I * 3}  {inertial((0, 0, -0.04), ha_m, box_inertia(ha_m, 0.02, 0.06, 0.08))}\n')
    out.append(f'{I * 3}  <geom type="box" pos="0 0 -0.04" size="0.01 0.03 0.04" class="robot"/>\n')
    out.append(f'{I * 3}</body>\n{I * 2}  </body>\n{I * 2}</body>\n{I}  </body>\n{I}</body>\n')
    return "".join(out)


def head():
    I = "      "
    neck_z = 0.57
    hz = TOP_OF_HEAD - neck_z
    out = [f'{I}<body name="head" pos="0 0 {f(neck_z)}">\n']
    out.append(jnt("neck_pitch", "neck_pitch", "0 1 0", I + "  "))
    out.append(f'{I}  {inertial((0, 0, 0.07), M_NECK, box_inertia(M_NECK, 0.18, 0.16, 0.14))}\n')
    out.append(f'{I}  <geom type="cylinder" fromto="0 0 0 0 0 0.03" size="0.03" class="robot"/>\n')
    out.append(f'{I}  <geom name="head_shell" type="box" pos="0 0 {f(hz - 0.07)}" size="0.09 0.08 0.07" class="robot" rgba="0.85 0.85 0.9 1"/>\n')
    for side, sy in (("left", 1), ("right", -1)):
        out.append(f'{I}  <body name="{side}_eye" pos="0.09 {f(sy * 0.035)} {f(hz - 0.06)}">\n')
        out.append(jnt(f"{side}_eye_yaw", "eye_yaw", "0 0 1", I * 2))
        out.append(f'{I * 2}{inertial((0.01, 0, 0), M_EYE, cyl_inertia_z(M_EYE, 0.02, 0.03))}\n')
        out.append(f'{I * 2}<geom type="cylinder" fromto="0 0 0 0.025 0 0" size="0.018" class="robot_visual" rgba="0.1 0.1 0.1 1"/>\n')
        out.append(f'{I * 2}<camera name="{side}_eye" pos="0.03 0 0" xyaxes="0 -1 0 0 0 1" fovy="60"/>\n')
        out.append(f'{I}  </body>\n')
    out.append(f'{I}</body>\n')
    return "".join(out)


def actuators():
    rows = []
    custom = []

    def direct(name, kind):
        """a direct-drive motor: gear = reduction, ctrl limit = rated x peak factor"""
        _, rated, red, servo = DIRECT[kind]
        lim = rated * (SERVO_PEAK_FACTOR if servo else PEAK_FACTOR)
        rows.append(f'    <motor name="{name}" joint="{name}" gear="{f(red)}" ctrllimited="true" ctrlrange="{f(-lim)} {f(lim)}"/>\n')
        custom.append((name, rated, red, kind, 1.0))
    for side in ("left", "right"):
        for kind in ("waist_yaw", "waist_roll", "thigh", "knee", "ankle_pitch", "ankle_roll"):
            name = f"{side}_{kind}"
            if kind in LINKAGE_DRIVE:
                rated = LINKAGE_DRIVE[kind][1]
                lim = rated * PEAK_FACTOR
                rows.append(f'    <motor name="{name}" joint="{name}_screw" gear="{f(SCREW_GEAR)}" ctrllimited="true" ctrlrange="{f(-lim)} {f(lim)}"/>\n')
                custom.append((name, rated, GEARHEAD, kind, SCREW_EFF))
            else:
                direct(name, kind)
    for side in ("left", "right"):
        for kind in ("armpit", "shoulder", "elbow", "wrist", "hand"):
            name = f"{side}_{kind}"
            direct(name, kind)
    for name, kind in (("neck_pitch", "neck_pitch"), ("left_eye_yaw", "eye_yaw"), ("right_eye_yaw", "eye_yaw")):
        direct(name, kind)
    return "".join(rows), custom


def main(out_path=None):
    legs, numerics, connects = {}, [], []
    for side in ("left", "right"):
        xml, nums, cons = leg(side)
        legs[side] = xml
        numerics += nums
        connects += cons
    act_xml, custom = actuators()
    pi = box_inertia(M_PELVIS, 0.24, 0.34, 0.12)
    ti = box_inertia(M_TRUNK, 0.30, 0.40, 0.45)
    hip_height = HIP_STACK + THIGH + SHANK + ANKLE_TO_SOLE
    s = []
    s.append('<!-- KUBIR: 25-DOF biped of Kim (2005), generated by scripts/gen_model.py: edit that file, not this one.\n'
             '     Units SI, angles in radians. x forward, y left, z up. The pelvis frame sits between the hip-yaw axes.\n'
             '     Every assumed value (geometry, inertias, linkage dimensions, rotor inertias, peak factor) is listed\n'
             '     with its source in model/README.md. -->\n')
    s.append('<mujoco model="kubir">\n')
    s.append('  <compiler angle="radian" inertiafromgeom="false" autolimits="false"/>\n')
    s.append('  <option timestep="0.001" integrator="Euler" solver="Newton" iterations="50" tolerance="1e-10" cone="pyramidal"/>\n')
    s.append('  <size njmax="1500" nconmax="300" nuser_body="0"/>\n')
    s.append('  <default>\n')
    s.append('    <!-- stiff loop closure: time constant 2*timestep (the smallest refsafe allows), solimp 0.9999;\n'
             '         re-set eq_solref[0] = 2*dt when the timestep changes (the runner does) -->\n')
    s.append('    <equality solref="0.002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>\n')
    s.append('    <geom contype="0" conaffinity="0" rgba="0.7 0.72 0.78 1"/>\n')
    s.append('    <default class="robot"><geom contype="2" conaffinity="1" rgba="0.78 0.8 0.86 1"/></default>\n')
    s.append('    <default class="robot_visual"><geom contype="0" conaffinity="0" rgba="0.35 0.37 0.42 1"/></default>\n')
    s.append('    <!-- rubber sole pad (§2.4): high friction, slightly soft -->\n')
    s.append('    <default class="sole"><geom contype="2" conaffinity="1" friction="1.0 0.02 0.001" solref="0.004 1" solimp="0.95 0.99 0.001" rgba="0.15 0.15 0.15 1"/></default>\n')
    s.append('    <!-- linkage parts never collide -->\n')
    s.append('    <default class="linkage"><geom contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1"/></default>\n')
    s.append('    <default class="nut"><geom contype="0" conaffinity="0" rgba="0.85 0.6 0.2 1"/></default>\n')
    s.append('  </default>\n\n')
    s.append('  <custom>\n')
    s.append(f'    <numeric name="peak_factor" data="{f(PEAK_FACTOR)}"/>\n')
    s.append(f'    <numeric name="servo_peak_factor" data="{f(SERVO_PEAK_FACTOR)}"/>\n')
    s.append(f'    <numeric name="screw_lead" data="{f(LEAD)}"/>\n')
    s.append(f'    <numeric name="screw_efficiency" data="{f(SCREW_EFF)}"/>\n')
    s.append(f'    <numeric name="gearhead" data="{f(GEARHEAD)}"/>\n')
    for name, rated, red, _, _ in custom:
        s.append(f'    <numeric name="rated_torque/{name}" data="{f(rated)}"/>\n')
        s.append(f'    <numeric name="reduction/{name}" data="{f(red)}"/>\n')
    for name, data in numerics:
        s.append(f'    <numeric name="fourbar/{name}" data="{vec(*data)}"/>\n')
    s.append(f'    <!-- drives (issue 25): motor/<name> = {" ".join(MOTOR_FIELDS)} (SI; kind 0 dc, 1 servo) -->\n')
    for mname, m in MOTORS.items():
        s.append(f'    <numeric name="motor/{mname}" data="{vec(*motor_numeric(m))}"/>\n')
    s.append(f'    <!-- drive/<actuator> = {" ".join(DRIVE_FIELDS)} -->\n')
    for name, rated, _, kind, model_eff in custom:
        motor, data = drive_numeric(kind, rated, model_eff)
        s.append(f'    <numeric name="drive/{name}" data="{vec(*data)}"/>\n')
        s.append(f'    <text name="drive_motor/{name}" data="{motor}"/>\n')
    s.append('  </custom>\n\n')
    s.append('  <worldbody>\n')
    s.append(f'    <body name="pelvis" pos="0 0 {f(hip_height)}">\n')
    s.append('      <freejoint name="root"/>\n')
    s.append(f'      {inertial((0, 0, 0.03), M_PELVIS, pi)}\n')
    s.append('      <geom name="pelvis_shell" type="box" pos="0 0 0.04" size="0.12 0.17 0.06" class="robot" rgba="0.25 0.45 0.8 1"/>\n')
    s.append('      <camera name="track" mode="track" pos="1.8 -2.6 0.35" xyaxes="0.822 0.569 0 -0.08 0.115 0.99"/>\n')
    s.append('      <body name="trunk" pos="0 0 0.10">\n')
    s.append(f'        {inertial((0, 0, 0.2), M_TRUNK, ti)}\n')
    s.append('        <geom name="trunk_shell" type="box" pos="0 0 0.225" size="0.15 0.2 0.225" class="robot" rgba="0.8 0.82 0.88 1"/>\n')
    s.append('        <site name="imu" pos="0 0 0.2" size="0.01"/>\n')
    s.append(head().replace("\n      ", "\n        ").replace('      <body name="head" pos="0 0 0.57">', '        <body name="head" pos="0 0 0.47">', 1))
    s.append(arm("left").replace("\n      ", "\n        ").replace(f'pos="0 0.25 0.48"', 'pos="0 0.25 0.38"', 1).replace("      <body name=\"left_armpit", "        <body name=\"left_armpit", 1))
    s.append(arm("right").replace("\n      ", "\n        ").replace(f'pos="0 -0.25 0.48"', 'pos="0 -0.25 0.38"', 1).replace("      <body name=\"right_armpit", "        <body name=\"right_armpit", 1))
    s.append('      </body>\n')
    s.append(legs["left"].replace("\n    ", "\n      ").replace("    <body name=\"left_hip", "      <body name=\"left_hip", 1))
    s.append(legs["right"].replace("\n    ", "\n      ").replace("    <body name=\"right_hip", "      <body name=\"right_hip", 1))
    s.append('    </body>\n')
    s.append('  </worldbody>\n\n')
    s.append('  <equality>\n')
    s.append('    <!-- four-bar loops: the nut pin meets the lever of the distal link (body2 anchor taken at qpos0) -->\n')
    distal = {"thigh": "thigh_link", "knee": "shank_link", "ankle_pitch": "ankle_link"}
    for name, pin in connects:
        side, joint = name.split("_", 1)
        s.append(f'    <connect name="{name}_loop" body1="{name}_nut" body2="{side}_{distal[joint]}" anchor="{vec(pin[0], 0, pin[1])}"/>\n')
    s.append('  </equality>\n\n')
    s.append('  <actuator>\n    <!-- ctrl = motor torque [N m]; linkage: gear = eta*2*pi*5.8/lead (screw force per motor N m) -->\n')
    s.append(act_xml)
    s.append('  </actuator>\n\n')
    s.append('  <sensor>\n')
    for side in ("left", "right"):
        s.append(f'    <force name="{side}_ankle_force" site="{side}_ankle_ft"/>\n')
        s.append(f'    <torque name="{side}_ankle_torque" site="{side}_ankle_ft"/>\n')
        s.append(f'    <accelerometer name="{side}_foot_accel" site="{side}_foot_imu"/>\n')
    s.append('    <gyro name="imu_gyro" site="imu"/>\n')
    s.append('    <accelerometer name="imu_accel" site="imu"/>\n')
    s.append('    <framequat name="imu_quat" objtype="site" objname="imu"/>\n')
    for name, _, _, _, _ in custom:
        s.append(f'    <jointpos name="{name}_pos" joint="{name}"/>\n')
    # joint velocities, what the drives' encoders give beside the angles
    for name, _, _, _, _ in custom:
        s.append(f'    <jointvel name="{name}_vel" joint="{name}"/>\n')
    s.append('  </sensor>\n')
    s.append('</mujoco>\n')
    path = out_path or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "model", "kubir.xml")
    with open(path, "w") as fh:
        fh.write("".join(s))
    print("wrote", os.path.normpath(path))


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description="Write the KUBIR MJCF (model/kubir.xml).")
    parser.add_argument("--out", help="write here instead of model/kubir.xml")
    main(parser.parse_args().out)

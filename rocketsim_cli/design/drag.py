"""Drag build-up (thesis section 4.5, 5.6): CD(Mach, Reynolds per metre) of one configuration.

Friction: eq. 4.59-4.61 with compressibility 4.66-4.69 and, on the turbulent part of each plate, the
roughness-limited coefficient 0.032 (k/L)^0.2 (research notes 5.2; the thesis has no roughness term). Pressure: nose and connectors
4.52-4.53, launch lugs 4.58, base 4.57, fin interference 4.56, fin friction with thickness 4.54.

Two choices go beyond the thesis, each a physical correction for rockets the thesis did not fly:
- ``friction_length="running"``: the boundary layer of the body does not restart at every joint. A part
  from x0 to x0 + L behind the nose tip carries the flat-plate friction of a plate of length x0 + L minus
  that of a plate of length x0 (the integral of the local coefficient); eq. 4.59's per-part length
  ("part", the thesis) keeps each part laminar at its leading edge and overstates the roughness floor of
  short parts. Fins start their own boundary layer either way.
- fin ``edges``: the thesis's fins are thin plates (eq. 4.54 is friction only). Real fins have blunt edges:
  a square leading edge carries the stagnation pressure 0.85 q_stag/q, a rounded or airfoil one the
  (1 - M^2)^-0.417 - 1 rise, both times cos^2 of the leading-edge sweep; a square trailing edge the base
  drag 0.12 + 0.13 M^2, a rounded one half of it (Hoerner ch. 3 and 16, as OpenRocket documents), all on
  span x thickness of each fin. These terms carry their own Mach dependence (no Prandtl-Glauert factor).
- tube fins: the walls wetted inside and out, the pressure drop of the flow through each tube (Darcy-
  Weisbach at the free-stream dynamic pressure, an upper bound: the inner flow is slower) on its bore, and a
  blunt face and base on each annulus.
- ``nose_pressure="forebody"``: eq. 4.52 fits Fig. 4.4, drag of cones standing alone in the flow; its
  0.233 at a zero half-angle is the cone's own base drag, which eq. 4.57 already counts for a nose on a
  body. A forebody joined to a cylinder has the subsonic pressure drag 0.8 sin^2(eps) (Hoerner, Fluid-
  Dynamic Drag, ch. 3; the value OpenRocket documents), zero for a slender nose as experiments show.
  eps there is the angle at the joint: a cone's half-angle, zero for the tangent shapes (ogive, parabola,
  ellipse, Haack, Von Karman), whose subsonic pressure recovers over the smooth shoulder.
Compressibility: Prandtl-Glauert (4.64) on the pressure-type terms below Mach 0.7 and above 1.2, nose wave
drag 4.65 above Mach 1, and between 0.7 and 1 a cubic matching value and slope of both sides (section 5.6).
Induced drag (4.55) depends on the angle of attack and is returned as a factor k with CD_ind = k alpha^2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

MACH_GRID = np.round(np.arange(0.0, 6.0001, 0.02), 10)
LOG10_RE_GRID = np.round(np.arange(1.0, 9.0001, 0.1), 10)  # Reynolds number per metre
MIN_RE_L = 100.0
OSWALD_E = 0.9  # eq. 4.55: e <= 1 (1 for elliptical planforms); trapezoidal fins ~0.9


@dataclass
class DragComponent:
    kind: str  # nose | body | connector | boattail | fins | tube_fins | lug | booster
    # tube_fins: wetted_area both walls, frontal_area the annuli, pressure_area the bores, thickness the bore
    name: str
    length: float = 0.0  # friction length [m]
    wetted_area: float = 0.0  # [m^2] (fins: planform of all fins, one side)
    pressure_area: float = 0.0  # Sb of eq. 4.53 [m^2]
    half_angle_deg: float = 0.0
    roughness: float = 20e-6
    thickness: float = 0.0
    root_chord: float = 0.0
    body_radius: float = 0.0
    count: int = 0
    frontal_area: float = 0.0  # launch lugs; fins: span x thickness x count
    edges: str = "thin"  # fins: thin | square | rounded | airfoil
    sweep_cos2: float = 1.0  # fins: cos^2 of the leading-edge sweep
    x_start: float = 0.0  # fore end behind the nose tip [m] (running friction length)
    joint_angle_deg: float | None = None  # noses: slope angle at the base (None: half_angle_deg, a cone)
    cd_override: float | None = None  # replaces this component's drag, on the reference area


@dataclass
class DragModel:
    components: list[DragComponent] = field(default_factory=list)
    reference_area: float = 1.0
    reference_diameter: float = 1.0
    base_diameter: float = 1.0  # aft diameter of the flying body (boat tail aft end)
    transition_reynolds: float = 5e5
    fin_sets: list = field(default_factory=list)  # (CNa on the reference area, planform of the set, aspect ratio)
    friction_length: str = "part"  # part (eq. 4.59, the thesis) | running (from the nose tip)
    nose_pressure: str = "cone"  # cone (eq. 4.52) | forebody (0.8 sin^2 eps)

    @property
    def override_cd(self) -> float:
        return sum(c.cd_override for c in self.components if c.cd_override is not None)


BODY_KINDS = ("nose", "body", "connector", "boattail")


def pressure_cd_cone(half_angle_deg):
    """eq. 4.52 (Fig. 4.4 fit)."""
    return 0.233 + 0.011 * half_angle_deg


def pressure_cd_forebody(half_angle_deg):
    """Subsonic pressure drag of a cone joined to a cylinder, on its base area (Hoerner ch. 3)."""
    return 0.8 * math.sin(math.radians(half_angle_deg)) ** 2


def nose_wave_cd(mach, half_angle_deg):
    """eq. 4.65, M > 1."""
    m = np.maximum(mach, 1.0)
    return (0.083 + 0.096 / m**2) * (half_angle_deg / 10.0) ** 1.69


def stagnation_cd(mach):
    """Blunt face: 0.85 q_stag / q (Hoerner ch. 16)."""
    m = np.asarray(mach, float)
    sub = 1 + m**2 / 4 + m**4 / 40
    ms = np.maximum(m, 1.0)
    sup = 1.84 - 0.76 / ms**2 + 0.166 / ms**4 + 0.035 / ms**6
    return 0.85 * np.where(m < 1, sub, sup)  # Mach 1 itself on the supersonic side, as the other terms


def blunt_base_cd(mach):
    """Base drag of a blunt trailing edge: 0.12 + 0.13 M^2, 0.25 / M above Mach 1 (Hoerner ch. 16)."""
    m = np.asarray(mach, float)
    return np.where(m < 1, 0.12 + 0.13 * m**2, 0.25 / np.maximum(m, 1.0))


def rounded_edge_cd(mach):
    """Rounded leading edge (Hoerner): (1 - M^2)^-0.417 - 1 below Mach 0.9, linear to 1 at Mach 1, then
    1.214 - 0.502/M^2 + 0.1095/M^4."""
    m = np.asarray(mach, float)
    low = (1 - np.minimum(m, 0.9) ** 2) ** -0.417 - 1
    mid = 1 - 1.785 * (m - 0.9)
    ms = np.maximum(m, 1.0)
    high = 1.214 - 0.502 / ms**2 + 0.1095 / ms**4
    return np.where(m < 0.9, low, np.where(m < 1.0, mid, high))


def fin_edge_cd(model: DragModel, mach):
    """Pressure drag of the fins' leading and trailing edges on the reference area (module docstring)."""
    out = np.zeros(np.shape(mach))
    for c in model.components:
        if c.cd_override is not None:
            continue
        if c.kind == "tube_fins":  # the tubes' annuli: a blunt face and a blunt base each
            out = out + (stagnation_cd(mach) + blunt_base_cd(mach)) * c.frontal_area / model.reference_area
            continue
        if c.kind != "fins" or c.edges == "thin":
            continue
        lead = stagnation_cd(mach) if c.edges == "square" else rounded_edge_cd(mach)
        trail = {"square": 1.0, "rounded": 0.5, "airfoil": 0.0}[c.edges] * blunt_base_cd(mach)
        out = out + (lead * c.sweep_cos2 + trail) * c.frontal_area / model.reference_area
    return out


def _turb_factor(mach):
    return np.where(mach < 1.0, 1 - 0.12 * mach**2, 1 / (1 + 0.15 * mach**2) ** 0.58)  # eq. 4.67, 4.69


def _lam_factor(mach):
    return np.where(mach < 1.0, 1.0, 1 / (1 + 0.045 * mach**2) ** 0.25)  # eq. 4.66, 4.68


def _rough(roughness_over_length, mach):
    """Fully rough turbulent plate, 0.032 (k/L)^0.2 with its compressibility (research notes 5.2)."""
    return 0.032 * roughness_over_length**0.2 * np.where(mach < 1, 1 - 0.1 * mach**2, 1 / (1 + 0.18 * mach**2))


def skin_friction(re_l, mach, re_tr=5e5, roughness_over_length=0.0, factors=None):
    """Flat-plate friction coefficient with transition (eq. 4.61) and compressibility (4.66-4.69).

    A roughness height k acts on the turbulent part of the plate only: both turbulent terms of eq. 4.61 (the
    plate of length L and the plate up to the transition point x_tr = L Re_tr / Re_L) take the larger of the
    smooth and the fully rough coefficient. A laminar plate is unchanged, and the coefficient stays continuous
    through Re_tr. ``factors`` = (turbulent, laminar) compressibility factors at ``mach``, if already computed."""
    re_l = np.maximum(np.asarray(re_l, float), MIN_RE_L)
    mach = np.asarray(mach, float)
    tf, lf = factors if factors is not None else (_turb_factor(mach), _lam_factor(mach))
    turb = 0.074 * re_l**-0.2 * tf
    if re_tr <= 0:  # a boundary layer tripped at the leading edge: the turbulent plate
        return np.maximum(turb, _rough(roughness_over_length, mach)) if roughness_over_length > 0 else turb
    turb_tr = 0.074 * re_tr**-0.2 * tf
    if roughness_over_length > 0:
        turb = np.maximum(turb, _rough(roughness_over_length, mach))
        turb_tr = np.maximum(turb_tr, _rough(roughness_over_length * np.maximum(re_l / re_tr, 1.0), mach))
    lam_full = 1.33 * re_l**-0.5 * lf
    corr = re_tr / re_l * (turb_tr - 1.33 * re_tr**-0.5 * lf)
    return np.where(re_l <= re_tr, lam_full, turb - corr)  # eq. 4.61


def _incompressible_parts(model: DragModel, mach, re_unit):
    """Friction-type and pressure-type CD on the reference area, at arrays mach and re_unit."""
    s = model.reference_area
    fric = np.zeros(np.broadcast(mach, re_unit).shape)
    fore_body = np.zeros_like(fric)
    press = np.zeros_like(fric)
    wave_angle = None
    wave_area = 0.0
    factors = (_turb_factor(mach), _lam_factor(mach))
    for c in model.components:
        if c.cd_override is not None:  # a measured or given CD stands for the part (_branch adds it)
            continue
        if c.kind == "fins":
            chord = c.length
            cf = skin_friction(re_unit * chord, mach, model.transition_reynolds, c.roughness / chord, factors)
            fric = fric + 2 * cf * (1 + 2 * c.thickness / chord) * c.wetted_area / s  # eq. 4.54
            fric = fric + 2 * cf * c.root_chord * c.body_radius * c.count / s  # eq. 4.56
            continue
        if c.kind == "tube_fins":
            # walls wetted inside and out, and the pressure drop of the flow through the tubes (Darcy-Weisbach,
            # Blasius 0.316 Re_d^-0.25, or 64/Re_d when laminar) on their bore, all at the free-stream q
            cf = skin_friction(re_unit * c.length, mach, model.transition_reynolds,
                               c.roughness / max(c.length, 1e-6), factors)
            fric = fric + cf * c.wetted_area / s
            re_d = np.maximum(re_unit * c.thickness, 1.0)
            darcy = np.where(re_d < 2300, 64 / re_d, 0.316 * re_d**-0.25)
            fric = fric + darcy * c.length / c.thickness * c.pressure_area / s
            continue
        if c.kind == "lug":
            press = press + (1.2 * c.frontal_area + 0.0045 * c.wetted_area) / s  # eq. 4.58
            continue
        if model.friction_length == "running" and c.kind in BODY_KINDS and c.x_start > 0:
            x0, x1 = c.x_start, c.x_start + max(c.length, 1e-6)
            cf0 = skin_friction(re_unit * x0, mach, model.transition_reynolds, c.roughness / x0, factors)
            cf1 = skin_friction(re_unit * x1, mach, model.transition_reynolds, c.roughness / x1, factors)
            cf = (cf1 * x1 - cf0 * x0) / (x1 - x0)  # the plate from the tip to x1 minus the plate to x0
        else:
            cf = skin_friction(re_unit * c.length, mach, model.transition_reynolds,
                               c.roughness / max(c.length, 1e-6), factors)
        term_f = cf * c.wetted_area / s
        term_p = 0.0
        if c.kind in ("nose", "connector", "booster") and c.pressure_area > 0:
            if model.nose_pressure == "forebody":
                joint = c.half_angle_deg if c.joint_angle_deg is None else c.joint_angle_deg
                cdp = pressure_cd_forebody(joint)
            else:
                cdp = pressure_cd_cone(c.half_angle_deg)
            term_p = cdp * c.pressure_area / s  # eq. 4.52, 4.53
        fric = fric + term_f
        press = press + term_p
        if c.kind in ("nose", "body", "connector", "boattail"):
            fore_body = fore_body + term_f + term_p
        if c.kind == "booster" and c.count > 0 and c.frontal_area > 0:
            # each booster's own blunt base, eq. 4.57 on its fore-body drag: 0.029 (A_b/S)^1.5 / sqrt(CD_fb)
            a1 = c.frontal_area / c.count / s
            press = press + c.count * 0.029 * a1**1.5 / np.sqrt(np.maximum((term_f + term_p) / c.count, 1e-4))
        if c.kind == "nose":
            wave_angle, wave_area = c.half_angle_deg, c.pressure_area
    base = 0.029 * (model.base_diameter / model.reference_diameter) ** 3 / np.sqrt(np.maximum(fore_body, 1e-4))
    press = press + base  # eq. 4.57
    return fric, press, wave_angle, wave_area


def _branch(model, mach, re_unit, supersonic: bool):
    fric, press, wave_angle, wave_area = _incompressible_parts(model, mach, re_unit)
    edges = fin_edge_cd(model, mach) + model.override_cd
    if not supersonic:
        return fric + press / np.sqrt(1 - np.minimum(mach, 0.7) ** 2) + edges  # eq. 4.64
    pg = 1 / np.sqrt(np.maximum(mach, 1.2) ** 2 - 1)  # eq. 4.64, held at its 1.2 value between 1 and 1.2
    out = fric + press * pg + edges
    if wave_angle is not None:
        out = out + nose_wave_cd(mach, wave_angle) * wave_area / model.reference_area  # eq. 4.65
    return out


def cd_build_up(model: DragModel, mach, re_unit):
    """CD at Mach numbers and Reynolds numbers per metre (broadcast), on the configuration's reference area."""
    mach = np.asarray(mach, float)
    re_unit = np.asarray(re_unit, float)
    mach, re_unit = np.broadcast_arrays(mach, re_unit)
    out = np.empty(mach.shape)
    sub = mach <= 0.7
    sup = mach >= 1.0
    mid = ~sub & ~sup
    if sub.any():
        out[sub] = _branch(model, mach[sub], re_unit[sub], False)
    if sup.any():
        out[sup] = _branch(model, mach[sup], re_unit[sup], True)
    if mid.any():
        m, r = mach[mid], re_unit[mid]
        h = 1e-4
        a0 = _branch(model, np.full_like(m, 0.7), r, False)
        a1 = _branch(model, np.full_like(m, 1.0), r, True)
        d0 = (a0 - _branch(model, np.full_like(m, 0.7 - h), r, False)) / h
        d1 = (_branch(model, np.full_like(m, 1.0 + h), r, True) - a1) / h
        t = (m - 0.7) / 0.3
        h00, h10, h01, h11 = 2 * t**3 - 3 * t**2 + 1, t**3 - 2 * t**2 + t, -2 * t**3 + 3 * t**2, t**3 - t**2
        out[mid] = h00 * a0 + h10 * 0.3 * d0 + h01 * a1 + h11 * 0.3 * d1  # section 5.6: cubic fit 0.7 < M < 1
    return out


def cd_table(model: DragModel):
    """CD on the fixed (Mach, log10 Re per metre) grids."""
    m, r = np.meshgrid(MACH_GRID, 10.0**LOG10_RE_GRID, indexing="ij")
    return cd_build_up(model, m, r)


def induced_drag_factor(model: DragModel) -> float:
    """eq. 4.55 summed over the fin sets: CD_ind = k alpha^2.

    The fins' lift coefficient on their own planform S_f is C_L = CNa S alpha / S_f (CNa on the reference
    area S, eq. 3.37), so CD_ind = C_L^2 S_f / (pi Lambda e S) = CNa^2 S / (S_f pi Lambda e) alpha^2, with the
    aspect ratio of a fin against the body Lambda = 2 b^2 / S_panel."""
    s = model.reference_area
    return sum(cna**2 * s / (area * math.pi * aspect * OSWALD_E) for cna, area, aspect in model.fin_sets if area > 0)

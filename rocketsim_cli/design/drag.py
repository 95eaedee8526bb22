"""Drag build-up (thesis section 4.5, 5.6): CD(Mach, Reynolds per metre) of one configuration.

Friction: eq. 4.59-4.61 with compressibility 4.66-4.69 and OpenRocket's roughness-limited floor
0.032 (k/L)^0.2 (research notes 5.2; the thesis has no roughness term). Pressure: nose and connectors
4.52-4.53, launch lugs 4.58, base 4.57, fin interference 4.56, fin friction with thickness 4.54.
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
    kind: str  # nose | body | connector | boattail | fins | lug | booster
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
    frontal_area: float = 0.0  # launch lugs


@dataclass
class DragModel:
    components: list[DragComponent] = field(default_factory=list)
    reference_area: float = 1.0
    reference_diameter: float = 1.0
    base_diameter: float = 1.0  # aft diameter of the flying body (boat tail aft end)
    transition_reynolds: float = 5e5
    fin_sets: list = field(default_factory=list)  # (CNa on the reference area, planform of the set, aspect ratio)


def pressure_cd_cone(half_angle_deg):
    """eq. 4.52 (Fig. 4.4 fit)."""
    return 0.233 + 0.011 * half_angle_deg


def nose_wave_cd(mach, half_angle_deg):
    """eq. 4.65, M > 1."""
    m = np.maximum(mach, 1.0)
    return (0.083 + 0.096 / m**2) * (half_angle_deg / 10.0) ** 1.69


def _turb_factor(mach):
    return np.where(mach < 1.0, 1 - 0.12 * mach**2, 1 / (1 + 0.15 * mach**2) ** 0.58)  # eq. 4.67, 4.69


def _lam_factor(mach):
    return np.where(mach < 1.0, 1.0, 1 / (1 + 0.045 * mach**2) ** 0.25)  # eq. 4.66, 4.68


def skin_friction(re_l, mach, re_tr=5e5, roughness_over_length=0.0, factors=None):
    """Flat-plate friction coefficient with transition (eq. 4.61) and compressibility (4.66-4.69).
    ``factors`` = (turbulent, laminar) compressibility factors at ``mach``, if already computed."""
    re_l = np.maximum(np.asarray(re_l, float), MIN_RE_L)
    mach = np.asarray(mach, float)
    tf, lf = factors if factors is not None else (_turb_factor(mach), _lam_factor(mach))
    turb = 0.074 * re_l**-0.2 * tf
    lam_full = 1.33 * re_l**-0.5 * lf
    corr = re_tr / re_l * (0.074 * re_tr**-0.2 * tf - 1.33 * re_tr**-0.5 * lf)
    cf = np.where(re_l <= re_tr, lam_full, turb - corr)  # eq. 4.61
    if roughness_over_length > 0:
        rough = 0.032 * roughness_over_length**0.2 * np.where(mach < 1, 1 - 0.1 * mach**2, 1 / (1 + 0.18 * mach**2))
        cf = np.maximum(cf, rough)
    return cf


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
        if c.kind == "fins":
            chord = c.length
            cf = skin_friction(re_unit * chord, mach, model.transition_reynolds, c.roughness / chord, factors)
            fric = fric + 2 * cf * (1 + 2 * c.thickness / chord) * c.wetted_area / s  # eq. 4.54
            fric = fric + 2 * cf * c.root_chord * c.body_radius * c.count / s  # eq. 4.56
            continue
        if c.kind == "lug":
            press = press + (1.2 * c.frontal_area + 0.0045 * c.wetted_area) / s  # eq. 4.58
            continue
        cf = skin_friction(re_unit * c.length, mach, model.transition_reynolds, c.roughness / max(c.length, 1e-6),
                           factors)
        term_f = cf * c.wetted_area / s
        term_p = 0.0
        if c.kind in ("nose", "connector", "booster") and c.pressure_area > 0:
            term_p = pressure_cd_cone(c.half_angle_deg) * c.pressure_area / s  # eq. 4.52, 4.53
        fric = fric + term_f
        press = press + term_p
        if c.kind in ("nose", "body", "connector", "boattail"):
            fore_body = fore_body + term_f + term_p
        if c.kind == "nose":
            wave_angle, wave_area = c.half_angle_deg, c.pressure_area
    base = 0.029 * (model.base_diameter / model.reference_diameter) ** 3 / np.sqrt(np.maximum(fore_body, 1e-4))
    press = press + base  # eq. 4.57
    return fric, press, wave_angle, wave_area


def _branch(model, mach, re_unit, supersonic: bool):
    fric, press, wave_angle, wave_area = _incompressible_parts(model, mach, re_unit)
    if not supersonic:
        return fric + press / np.sqrt(1 - np.minimum(mach, 0.7) ** 2)  # eq. 4.64
    pg = 1 / np.sqrt(np.maximum(mach, 1.2) ** 2 - 1)  # eq. 4.64, held at its 1.2 value between 1 and 1.2
    out = fric + press * pg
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

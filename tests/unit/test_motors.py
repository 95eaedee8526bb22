"""Motor files, designations, the motor model and the library."""

import math

import numpy as np
import pytest

from rocketsim_cli.errors import MotorFileError, MotorNotFoundError
from rocketsim_cli.propulsion.designation import class_limits, impulse_class, parse_designation
from rocketsim_cli.propulsion.eng import parse_eng
from rocketsim_cli.propulsion.library import MotorLibrary
from rocketsim_cli.propulsion.motor import motor_tables
from rocketsim_cli.propulsion.rse import parse_rse
from tests.conftest import ROOT

LIB = MotorLibrary()
MOTOR_FILES = sorted((ROOT / "rocketsim_cli" / "data" / "motors").glob("*.eng")) + sorted((ROOT / "rocketsim_cli" / "data" / "motors").glob("*.rse"))
# the designation's average thrust against I / (time above 5 % of peak), within 25 %, except these curves,
# whose designation number is not an average of the curve (checked one by one, see README "Motors"):
# 1/4A2 (1.35), 1/2A6 (0.67), A10T (0.25: the '10' is near the peak), A8 Estes (0.44) and Quest (0.66),
# Quest C6-0 (0.69)
AVG_THRUST_EXCEPTIONS = {"1/4A2", "1/2A6", "A10T", "A8", "C6-0"}


def test_library_has_at_least_40_motors_from_quarter_a_to_m():
    assert len(LIB.entries) >= 40
    classes = {impulse_class(e.data.total_impulse_ns) for e in LIB.entries}
    assert {"1/4A", "1/2A", "A", "B", "C", "D", "E", "F", "G", "H", "I", "J", "K", "L", "M"} <= classes


@pytest.mark.parametrize("path", MOTOR_FILES, ids=lambda p: p.name)
def test_every_shipped_file_parses_and_its_impulse_is_in_its_class(path):
    from rocketsim_cli.propulsion.library import read_motor_file

    for m in read_motor_file(path):
        assert "source:" in path.read_text(encoding="latin-1").splitlines()[0]
        d = parse_designation(m.designation)
        lo, hi = class_limits(d.code)
        assert lo - 0.02 * hi <= m.total_impulse_ns <= hi * 1.001, (m.designation, m.total_impulse_ns)
        if m.designation not in AVG_THRUST_EXCEPTIONS:
            assert m.nar_average_thrust_n == pytest.approx(d.average_thrust_n, rel=0.25), m.designation
        else:
            assert not m.nar_average_thrust_n == pytest.approx(d.average_thrust_n, rel=0.25), \
                f"{m.designation} is listed as an exception but agrees: take it off the list"


@pytest.mark.parametrize("text,code,thrust,delay,plugged,prop", [
    ("C6-5", "C", 6, 5.0, False, ""), ("1/2A3-2T", "1/2A", 3, 2.0, False, ""), ("D12-0", "D", 12, 0.0, False, ""),
    ("F15-P", "F", 15, None, True, ""), ("M1550R", "M", 1550, None, False, "R"),
    ("H128W-14A", "H", 128, 14.0, False, "W"), ("M1670-BS", "M", 1670, None, False, "BS"),
])
def test_designations(text, code, thrust, delay, plugged, prop):
    d = parse_designation(text)
    assert (d.code, d.average_thrust_n, d.delay_s, d.plugged, d.propellant) == (code, thrust, delay, plugged, prop)
    assert d.booster == (delay == 0.0)


def test_class_limits_double_each_letter_up_to_o():
    assert class_limits("A") == (1.26, 2.5)
    assert class_limits("D") == (10.01, 20.0)  # Table 2.1
    assert class_limits("I")[1] == 640.0
    assert class_limits("O")[1] == 2.5 * 2**14
    assert impulse_class(16.84) == "D" and impulse_class(5529) == "M"


def test_thesis_motors_table_6_1():
    d12, _ = LIB.find("Estes D12-0")
    c6, _ = LIB.find("Estes C6-0")
    assert d12.data.average_thrust_n == pytest.approx(10.21, abs=0.01)  # Table 6.1: 10.21 N
    assert d12.data.burn_time_s == pytest.approx(1.65, abs=1e-9)  # 1.65 s
    assert c6.data.average_thrust_n == pytest.approx(4.74, abs=0.01)  # 4.74 N
    assert c6.data.burn_time_s == pytest.approx(1.86, abs=1e-9)  # 1.86 s
    peak_time = d12.data.time_s[np.argmax(d12.data.thrust_n)]
    assert d12.data.max_thrust_n == pytest.approx(29.73) and 0.25 < peak_time < 0.32  # Fig. 5.15: peak ~30 N


@pytest.mark.parametrize("name,delay", [("Estes D12-0", 0), ("Estes C6-5", 5), ("AeroTech M1550R", None),
                                        ("Cesaroni M1670", None), ("Estes B6-4", 4)])
def test_mass_conservation(name, delay):
    entry, _ = LIB.find(name)
    mt = motor_tables(entry.data, delay)
    burning = mt.time_s <= mt.burn_time_s
    consumed = np.trapezoid(mt.mass_flow_kgps[burning], mt.time_s[burning])
    assert consumed == pytest.approx(entry.data.propellant_mass_kg, rel=1e-9)
    end = mt.total_impulse_ns and mt.mass_kg[-1]
    assert end == pytest.approx(entry.data.total_mass_kg - entry.data.propellant_mass_kg - mt.delay_charge_kg
                                - mt.ejection_charge_kg, rel=1e-12)
    assert mt.mass_kg[0] == pytest.approx(entry.data.total_mass_kg)
    assert np.all(np.diff(mt.mass_kg) <= 1e-15)


def test_end_burner_cm_moves_towards_the_top_and_core_burner_cm_stays():
    entry, _ = LIB.find("Estes D12-0")
    mt = motor_tables(entry.data, 0, "end")
    # the grain sits on the nozzle and burns from it: the CM starts aft of the middle and ends at the casing's
    assert mt.cm_m[0] > mt.length_m / 2
    assert mt.cm_m[-1] == pytest.approx(mt.length_m / 2, rel=1e-12)
    # with a delay (eq. 4.29): ejection charge, delay and propellant fill the casing from the cap to the nozzle,
    # so the propellant's aft face is at the nozzle at lift-off
    from rocketsim_cli.propulsion import motor as motormod

    entry, _ = LIB.find("Estes C6-5")
    mt = motor_tables(entry.data, 5.0, "end")
    r_int = motormod.CASE_INNER_RADIUS_FRACTION * entry.data.diameter_m / 2
    lp0 = entry.data.propellant_mass_kg / (motormod.BLACK_POWDER_DENSITY_KGM3 * math.pi * r_int**2)
    mf, md, me = mt.final_mass_kg, mt.delay_charge_kg, mt.ejection_charge_kg
    lg = motormod.CAP_GAP_FRACTION * mt.length_m
    le = me / (motormod.BLACK_POWDER_DENSITY_KGM3 * math.pi * r_int**2)
    x_p = mt.length_m * (1 - motormod.NOZZLE_FRACTION) - lp0 / 2
    ld = mt.length_m * (1 - motormod.NOZZLE_FRACTION) - lp0 - le - lg
    x_d, x_e = lg + le + ld / 2, lg + le / 2
    m0 = mt.mass_kg[0]
    expected = (mf * mt.length_m / 2 + entry.data.propellant_mass_kg * x_p + md * x_d + me * x_e) / m0  # eq. 4.21
    assert mt.cm_m[0] == pytest.approx(expected, rel=1e-9)
    entry, _ = LIB.find("AeroTech M1550R")
    mt = motor_tables(entry.data, None, "core")
    mp = mt.mass_kg - mt.final_mass_kg
    x_p = (mt.cm_m * mt.mass_kg - mt.final_mass_kg * mt.length_m / 2)[mp > 1e-6] / mp[mp > 1e-6]
    assert np.ptp(x_p) < 1e-9  # a core burner's propellant CM stays put (eq. 4.29 note)


def test_lookup_is_forgiving_and_suggests():
    assert LIB.find("estes  d12-0")[0].data.designation == "D12"
    assert LIB.find("aerotech m1550r")[0].data.designation == "M1550R"
    with pytest.raises(MotorNotFoundError) as exc:
        LIB.find("Estes D13-0")
    assert exc.value.suggestions
    with pytest.raises(MotorNotFoundError) as exc:
        LIB.find("C6-0")
    assert exc.value.ambiguous


ENG_OK = "; comment\r\nX1 18 70 0-5 0.01 0.02 Test\r\n0.1 5\r\n0.5 4\r\n1.0 0\r\n"


def test_eng_reader_tolerates_crlf_comments_and_several_motors():
    motors = parse_eng(ENG_OK + "\n" + ENG_OK.replace("X1", "X2"), "two.eng")
    assert [m.designation for m in motors] == ["X1", "X2"]
    assert motors[0].time_s[0] == 0.0 and motors[0].delays == ("0", "5")


@pytest.mark.parametrize("text,line,words", [
    ("X1 18 70 0 0.01 0.02 T\n0.1 5\n0.05 4\n0.2 0\n", 3, "does not increase"),
    ("X1 18 70 0 0.01 0.02 T\n0.1 5\n0.2 -4\n0.3 0\n", 3, "negative thrust"),
    ("X1 18 70 0 0.01\n0.1 5\n", 1, "7 fields"),
    ("X1 18 seventy 0 0.01 0.02 T\n0.1 5\n", 1, "length"),
])
def test_eng_reader_names_file_and_line_of_defects(text, line, words):
    with pytest.raises(MotorFileError) as exc:
        parse_eng(text, "bad.eng")
    assert exc.value.source == "bad.eng" and exc.value.line == line and words in exc.value.message


def test_rse_reader_reads_mass_and_cg_columns():
    text = (ROOT / "rocketsim_cli" / "data" / "motors" / "Estes_C6.rse").read_text()
    m = parse_rse(text, "Estes_C6.rse")[0]
    assert m.propellant_mass_curve_kg is not None and m.propellant_mass_curve_kg[0] == pytest.approx(0.0108)
    assert m.cg_curve_m[0] == pytest.approx(0.035)
    assert m.total_impulse_ns == pytest.approx(8.817, rel=2e-3)


def test_ejection_charge_from_the_ideal_gas_eq_4_8():
    from rocketsim_cli.propulsion.motor import ejection_charge_mass

    # 150 N to pop the nose of a 30 cm interior: 34.75e-3 * 150 * 0.3 / (8.314 * 2600) = 7.23e-5 kg
    assert ejection_charge_mass(150.0, 0.3) == pytest.approx(34.75e-3 * 150 * 0.3 / (8.314462618 * 2600), rel=1e-12)
    assert 0.05e-3 < ejection_charge_mass(150.0, 0.3) < 0.5e-3  # the 0.3-0.5 g range of section 4.1 or below


def test_measured_mass_and_cm_tables_replace_the_model():
    from types import SimpleNamespace

    from rocketsim_cli.propulsion.resolve import resolve_motor

    ref = SimpleNamespace(name="Estes D12-0", manufacturer=None, delay=None, file=None, thrust=None,
                          thrust_curve=None, grain="end", thrust_scale=1.0,
                          mass_table=[[0.0, 0.0426], [1.65, 0.0215]], cm_table=[[0.0, 0.030], [1.65, 0.040]])
    _, data, mt = resolve_motor(ref, LIB)
    i = np.searchsorted(mt.time_s, 0.825)
    assert mt.mass_kg[i] == pytest.approx(0.0426 - (0.0426 - 0.0215) * mt.time_s[i] / 1.65, rel=1e-3)
    assert mt.cm_m[i] == pytest.approx(0.030 + 0.010 * mt.time_s[i] / 1.65, rel=1e-6)

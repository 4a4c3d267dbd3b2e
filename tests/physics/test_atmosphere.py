"""Tests of fmus.physics.atmosphere (1976 U.S. Standard Atmosphere, NOAA-S/T 76-1562).

Four independent references, none computed with the module's own formulas:

1. Published values of the standard's tables (Table I: geometric altitude, metric;
   Table III: speed of sound; Table 4: layer bases), transcribed by other projects.
   Where each number comes from is noted next to it.
2. The independent implementation ``ambiance`` (ICAO 1993 standard atmosphere, which
   is the 1976 standard below 80 km geopotential), only used here.
3. NASA NESC 6-DOF check-case outputs (NASA/TM-2015-218675), Atmos_01.
4. Behaviour: range errors, NaN, shapes, scalar in -> float out.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path


import numpy as np
import pytest

from hsv_cosim.master.nesc import default_reference_dir
from hsv_cosim.fmus.physics.atmosphere import (
    H_MAX,
    H_MIN,
    R0_GEOPOTENTIAL,
    AtmosphereRangeError,
    AtmosphereState,
    geometric_altitude,
    geopotential_altitude,
    us1976,
)

# Relative tolerance against printed table values. The tables print T to 6 and p,
# rho, a to 5 significant figures (rho to 4 above 86 km); p is reportedly printed
# truncated rather than rounded. Half a unit (rounding) or one unit (truncation) in
# the 5th figure is <= 1e-4 relative for any mantissa in [1, 10), so 1e-4 is the
# resolution of the published numbers themselves: a correct model cannot be
# checked more tightly against them, and any formula or constant error larger than
# the print resolution fails.
TABLE_RTOL = 1e-4


def _rel(got, ref):
    return abs(got / ref - 1.0)


# ---------------------------------------------------------------------------
# 1. Published table values
# ---------------------------------------------------------------------------

# (a) Layer boundaries, geopotential H [m'] -> (T [K], p [Pa], rho [kg/m^3]).
# Source: docstring table of pleiszenburg/hapsira,
# src/hapsira/earth/atmosphere/coesa76.py ("the official paper values"; its
# pressure column is labelled mbar, i.e. the Pa values below / 100). The same table
# is in poliastro/poliastro src/poliastro/earth/atmosphere/coesa76.py, where the
# 32 km temperature carries a typo (288.650); hapsira has 228.650, which is Table 4's
# T_M,b. At 84 852 m' (86 km geometric) the printed T is the kinetic temperature
# 186.87 K.
BOUNDARIES = [
    # H [m'],  T,       p,        rho,       printed Z [km]
    (0.0,     288.150, 101325.0, 1.2250,    0.0),
    (11000.0, 216.650, 22632.0,  3.6392e-1, 11.019),
    (20000.0, 216.650, 5474.8,   8.8035e-2, 20.063),
    (32000.0, 228.650, 868.01,   1.3225e-2, 32.162),
    (47000.0, 270.650, 110.90,   1.4275e-3, 47.350),
    (51000.0, 270.650, 66.938,   8.6160e-4, 51.413),
    (71000.0, 214.650, 3.9564,   6.4211e-5, 71.802),
    (84852.0, 186.87,  0.37338,  6.958e-6,  86.0),
]

# Speed of sound at the boundaries. Table III is tabulated against geometric
# altitude, so it has no row exactly at a layer base; but C_s depends on the
# temperature only, so a Table III value printed at another altitude with the same
# temperature is the standard's value at the base:
#   288.15 K: 340.29 m/s (Table III, Z = 0; danielmatz/COESA.jl test/runtests.jl)
#   216.65 K: 295.07 m/s (Table III, Z = 15 km, inside the 11-20 km' isothermal
#             layer; COESA.jl test/runtests.jl)
#   270.65 K: 329.80 m/s (Table III, Z = 50 km, inside the 47-51 km' isothermal
#             layer; COESA.jl and poliastro tests/tests_earth/tests_atmosphere/
#             test_coesa76.py)
#   84 852 m': 274.10 m/s (Table III, Z = 86 km; COESA.jl test/runtests.jl)
# For the 32 and 71 km' bases (228.65 K, 214.65 K) no citable published value was
# found, so a is not checked there against a table (it is checked against ambiance
# in test 2, and T there against Table 4 above).
BOUNDARY_SOUND_SPEED = {0.0: 340.29, 11000.0: 295.07, 20000.0: 295.07,
                        47000.0: 329.80, 51000.0: 329.80, 84852.0: 274.10}


@pytest.mark.parametrize("h, t, p, rho, z_km", BOUNDARIES)
def test_layer_boundaries_against_published_values(h, t, p, rho, z_km):
    z = geometric_altitude(h)
    # The printed geometric altitude of each base is given to the metre; eq. 18
    # gives 11 019.07, 20 063.12, 32 161.90, 47 350.09, 51 412.48, 71 801.97 and
    # 85 999.95 m, so the printed 51.413 km is 0.52 m off the rounded value (a
    # last-digit slip in the print or its transcription). Hence 1 m, not 0.5 m.
    assert abs(z - z_km * 1000.0) <= 1.0
    s = us1976(z)
    assert _rel(s.T, t) <= TABLE_RTOL
    assert _rel(s.p, p) <= TABLE_RTOL
    assert _rel(s.rho, rho) <= TABLE_RTOL
    if h in BOUNDARY_SOUND_SPEED:
        assert _rel(s.a, BOUNDARY_SOUND_SPEED[h]) <= TABLE_RTOL


# (b) Table I (T, p, rho) and Table III (a) at geometric altitudes Z [m].
TABLE_I_ROWS = [
    # Z [m],  T,       p [Pa],    rho,       a [m/s]   source
    # danielmatz/COESA.jl, test/runtests.jl (values read from the standard's tables):
    (-5000.0, 320.676, 1.7776e5,  1.9311,    358.99),
    (0.0,     288.150, 101325.0,  1.2250,    340.29),
    (5000.0,  255.676, 5.4048e4,  7.3643e-1, 320.55),
    (15000.0, 216.650, 1.2111e4,  1.9476e-1, 295.07),
    (25000.0, 221.552, 2.5492e3,  4.0084e-2, 298.39),
    (40000.0, 250.350, 2.8714e2,  3.9957e-3, 317.19),
    (50000.0, 270.650, 7.9779e1,  1.0269e-3, 329.80),
    (60000.0, 247.021, 2.1958e1,  3.0968e-4, 315.07),
    (75000.0, 208.399, 2.3881,    3.9921e-5, 289.40),
    (86000.0, 186.87,  3.7338e-1, 6.958e-6,  274.10),
    # poliastro/poliastro, tests/tests_earth/tests_atmosphere/test_coesa76.py
    # ("solutions directly taken from COESA76 report"; p printed in mbar there;
    # a from its Table III block where given, else None):
    (500.0,   284.90,  9.5461e4,  1.1673,    338.37),
    (1000.0,  281.651, 8.9876e4,  1.1117,    None),
    (10000.0, 223.252, 2.6499e4,  4.1351e-1, 299.53),
    (77000.0, 204.493, 1.7286,    2.9448e-5, None),
    # Z = 80 km: no named-repository transcription found. These are the values that
    # three independent, unattributed test files returned by the code search agree
    # on (Table I: 198.639 K, 1.0524e-2 mb, 1.8458e-5 kg/m^3; Table III: 282.54 m/s).
    (80000.0, 198.639, 1.0524,    1.8458e-5, 282.54),
]

# Table III speed of sound only (poliastro test_coesa76.py, "Table-III").
TABLE_III_ROWS = [(24000.0, 297.72), (41000.0, 318.94), (67000.0, 302.57),
                  (85000.0, 275.52)]


@pytest.mark.parametrize("z, t, p, rho, a", TABLE_I_ROWS)
def test_table_i_rows(z, t, p, rho, a):
    s = us1976(z)
    assert _rel(s.T, t) <= TABLE_RTOL
    assert _rel(s.p, p) <= TABLE_RTOL
    assert _rel(s.rho, rho) <= TABLE_RTOL
    if a is not None:
        assert _rel(s.a, a) <= TABLE_RTOL


@pytest.mark.parametrize("z, a", TABLE_III_ROWS)
def test_table_iii_speed_of_sound(z, a):
    assert _rel(us1976(z).a, a) <= TABLE_RTOL


def test_85_km_table_i_prints_molecular_scale_temperature():
    """Between 80 and 86 km Table I prints T = T_M (188.893 K at 85 km; COESA.jl
    test/runtests.jl notes the tables ignore the M/M0 blending there and jump at
    86 km), while the standard's text (eq. 21 with Table 8) gives T = T_M M/M0,
    which is what the module implements. p, rho and a do not depend on M/M0 and
    match Table I/III at print resolution; T is lower than the printed value by
    1 - M/M0(85 km) = 3.06e-4, hence the T tolerance 3.1e-4."""
    s = us1976(85000.0)
    assert _rel(s.p, 4.4568e-1) <= TABLE_RTOL  # COESA.jl
    assert _rel(s.rho, 8.2196e-6) <= TABLE_RTOL  # COESA.jl
    assert _rel(s.a, 275.52) <= TABLE_RTOL  # COESA.jl and poliastro Table III
    assert s.T < 188.893
    assert _rel(s.T, 188.893) <= 3.1e-4


def test_speed_of_sound_uses_molecular_scale_temperature():
    """Eq. 50, C_s = (gamma R* T / M)^(1/2) = (gamma R* T_M / M0)^(1/2). At 86 km
    Table III prints 274.10 m/s; using the kinetic T (186.87 K) with M0 would give
    274.04 m/s, which the published value excludes."""
    s = us1976(86000.0)
    assert _rel(s.a, 274.10) <= TABLE_RTOL
    a_kinetic_with_m0 = math.sqrt(1.4 * 8314.32 * s.T / 28.9644)
    assert _rel(a_kinetic_with_m0, 274.10) > 2e-4


# Table 8 of the standard, M/M0 at Z = 80.0, 80.5, ..., 86.0 km (values of the brief,
# checked against an independent transcription found by the code search: the same
# 13 values 1.0 ... 0.999579 at 80 000 ... 86 000 m in 500 m steps; and 0.999579
# agrees with Appendix A's M7/M0 = 0.99957908 as quoted by another test suite).
TABLE_8 = [1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870,
           0.999829, 0.999786, 0.999741, 0.999694, 0.999641, 0.999579]


def test_molecular_weight_ratio_80_to_86_km():
    z = 80000.0 + 500.0 * np.arange(13)
    s = us1976(z)
    # T_M recovered from the speed of sound (eq. 50) independently of the ratio.
    tm = s.a**2 * 28.9644 / (1.4 * 8314.32)
    # 1e-12: only floating-point round-off separates T/T_M from the table entry.
    np.testing.assert_allclose(s.T / tm, TABLE_8, rtol=0, atol=1e-12)
    # Linear in Z between the nodes.
    mid = us1976(80250.0)
    tm_mid = mid.a**2 * 28.9644 / (1.4 * 8314.32)
    assert abs(mid.T / tm_mid - 0.5 * (1.0 + 0.999996)) <= 1e-12
    # Below 80 km the ratio is exactly 1.
    low = us1976(79999.0)
    assert low.T == pytest.approx(low.a**2 * 28.9644 / (1.4 * 8314.32), rel=1e-14)


def test_altitude_conversions():
    # COESA.jl test/runtests.jl: round(H(-5000)) = -5004, round(H(85500)) = 84365.
    assert round(geopotential_altitude(-5000.0)) == -5004
    assert round(geopotential_altitude(85500.0)) == 84365
    assert R0_GEOPOTENTIAL == 6356766.0
    z = np.linspace(H_MIN, H_MAX, 1001)
    # Round trip: only round-off (relative 1e-15 of r0-sized terms, ~1e-8 m).
    np.testing.assert_allclose(geometric_altitude(geopotential_altitude(z)), z,
                               rtol=0, atol=1e-8)


def test_layers_are_continuous_at_every_base():
    """Base pressures are chained once at import; approaching each base from below
    and above must give the same state (1e-9: the two sides differ by the
    1e-6 m' offset times the gradient, ~1e-10 relative, plus round-off)."""
    for h in (11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0):
        below = us1976(geometric_altitude(h - 1e-6))
        above = us1976(geometric_altitude(h + 1e-6))
        for x, y in zip(below, above):
            assert _rel(x, y) <= 1e-9


# ---------------------------------------------------------------------------
# 2. Against ambiance (ICAO 1993 = 1976 standard below 80 km geopotential)
# ---------------------------------------------------------------------------


def test_against_ambiance():
    ambiance = pytest.importorskip("ambiance")
    rng = np.random.default_rng(1976)
    z = np.concatenate([rng.uniform(-5000.0, 80000.0, 200), [-5000.0, 80000.0]])
    ref = ambiance.Atmosphere(z)
    s = us1976(z)
    # T: identical formula and the same r0 -> round-off only. Measured 3e-16.
    np.testing.assert_allclose(s.T, ref.temperature, rtol=1e-12)
    # a: ambiance uses ICAO's R = 287.05287 J/(kg K) (ICAO's M0 = 28.964420) where
    # the 1976 standard has R*/M0 = 8314.32/28.9644 = 287.05300; sqrt of that ratio
    # is 2.2e-7. Measured max 3.5e-7. Tolerance 1e-6, as asked.
    np.testing.assert_allclose(s.a, ref.speed_of_sound, rtol=1e-6)
    # p, rho: ambiance types in ICAO's base pressures rounded to 6 figures
    # (e.g. 3.95639 Pa at 71 km' against 3.956420 from the 1976 formulas, 7.6e-6;
    # 8.68014e2 against 868.0187 at 32 km', 5.4e-6) and uses the same R in the
    # exponent g0/(R L). Together up to ~1e-5. Measured max 9.1e-6 (p) and 8.4e-6
    # (rho), both just above 71 km'. Tolerance 1.5e-5. This is a difference in the
    # reference's rounded constants, not in the model: a 1e-6 tolerance cannot hold.
    np.testing.assert_allclose(s.p, ref.pressure, rtol=1.5e-5)
    np.testing.assert_allclose(s.rho, ref.density, rtol=1.5e-5)


# ---------------------------------------------------------------------------
# 3. Against the NASA NESC check-case data (Atmos_01, dropped sphere)
# ---------------------------------------------------------------------------

NESC = default_reference_dir() or Path("shared/reference/nesc/not-found")

FT = 0.3048
SLUG_FT3 = 515.378818
LBF_FT2 = 47.88025898


def _nesc(name):
    path = NESC / name
    if not path.is_file():
        pytest.skip(f"NESC check-case file {path} not available")
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    col = lambda key: np.array([float(r[key]) for r in rows])  # noqa: E731
    # altitudeMsl_ft is geodetic height above the WGS-84 ellipsoid; treated as the
    # standard's geometric altitude.
    return (col("altitudeMsl_ft") * FT, col("ambientTemperature_dgR") * (5.0 / 9.0),
            col("ambientPressure_lbf_ft2") * LBF_FT2,
            col("airDensity_slug_ft3") * SLUG_FT3, col("speedOfSound_ft_s") * FT)


def _max_rel(got, ref):
    return float(np.max(np.abs(got / ref - 1.0)))


def test_nesc_atmos_01_sim_01_all_rows():
    """All 301 rows (30 000 ft down to 15 600 ft).

    sim_01 evidently evaluates the atmosphere by linear interpolation in a table:
    its temperature (linear in H inside a layer, so interpolated almost exactly)
    agrees to 3.0e-6, while its pressure and density, convex functions of
    altitude, are almost everywhere *above* the exact values (the chord of a
    convex function lies above it), by up to 2.1e-3 and 1.3e-3, with the error
    returning to ~0 near breakpoints (e.g. 1.6e-4 at 29 600 ft). That is the
    chordal error of ~0.5-1 km steps at a ~6.7 km scale height, so the tolerances
    are set just above it: T 1e-5, a 5e-5 (measured 2.7e-5, a interpolated the
    same way), p 3e-3, rho 2e-3. The exact-formula tool sim_05 is checked tightly
    below, which shows the 1e-3 differences belong to sim_01, not to this model.
    """
    z, t, p, rho, a = _nesc("Atmos_01_sim_01.csv")
    assert z.size == 301
    s = us1976(z)
    assert _max_rel(s.T, t) <= 1e-5
    assert _max_rel(s.a, a) <= 5e-5
    assert _max_rel(s.p, p) <= 3e-3
    assert _max_rel(s.rho, rho) <= 2e-3
    # The sign pattern that identifies interpolation: ours below sim_01's almost
    # everywhere (allowing round-off-level excursions of the printed data).
    assert np.all(s.p / p - 1.0 <= 2e-5)


def test_nesc_atmos_01_sim_05_all_rows():
    """sim_05 (3001 rows) computes the standard's formulas. Measured max relative
    differences: T 7e-14, p 1.2e-6, rho 2.5e-6, a 1.1e-6 -- a few 1e-6, the level
    of the English-unit constants and printed digits. Tolerance 5e-6."""
    z, t, p, rho, a = _nesc("Atmos_01_sim_05.csv")
    s = us1976(z)
    assert _max_rel(s.T, t) <= 5e-6
    assert _max_rel(s.p, p) <= 5e-6
    assert _max_rel(s.rho, rho) <= 5e-6
    assert _max_rel(s.a, a) <= 5e-6


# ---------------------------------------------------------------------------
# 4. Range checks, NaN, shapes, scalar in -> float out
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("bad", [91234.5, 86000.001, -5000.5, -1e9, 1e12])
def test_out_of_range_raises_with_value_and_limits(bad):
    with pytest.raises(AtmosphereRangeError) as info:
        us1976(bad)
    msg = str(info.value)
    assert f"{bad!r} m" in msg
    assert "[-5000, 86000] m" in msg
    assert "1976 U.S. Standard Atmosphere" in msg


def test_message_example():
    with pytest.raises(AtmosphereRangeError, match=r"^geometric altitude 91234\.5 m is "
                       r"outside the 1976 U\.S\. Standard Atmosphere range "
                       r"\[-5000, 86000\] m$"):
        us1976(91234.5)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_raises(bad):
    with pytest.raises(AtmosphereRangeError) as info:
        us1976(bad)
    assert repr(bad) in str(info.value)
    assert "[-5000, 86000] m" in str(info.value)


def test_range_error_is_value_error_and_arrays_are_checked_elementwise():
    assert issubclass(AtmosphereRangeError, ValueError)
    with pytest.raises(AtmosphereRangeError, match="nan m"):
        us1976(np.array([0.0, 1000.0, np.nan]))
    with pytest.raises(AtmosphereRangeError, match=r"86000\.5 m"):
        us1976([[0.0, 86000.5], [1.0, 2.0]])


def test_limits_are_inclusive():
    assert (H_MIN, H_MAX) == (-5000.0, 86000.0)
    lo, hi = us1976(H_MIN), us1976(H_MAX)
    assert lo.T > hi.T and lo.p > hi.p


def test_scalar_in_gives_python_floats():
    for z in (0, 1000.0, np.float64(2500.0), np.array(3000.0), np.int32(10)):
        s = us1976(z)
        assert isinstance(s, AtmosphereState)
        assert all(type(v) is float for v in s)
    assert type(geopotential_altitude(1000.0)) is float
    assert type(geometric_altitude(1000.0)) is float


def test_arrays_keep_shape_and_match_pointwise():
    z = np.linspace(-5000.0, 86000.0, 24).reshape(2, 3, 4)
    s = us1976(z)
    for v in s:
        assert isinstance(v, np.ndarray) and v.shape == (2, 3, 4)
    # The vectorised result equals the scalar evaluations exactly.
    for idx in [(0, 0, 0), (1, 2, 3), (0, 1, 2), (1, 0, 1)]:
        point = us1976(float(z[idx]))
        assert tuple(v[idx] for v in s) == tuple(point)
    assert us1976([0.0, 1000.0]).T.shape == (2,)
    assert us1976(np.empty(0)).p.shape == (0,)
    assert geopotential_altitude(z).shape == (2, 3, 4)


def test_float_path_equals_the_array_path_to_the_bit():
    """A Python float takes the scalar path (the 6-DOF's one altitude per step); it gives the
    array path's values on 90,001 altitudes over the whole range (every metre-ish), at every
    layer base (where the layer index changes) and on the 80-86 km molecular-weight grid
    (where the interpolation's segment changes): within 2 ulp (numpy's own SIMD exp and power
    on AVX-512 CPUs are within 1 ulp of the C library's; elsewhere, as on the machine this was
    written on, the two are the same bits, and 0 ulp was measured)."""
    from hsv_cosim.fmus.physics import atmosphere as atm
    bases = atm._H_BASE * atm.R0_GEOPOTENTIAL / (atm.R0_GEOPOTENTIAL - atm._H_BASE)  # Z of each H_b
    z = np.concatenate([np.linspace(H_MIN, H_MAX, 90_001), bases, np.nextafter(bases, 0.0),
                        atm._Z_MRATIO])
    z = z[(z >= H_MIN) & (z <= H_MAX)]
    table = us1976(z)
    scalar = np.array([tuple(us1976(zk)) for zk in z.tolist()]).T
    for got, want in zip(scalar, table):
        np.testing.assert_array_max_ulp(got, np.asarray(want), maxulp=2)

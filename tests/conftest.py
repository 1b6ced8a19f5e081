"""Shared test helpers: random inputs for emitted functions, finite differences, a fixed
quadrature rule over the rotor disc, the one regeneration of generated/ per test run."""

import functools
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]

# Ranges for random inputs, by book symbol (default: uniform in [-1, 1]).
RANGES = {
    "Theta": (-1.2, 1.2),
    "M_a": (500.0, 8000.0),
    "I_xx": (1000.0, 10000.0),
    "I_yy": (3000.0, 30000.0),
    "I_zz": (3000.0, 30000.0),
    "I_xz": (-800.0, 800.0),
    "g": (9.7, 9.9),
    "R": (3.0, 8.0),
    "e": (0.0, 0.4),
    "r_b": (0.0, 7.0),
    "h_R": (0.5, 2.5),
    "x_cg": (-0.3, 0.3),
    "gamma_s": (0.0, 0.1),
    "Omega": (20.0, 45.0),
    "u": (-80.0, 80.0),
    "v": (-20.0, 20.0),
    "w": (-20.0, 20.0),
    "X": (-5000.0, 5000.0),
    "Y": (-5000.0, 5000.0),
    "Z": (-50000.0, 0.0),
    "L": (-5000.0, 5000.0),
    "M": (-5000.0, 5000.0),
    "N": (-5000.0, 5000.0),
    "u_h": (-80.0, 80.0),
    "v_h": (-80.0, 80.0),
    # turbulence forms (derivation.turbulence): positive intensities, scales, speeds, heights
    "sigma_g": (0.1, 5.0),
    "L_g": (10.0, 800.0),
    "V_g": (1.0, 80.0),
    "omega_g": (0.0, 50.0),
    "h_g": (3.0, 300.0),
    "W_20": (0.0, 25.0),
    # tip loss (derivation.aerofoil): a station on the blade, a blade count, an inflow angle
    "r_e": (0.2, 0.999),
    "phi_e": (-0.5, 0.5),
    "N_b": (2.0, 6.0),
}
CHOICES = {"s_Omega": (-1.0, 1.0)}


def sample(symbol: str, rng: np.random.Generator) -> float:
    if symbol in CHOICES:
        return float(rng.choice(CHOICES[symbol]))
    lo, hi = RANGES.get(symbol, (-1.0, 1.0))
    return float(rng.uniform(lo, hi))


@pytest.fixture
def rng():
    return np.random.default_rng(20261214)


def central_difference(f, t, h, order=1):
    """Fourth-order central difference of f (array-valued) at t: first or second derivative."""
    fm2, fm1, fp1, fp2 = (np.asarray(f(t + k * h)) for k in (-2, -1, 1, 2))
    if order == 1:
        return (fm2 - 8 * fm1 + 8 * fp1 - fp2) / (12 * h)
    f0 = np.asarray(f(t))
    return (-fm2 + 16 * fm1 - 30 * f0 + 16 * fp1 - fp2) / (12 * h * h)


def airframe_off() -> dict:
    """Parameters (by word name) that remove the fuselage's and the tail surfaces' aerodynamics:
    the polynomial coefficients, the cross-flow drags and the surface areas set to zero."""
    from heliflight.layout import PARAMETER

    loads = ("fuselage_x", "fuselage_y", "fuselage_z", "fuselage_pitching", "fuselage_yawing")
    extra = ("fuselage_vertical_drag", "fuselage_side_drag", "tailplane_area", "fin_area")
    return {n: 0.0 for n in PARAMETER.names if n.startswith(loads) or n in extra}


def polynomial_degrees(expr, r, cos_psi, sin_psi) -> tuple[int, int]:
    """(degree in r, total degree in cos psi and sin psi) of a blade integrand; raises sympy's
    PolynomialError if it is not a polynomial in them (then no fixed rule is exact)."""
    import sympy as sp

    poly = sp.Poly(sp.expand(expr), r, cos_psi, sin_psi)
    return poly.degree(r), max(j + k for _, j, k in poly.monoms())


def disc_mean(f, r_degree: int, trig_degree: int, **kwargs):
    """Integral over 0 <= r_bar <= 1 and mean over the azimuth of f(r_bar, cos psi, sin psi)
    (f vectorised, or called point by point), exact for a polynomial of degree r_degree in r_bar
    and trig_degree in (cos psi, sin psi): Gauss-Legendre in r_bar with n nodes (exact to degree
    2n - 1) and the periodic trapezoid rule with N equispaced azimuths (exact for trigonometric
    polynomials of degree < N). Independent of the derivation's closed-form azimuth means."""
    n = r_degree // 2 + 1
    nodes, weights = np.polynomial.legendre.leggauss(n)
    r, w = (nodes + 1) / 2, weights / 2
    psi = 2 * np.pi * np.arange(trig_degree + 1) / (trig_degree + 1)
    rr, pp = np.meshgrid(r, psi, indexing="ij")
    values = np.vectorize(lambda a, b: f(a, np.cos(b), np.sin(b), **kwargs))(rr, pp)
    return float(w @ values.mean(axis=1))


@functools.cache
def derived_functions() -> dict:
    """{derivation module name: its functions()}, derived once per test run (the aircraft's take
    most of half a minute)."""
    from derivation.generate import _modules

    return {name: tuple(module.functions()) for name, module in _modules().items()}


@pytest.fixture(scope="session")
def regenerated(tmp_path_factory):
    """generated/ written afresh by ``python -m derivation.generate`` in a subprocess under a fixed
    hash seed (1; `make generate` runs under a random one): the one regeneration of a test run,
    shared by every test that needs it (tests/test_generated_sync.py). Takes most of a minute."""
    out = tmp_path_factory.mktemp("regenerated")
    env = dict(os.environ, PYTHONHASHSEED="1")
    result = subprocess.run(
        [sys.executable, "-m", "derivation.generate", "--out", str(out)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert result.returncode == 0, result.stderr
    return out

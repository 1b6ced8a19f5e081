"""Shared test helpers: random inputs for emitted functions, finite differences, a fixed
quadrature rule over the rotor disc, the one regeneration of generated/ per test run."""

import functools
import os
import subprocess
import sys
import time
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
    "r_cut": (0.5, 2.0),  # root cut-out: outboard of e, inboard of R
    "rho": (
        0.3,
        1.5,
    ),  # air density: positive (the blade sections' speed of sound is a power of it)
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
CHOICES = {"s_Omega": (-1.0, 1.0), "s_F": (0.0, 1.0)}  # s_F: tip loss off or on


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
    if poly.is_zero:  # an integrand that vanishes (e.g. the hinge shear's moment at e = 0)
        return 0, 0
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
def derived_module(name: str) -> dict:
    """{function name: function} of one derivation module's functions(), derived once per test
    run: under `make test` read from the run's one regeneration (HELIFLIGHT_REGENERATION, which
    pickled every module it derived: tests/generate_saving.py), waiting for it; otherwise
    derived here (the aircraft's take about a minute)."""
    saved = _saved_functions(name)
    if saved is None:
        import importlib

        saved = importlib.import_module("derivation." + name).functions()
    return {function.name: function for function in saved}


def _saved_functions(name: str):
    """The regeneration's pickled functions() of one module, or None without a regeneration."""
    given = os.environ.get("HELIFLIGHT_REGENERATION")
    if not given:
        return None
    path = _wait_for(Path(given)).parent / "functions" / f"{name}.pickle"
    if not path.exists():
        return None
    import pickle

    return pickle.loads(path.read_bytes())


def derived_functions() -> dict:
    """{derivation module name: its functions()} of every emitted module."""
    from derivation.generate import MODULES

    return {name: tuple(derived_module(name).values()) for name in MODULES}


def emitted_functions() -> list[tuple[str, str]]:
    """(module, function) of every emitted function, read from generated/ without deriving
    (tests/test_generated_sync.py checks that the derivation has the same)."""
    import importlib

    from derivation.generate import MODULES

    return [
        (name, function)
        for name in MODULES
        for function in importlib.import_module("heliflight.generated." + name).OPERATION_COUNTS
    ]


# Tests that derive (sympy) share one pytest-xdist worker (--dist loadgroup), so that a test run
# derives each module once in the suite rather than once per worker.
DERIVES = pytest.mark.xdist_group("derivation")


def _regenerate(base: Path) -> None:
    """generated/ into base/generated from an empty cache base/cache, under hash seed 1, by
    derivation.generate's main (through tests/generate_saving.py, which also pickles each
    module's derived functions into base/functions); the exit status and stderr in base/rc and
    base/log (written last: its presence says done)."""
    env = dict(os.environ, PYTHONHASHSEED="1")
    command = [sys.executable, "-m", "tests.generate_saving", str(base / "functions")]
    command += ["--out", str(base / "generated"), "--cache", str(base / "cache")]
    result = subprocess.run(
        command, cwd=ROOT, env=env, capture_output=True, text=True, timeout=1800
    )
    (base / "log").write_text(result.stdout + result.stderr)
    (base / "rc").write_text(str(result.returncode))


def _wait_for(base: Path, timeout=1800.0) -> Path:
    deadline = time.monotonic() + timeout
    while not (base / "rc").exists():
        assert time.monotonic() < deadline, f"no regeneration in {base} after {timeout:g} s"
        time.sleep(0.5)
    log = (base / "log").read_text()
    assert (base / "rc").read_text() == "0", f"python -m derivation.generate failed:\n{log}"
    return base / "generated"


@pytest.fixture(scope="session")
def regenerated(tmp_path_factory):
    """generated/ written afresh by ``python -m derivation.generate`` in a subprocess under a fixed
    hash seed (1; `make generate` runs under a random one) from an empty cache of emitted text
    (left beside it in ``regenerated.parent / "cache"``: the tests of the cache read it back): the
    one regeneration of a test run, shared by every test that needs it
    (tests/test_generated_sync.py). Takes a few minutes.

    `make test` starts it beside the suite (tests/regenerate.py; HELIFLIGHT_REGENERATION names its
    folder); otherwise the first pytest-xdist worker to need it runs it and the others wait."""
    given = os.environ.get("HELIFLIGHT_REGENERATION")
    if given:
        return _wait_for(Path(given))
    worker = os.environ.get("PYTEST_XDIST_WORKER")
    root = tmp_path_factory.getbasetemp()
    base = (root.parent if worker else root) / "regeneration"
    try:
        base.mkdir()  # atomic: one process regenerates
    except FileExistsError:
        return _wait_for(base)
    _regenerate(base)
    return _wait_for(base)


@pytest.fixture(scope="session", autouse=True)
def _compiled_once(tmp_path_factory):
    """With the JIT on, numba compiles untraced and, under pytest-xdist, each function by one
    worker at a time, the locks in the workers' shared temporary folder (tests/compile_once.py)."""
    if os.environ.get("NUMBA_DISABLE_JIT") != "1":
        from tests import compile_once

        worker = os.environ.get("PYTEST_XDIST_WORKER")
        compile_once.install(tmp_path_factory.getbasetemp().parent if worker else None)
    yield


def _derives(item) -> bool:
    return any(mark.args == ("derivation",) for mark in item.iter_markers("xdist_group"))


def pytest_collection_modifyitems(items):
    """The tests of the regeneration run last (it runs beside the suite under `make test`), in one
    pytest-xdist group so that at most one worker waits for it. In a single process (the nojit
    pass) the tests that derive (DERIVES: under `make test` they read the regeneration's
    derivation, waiting for it) run just before them, so that the process does not wait early;
    under pytest-xdist their group keeps its place (its worker waits while the other works)."""
    serial = not os.environ.get("PYTEST_XDIST_WORKER")
    for item in items:
        if "regenerated" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.xdist_group("regeneration"))

    def order(item):
        if "regenerated" in getattr(item, "fixturenames", ()):
            return 2
        return 1 if serial and _derives(item) else 0

    items.sort(key=order)

"""derivation.rotor's small-quantity algebra against sympy's own: the truncated series
arithmetic of truncate() against the Taylor polynomial by sympy.series, and the disc and blade
integrals (_monomials) against sympy.integrate over the disc."""

import pytest
import sympy as sp

from derivation import rotor as ro

x, y = sp.symbols("x y", real=True)
eps, r, c, s = ro.eps, ro.r_bar, ro.cos_psi, ro.sin_psi


def _taylor(expr, order):
    return sp.expand(sp.series(expr, eps, 0, order + 1).removeO())


def test_truncate_is_the_taylor_polynomial():
    """Sums, products, integer powers and a node that is none of them (sin, 1/(1 + eps x))."""
    expr = (1 + eps * x) ** 3 * (x - eps * y) + eps**2 * sp.sin(eps * x) * y
    expr += (eps * y + x * y) * (2 - eps) ** 2 / (1 + eps * x) + ro.s_Omega**3 * eps * x
    for order in (0, 1, 2, 3):
        expected = ro.reduce_sign(_taylor(expr, order))
        assert sp.expand(ro.truncate(expr, order) - expected) == 0


def _disc_mean(expr, lower):
    """(1 / 2 pi) integral over psi of the integral over r_bar from lower to 1."""
    psi = sp.Symbol("psi", real=True)
    on_disc = expr.subs({c: sp.cos(psi), s: sp.sin(psi)})
    radial = sp.integrate(on_disc, (r, lower, 1))
    return sp.integrate(radial, (psi, 0, 2 * sp.pi)) / (2 * sp.pi)


def test_disc_and_blade_integrals_equal_sympy_integrate():
    poly = 3 * x * r**2 * c**2 + y * r * s**2 * c**2 - r**3 * c * s + x * y + 5 * r * c**4
    assert sp.simplify(ro.disc_integral(poly) - _disc_mean(poly, 0)) == 0
    e = ro.e_bar
    # over the blade from the hinge: r_bar on [0, 1 - e_bar] is the disc's [e_bar, 1] shifted
    shifted = _disc_mean(poly.subs(r, r - e), e)
    assert sp.simplify(ro.blade_integral(poly) - shifted) == 0


def test_a_non_polynomial_integrand_is_refused():
    with pytest.raises(ValueError, match="not a polynomial"):
        ro.disc_integral(sp.sqrt(r) * c)
    with pytest.raises(ValueError, match="not a polynomial"):
        ro.disc_integral(x * c / (1 + r))

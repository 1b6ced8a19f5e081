"""Mode names from eigenvector content (heliflight.modes), for the three aircraft at several
speeds: each name's eigenvector is checked against the content it claims, recomputed here from
the 8-state A."""

import numpy as np
import pytest

from heliflight import load_aircraft
from heliflight.linearize import RIGID_BODY, linearize
from heliflight.modes import format_eigenvalue
from heliflight.trim import trim_sweep

SPEEDS = (0, 40, 80, 120, 140)
HOVER = {
    "roll subsidence", "pitch subsidence", "heave subsidence", "yaw subsidence",
    "longitudinal hover oscillation", "lateral hover oscillation",
}  # fmt: skip
LONGITUDINAL = RIGID_BODY[:4]


def _content(a, eigenvalue):
    values, vectors = np.linalg.eig(a)
    vector = vectors[:, int(np.argmin(np.abs(values - eigenvalue)))]
    weights = np.abs(vector) / np.array([10.0 if "velocity" in n else 1.0 for n in RIGID_BODY])
    return dict(zip(RIGID_BODY, weights / weights.sum(), strict=True))


def _longitudinal(content):
    return sum(content[n] for n in LONGITUDINAL)


@pytest.fixture(scope="module", params=["bo105", "lynx", "puma"])
def linearizations(request):
    aircraft = load_aircraft(request.param)
    return request.param, [linearize(aircraft, t) for t in trim_sweep(aircraft, SPEEDS)]


def test_every_mode_has_one_name_and_all_eight_roots_are_named(linearizations):
    _, models = linearizations
    for model in models:
        names = [m.name for m in model.modes]
        assert len(set(names)) == len(names) and "mode" not in names
        assert sum(2 if abs(m.eigenvalue.imag) > 1e-9 else 1 for m in model.modes) == 8


def test_forward_flight_has_the_phugoid_dutch_roll_and_spiral(linearizations):
    name, models = linearizations
    for speed, model in zip(SPEEDS[1:], models[1:], strict=True):
        found = {m.name: m for m in model.modes}
        assert {"phugoid", "Dutch roll", "spiral"} <= set(found), (name, speed, set(found))
        phugoid, dutch = found["phugoid"], found["Dutch roll"]
        assert abs(phugoid.eigenvalue.imag) > 0 and abs(dutch.eigenvalue.imag) > 0
        assert _longitudinal(_content(model.A, phugoid.eigenvalue)) > 0.5
        dutch_content = _content(model.A, dutch.eigenvalue)
        assert _longitudinal(dutch_content) < 0.5
        if "roll subsidence" in found:  # the fastest real lateral root, roll-rate rich
            roll = _content(model.A, found["roll subsidence"].eigenvalue)
            spiral = _content(model.A, found["spiral"].eigenvalue)
            assert roll["roll_rate"] > spiral["roll_rate"]
            assert abs(found["roll subsidence"].eigenvalue) > abs(found["spiral"].eigenvalue)
        for label in ("pitch subsidence", "heave subsidence"):
            if label in found:  # longitudinal real roots of the short-period pair
                assert _longitudinal(_content(model.A, found[label].eigenvalue)) > 0.25


def test_hover_has_padfields_hover_modes(linearizations):
    """The hingeless Bo105 and Lynx: Padfield's six hover modes; the Puma (a weakly damped,
    near-articulated rotor): its roll and pitch subsidences coupled into one oscillation."""
    name, models = linearizations
    found = {m.name: m for m in models[0].modes}
    if name == "puma":
        coupled = HOVER - {"roll subsidence", "pitch subsidence"} | {"roll-pitch oscillation"}
        assert set(found) == coupled
        content = _content(models[0].A, found["roll-pitch oscillation"].eigenvalue)
        rates = content["roll_rate"] + content["pitch_rate"]
        assert rates > content["vertical_velocity"] + content["yaw_rate"]
        return
    if "heave-yaw oscillation" in found:  # the two subsidences coalesced (Bo105, and Helisim's)
        pair = _content(models[0].A, found["heave-yaw oscillation"].eigenvalue)
        assert pair["vertical_velocity"] + pair["yaw_rate"] > 0.5
        assert set(found) == HOVER - {"heave subsidence", "yaw subsidence"} | {
            "heave-yaw oscillation"
        }
        assert abs(found["roll subsidence"].eigenvalue) > abs(found["pitch subsidence"].eigenvalue)
        return
    assert set(found) == HOVER
    heave = _content(models[0].A, found["heave subsidence"].eigenvalue)
    yaw = _content(models[0].A, found["yaw subsidence"].eigenvalue)
    assert heave["vertical_velocity"] > yaw["vertical_velocity"]
    assert yaw["yaw_rate"] > heave["yaw_rate"]
    assert abs(found["roll subsidence"].eigenvalue) > abs(found["pitch subsidence"].eigenvalue)


@pytest.mark.parametrize("model", ["fixed_speed", "quasi_steady_flap", "static_inflow", "lag"])
def test_every_variant_trims_and_linearises_near_the_full_model(model):
    """Each variant's 8-state model at its own trim (central differences) against the full
    reduction's (exact Jacobian): the same where the variant changes only what the elimination
    removes anyway (static inflow: the inflow's dynamics; fixed speed: the isochronous
    governor's steady state is Omega_0), close with the lag (its steady lag and inertial
    torques), finite for the quasi-steady flap (no hub acceleration)."""
    from heliflight.trim import trim

    bo105 = load_aircraft("bo105")
    full = linearize(bo105, trim(bo105, 80.0), reduction="full")
    own = trim(bo105, 80.0, model=model)
    assert own.model == model and own.model_state is not None
    variant = linearize(bo105, own, reduction=model)
    assert variant.A.shape == (8, 8) and np.all(np.isfinite(variant.A))
    scale = np.abs(full.A).max(), np.abs(full.B).max()
    if model in ("static_inflow", "fixed_speed"):
        assert np.max(np.abs(variant.A - full.A)) < 1e-8 * scale[0]
        assert np.max(np.abs(variant.B - full.B)) < 1e-8 * scale[1]
    if model == "lag":
        assert np.max(np.abs(variant.A - full.A)) < 0.02 * scale[0]
        assert np.max(np.abs(variant.B - full.B)) < 0.05 * scale[1]


@pytest.mark.parametrize(
    ("value", "options", "text"),
    [
        (-0.4 + 1.596j, {}, "-0.400+1.596j"),
        (-0.4 - 1.596j, {"digits": 2}, "-0.40-1.60j"),
        (-13.947, {"digits": 4, "width": 9}, " -13.9470   +0.0000j"),
        (0.01 - 0.355j, {"spaced": True}, "0.010 - 0.355j"),
        (-3.937 + 1e-12j, {"spaced": True}, "-3.937"),
    ],
)
def test_one_eigenvalue_form(value, options, text):
    """The listings' eigenvalue text (command line, demo, validation), written out by hand."""
    assert format_eigenvalue(value, **options) == text

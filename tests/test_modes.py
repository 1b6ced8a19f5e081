"""Mode names from eigenvector content (heliflight.modes), for the three aircraft at several
speeds: each name's eigenvector is checked against the content it claims, recomputed here from
the 8-state A."""

import numpy as np
import pytest

from heliflight import load_aircraft
from heliflight.linearize import RIGID_BODY, linearize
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


def test_hingeless_rotors_in_hover_have_padfields_six_hover_modes(linearizations):
    name, models = linearizations
    if name == "puma":
        pytest.skip("the Puma's weakly damped roll couples into its hover oscillations")
    found = {m.name: m for m in models[0].modes}
    assert set(found) == HOVER
    heave = _content(models[0].A, found["heave subsidence"].eigenvalue)
    yaw = _content(models[0].A, found["yaw subsidence"].eigenvalue)
    assert heave["vertical_velocity"] > yaw["vertical_velocity"]
    assert yaw["yaw_rate"] > heave["yaw_rate"]
    assert abs(found["roll subsidence"].eigenvalue) > abs(found["pitch subsidence"].eigenvalue)

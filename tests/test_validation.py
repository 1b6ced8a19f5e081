"""The Bo105 against Padfield's Helisim tables (issue 11's measure, heliflight.validation), and
docs/validation.md kept in step with the code."""

from pathlib import Path

import numpy as np
import pytest

from heliflight.validation import (
    ATTITUDE_TOLERANCE,
    EXPLANATIONS,
    KEY_ELEMENTS,
    agreement,
    bo105_models,
    implied_attitudes,
    load_helisim,
)

SHARED = Path(__file__).resolve().parents[2] / "shared" / "reference" / "helisim_bo105_AB.csv"
# The level reached (docs/validation.md): a regression floor. The issue's target is below.
ELEMENTS_REACHED, EIGENVALUES_REACHED = 0.84, 0.65


@pytest.fixture(scope="module")
def padfield():
    return agreement(bo105_models("padfield"), load_helisim())


def test_the_shipped_tables_are_the_shared_reference():
    if not SHARED.exists():
        pytest.skip("no ../shared/reference beside the checkout")
    shipped = Path(__file__).resolve().parents[1] / "heliflight/reference/helisim_bo105_AB.csv"
    assert shipped.read_bytes() == SHARED.read_bytes()


def test_the_attitudes_implied_by_a_table_are_its_gravity_terms():
    """A matrix built from known attitudes gives them back (independent of the tables)."""
    pitch, roll, g = np.radians(3.0), np.radians(-2.0), 9.80665
    a = np.zeros((8, 8))
    a[0, 3] = -g * np.cos(pitch)
    a[1, 3] = -g * np.sin(pitch) * np.cos(roll)
    a[1, 6] = -g * np.cos(pitch) * np.sin(roll)
    a[4, 6] = g * np.cos(pitch) * np.cos(roll)
    assert implied_attitudes(a) == pytest.approx((pitch, roll), abs=1e-12)


def test_the_bo105_trims_at_helisims_attitudes(padfield):
    assert padfield.worst_attitude_error <= ATTITUDE_TOLERANCE, padfield.attitudes


def test_the_bo105_keeps_the_agreement_reached(padfield):
    assert padfield.element_share >= ELEMENTS_REACHED, padfield.outside()
    assert padfield.eigenvalue_share >= EIGENVALUES_REACHED


@pytest.mark.xfail(strict=True, reason="issue 11's target, not reached (docs/validation.md)")
def test_the_bo105_reaches_the_issue_target(padfield):
    assert padfield.element_share >= 0.9 and padfield.eigenvalue_share == 1.0


def test_every_element_outside_ten_percent_is_explained(padfield):
    assert set(padfield.outside()) <= set(EXPLANATIONS)
    assert set(EXPLANATIONS) <= set(KEY_ELEMENTS)


def test_the_padfield_reduction_agrees_better_than_the_full_one(padfield):
    full = agreement(bo105_models("full"), load_helisim())
    assert padfield.element_share > full.element_share


@pytest.mark.slow
def test_docs_validation_md_is_what_the_code_writes(tmp_path):
    from heliflight.validation import main

    assert main(["--out", str(tmp_path)]) == 0
    docs = Path(__file__).resolve().parents[1] / "docs" / "validation.md"
    assert (tmp_path / "validation.md").read_text() == docs.read_text(), (
        "docs/validation.md is out of date: run python -m heliflight.validation"
    )

"""Shared fixtures and case generators of the test suite."""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import List

import numpy as np
import pytest
from hypothesis import settings

# CI runs the property tests on hypothesis's fixed (derandomised) examples, so that a submission
# is judged on the same cases every time; locally they explore new random cases on every run.
settings.register_profile("ci", derandomize=True)
if os.environ.get("CI"):
    settings.load_profile("ci")

sys.path.insert(0, os.path.dirname(__file__))

from reference_model import Case  # noqa: E402

REPO_ROOT = Path(__file__).resolve().parents[2]
SHARED = REPO_ROOT.parent / "shared"


def random_cases(n: int, seed: int) -> List[Case]:
    """Random valid cases over a wide range of cars, roads, speeds and dampings; every fourth
    case has c1 = 0 or c2 = 0 (one of the two coefficients off)."""
    rng = np.random.default_rng(seed)
    cases = []
    for i in range(n):
        c1, c2 = rng.uniform(0.0, 5000.0, size=2)
        if i % 4 == 1:
            c1 = 0.0
        elif i % 4 == 3:
            c2 = 0.0
        cases.append(
            Case(
                ms=float(rng.uniform(200.0, 700.0)),
                mu=float(rng.uniform(25.0, 90.0)),
                k=float(rng.uniform(1.0e4, 1.0e5)),
                kt=float(rng.uniform(1.0e5, 4.0e5)),
                a=float(rng.uniform(0.05, 1.0)),
                sigma=float(rng.uniform(1.0e-3, 3.0e-2)),
                speed=float(rng.uniform(1.0, 40.0)),
                c1=float(c1),
                c2=float(c2),
            )
        )
    return cases


@pytest.fixture
def car():  # type: ignore[no-untyped-def]
    import semiactive as sa

    return sa.QuarterCar()

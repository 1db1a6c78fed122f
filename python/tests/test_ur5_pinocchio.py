"""The UR5 example: ask/tell with pinocchio as the forward model against babble from the URDF."""

import os
import sys

import numpy as np
import pytest

from conftest import required

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "examples"))


def test_pinocchio_and_babble_learn_the_same_ur5():
    try:
        import pinocchio  # noqa: F401
    except ImportError:
        required("pinocchio (pip install pin example-robot-data)")
    import ur5_pinocchio

    r = ur5_pinocchio.learn(epochs=500)
    assert r["targets"] == 125
    # The two forward kinematics round differently, and that is all that differs.
    assert r["fk_difference_m"] < 1e-12
    assert r["posture_difference_rad"] < 1e-9
    np.testing.assert_allclose(r["asked_error_m"], r["direct_error_m"], rtol=0, atol=1e-9)
    # And it learned: far closer to the targets than the home posture is.
    assert r["asked_error_m"].mean() < 0.5 * r["home_error_m"].mean()

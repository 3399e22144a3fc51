"""The calibration rig confirms the UR10 scenarios' truth: pressing the probe
with known forces and speeds recovers k = E A / H and b = tau k (sap), also
with the stiffness set as ur10.environment_stiffness sets it."""

import pytest

from diagrams.calibration import calibrate


@pytest.mark.parametrize("name, forces, speeds, stiffness", [
    ("aluminium_plate", [10.0, 50.0], [0.01, 0.05], None),
    ("balloon", [2.0, 10.0], [0.01, 0.05], None),
    ("aluminium_plate", [10.0, 50.0], [0.01, 0.05], 1.5e4),
    ("balloon", [2.0, 10.0], [0.01, 0.05], 500.0),
])
def test_pressing_recovers_the_force_law(name, forces, speeds, stiffness):
    r = calibrate(name, forces, speeds, stiffness=stiffness)
    if stiffness is not None:
        assert r["truth"]["k"] == pytest.approx(stiffness, rel=1e-9)
    assert r["k"] == pytest.approx(r["truth"]["k"], rel=0.01)
    assert r["b"] == pytest.approx(r["truth"]["b"], rel=0.05)

"""The calibration rig confirms the UR10 scenarios' truth: pressing the probe
with known forces and speeds recovers k = E A / H and b = tau k (sap)."""

import pytest

from diagrams.calibration import calibrate


@pytest.mark.parametrize("name, forces, speeds", [
    ("aluminium_plate", [10.0, 50.0], [0.01, 0.05]),
    ("balloon", [2.0, 10.0], [0.01, 0.05]),
])
def test_pressing_recovers_the_force_law(name, forces, speeds):
    r = calibrate(name, forces, speeds)
    assert r["k"] == pytest.approx(r["truth"]["k"], rel=0.02)
    assert r["b"] == pytest.approx(r["truth"]["b"], rel=0.05)

"""The calibration rig confirms the UR10 scenarios' truth: pressing the probe
with known forces and speeds recovers the force law F(x) of
diagrams/hydroelastic_law.py, its secant k = F / x and tangent F'(x) at the
largest force, and the damping (sap: tau F'(x)), for the linear boxes (k =
E A / H, also with the stiffness set as environment.stiffness sets it)
and the balloon's sphere under a face wider than its contact patch."""

import numpy as np
import pytest

from campaigns.studies.calibration import calibrate, probe_rig
from diagrams.ur10_station import hydroelastic_truth


@pytest.mark.parametrize("name, forces, speeds, stiffness, face_side, tolerance", [
    ("aluminium_plate", [10.0, 50.0], [0.01, 0.05], None, 0.0, 1e-3),
    ("balloon_box", [2.0, 10.0], [0.01, 0.05], None, 0.0, 1e-3),
    ("aluminium_plate", [10.0, 50.0], [0.01, 0.05], 1.5e4, 0.0, 1e-3),
    ("balloon_box", [2.0, 10.0], [0.01, 0.05], 500.0, 0.0, 1e-3),
    # The sphere's tetrahedral mesh (resolution 0.02 m) departs from the
    # smooth law by a few per cent.
    ("balloon", [0.5, 10.0], [0.02, 0.05], None, 0.25, 0.05),
])
def test_pressing_recovers_the_force_law(name, forces, speeds, stiffness, face_side,
                                         tolerance):
    r = calibrate(name, forces, speeds, stiffness=stiffness, face_side=face_side)
    truth = r["truth"]
    if stiffness is not None:
        assert truth["k"] == pytest.approx(stiffness, rel=1e-9)
    assert r["law_error"] <= tolerance
    assert r["k"] == pytest.approx(truth["k"], rel=max(tolerance, 0.01))
    assert r["tangent"] == pytest.approx(truth["tangent"], rel=max(tolerance, 0.01))
    assert r["b"] == pytest.approx(truth["b"], rel=0.05 + tolerance)
    if name == "balloon":  # 0.5 N (beta) about a centimetre past the surface
        assert 0.008 < r["static"]["depth"][0] < 0.012


def test_the_balloon_is_quadratic_at_first_touch_and_stiffens():
    """Under the 0.25 m face the sphere's law is F = pi E x^2 (1 - 2 x / (3 R)):
    no force and no stiffness at first touch, the secant below the tangent at
    the press, and the tangent law's surface deeper than a tenth of the
    press (so a Kelvin-Voigt fit near F_d puts p_e past the surface)."""
    rig = probe_rig("balloon", face_side=0.25)
    plant = rig.plant
    truth = hydroelastic_truth(plant, rig.scene_graph,
                               plant.GetBodyByName("balloon", rig.environment),
                               plant.GetBodyByName("probe", rig.tool), "sap", 10.0)
    law = truth["law"]
    assert law.shape == "sphere" and law.side == pytest.approx(0.25)
    for x in (1e-3, 0.01, 0.05):
        assert law.force(x) == pytest.approx(
            np.pi * law.E * x**2 * (1 - 2 * x / (3 * law.size)), rel=1e-4)
        assert law.stiffness(x) == pytest.approx(
            2 * np.pi * law.E * x * (1 - x / law.size), rel=1e-3)
    assert law.force(0.0) == 0.0 and law.stiffness(0.0) == 0.0
    assert truth["k"] == pytest.approx(10.0 / truth["press_depth"])
    assert truth["tangent"] > 1.5 * truth["k"]
    assert truth["tangent_surface_depth"] > 0.1 * truth["press_depth"]
    assert truth["b"] == pytest.approx(0.066 * truth["tangent"])  # sap: tau F'(x_F)
    # The tool's own 17.7 mm face is covered by the patch at once: there the
    # sphere is nearly linear, k = E A / R past a millimetre.
    small = probe_rig("balloon")
    law = hydroelastic_truth(small.plant, small.scene_graph,
                             small.plant.GetBodyByName("balloon", small.environment),
                             small.plant.GetBodyByName("probe", small.tool), "sap",
                             1.0)["law"]
    assert law.stiffness(0.01) == pytest.approx(law.E * law.A / law.size, rel=0.01)

"""The contact latch alone, sample by sample, on a sequence worked out by
hand from its docstring: held past the detection point along F_d, released
behind it, re-armed only by a new rise of the flag."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from systems.contact_latch import ContactLatch, contact_detected

PERIOD = 1e-3
# (flag, p, expected contact), pressing along +z (F_d = [0, 0, 50]).
PRESS_DOWN = [
    (0, [0.0, 0.0, 0.000], 0),
    (1, [0.0, 0.0, 0.010], 1),  # the flag rises: p_det = 10 mm
    (0, [0.0, 0.0, 0.012], 1),  # the reading drops, the probe deeper: held
    (0, [0.3, -0.2, 0.010], 1),  # at p_det (sideways motion is not along F_d): held
    (0, [0.0, 0.0, 0.0099], 0),  # behind p_det: released
    (0, [0.0, 0.0, 0.012], 0),  # deeper again, but no new rise: free
    (1, [0.0, 0.0, 0.013], 1),  # a new rise: p_det = 13 mm
    (1, [0.0, 0.0, 0.005], 1),  # the flag alone holds it, wherever the probe
    (0, [0.0, 0.0, 0.0125], 0),  # behind the new p_det (not the old one): released
]


def run_latch(sequence, desired_force):
    latch = ContactLatch(PERIOD)
    simulator = Simulator(latch)
    context = simulator.get_mutable_context()
    latch.GetInputPort("desired_force").FixValue(context, desired_force)
    out = []
    for n, (flag, p, _) in enumerate(sequence):
        latch.GetInputPort("contact").FixValue(context, [float(flag)])
        latch.GetInputPort("measured_state").FixValue(context, np.r_[p, 0.0, 0.0, 0.0])
        simulator.AdvanceTo((n + 0.5) * PERIOD)  # the sample at n T taken
        out.append(latch.GetOutputPort("contact").Eval(context)[0])
    return out


def test_held_past_the_detection_point_along_the_desired_force():
    assert run_latch(PRESS_DOWN, [0.0, 0.0, 50.0]) == [float(c) for _, _, c in PRESS_DOWN]


def test_the_pressing_direction_is_the_desired_force_s():
    """Pressing towards -z, deeper is lower: the same motions mirrored."""
    mirrored = [(f, [x, y, -z], c) for f, (x, y, z), c in PRESS_DOWN]
    assert run_latch(mirrored, [0.0, 0.0, -50.0]) == [float(c) for _, _, c in PRESS_DOWN]
    # Along +z, the mirrored probe retreats after each detection.
    assert run_latch(mirrored, [0.0, 0.0, 50.0])[2] == 0.0


def test_the_numpy_reference_agrees_with_the_worked_sequence():
    flag, p, want = (np.array(x, float) for x in zip(*PRESS_DOWN))
    np.testing.assert_array_equal(contact_detected(flag, p, [0.0, 0.0, 50.0]), want)


@pytest.mark.parametrize("period", [0.0, -1e-3])
def test_a_period_must_be_positive(period):
    with pytest.raises(ValueError, match="period"):
        ContactLatch(period)

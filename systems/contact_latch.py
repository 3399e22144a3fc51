"""The controller's contact flag held past the force sensor's threshold:
after a detection, contact lasts while the probe stays at or beyond the
point where it was detected."""

import numpy as np
from pydrake.symbolic import Variable, if_then_else, logical_and, logical_or
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import Multiplexer, SymbolicVectorSystem

from systems.named_vectors import AXES


class ContactLatch(Diagram):
    """Contact for the hybrid controller's switch, with hysteresis.

    .. pydrake_system::

        name: ContactLatch
        input_ports:
        - contact
        - measured_state
        - desired_force
        output_ports:
        - contact

    contact (1) is the thresholded sensor's flag (||F|| > beta),
    measured_state (6) [p, p'], desired_force (3) F_d; the output contact (1)
    is 1 while the flag is 1, and after a detection also while

        F_d . (p - p_det) >= 0,

    p_det the position at the sample the flag rose: the surface was reached
    at or before p_det along the pressing direction F_d, so a probe there or
    deeper is still in it. A thresholded sensor reads zero whenever the force
    is below beta: on a soft, damped surface the damping part of the force,
    b p', vanishes as the loop brakes after the impact and the reading drops
    to zero with the probe still inside; with the sensor's flag alone the
    controller would return to motion control and strike again (a reading
    bounce). When the probe retreats behind p_det the hold ends, and the
    next rise of the flag records a new p_det.

    Inside: `latch`, a SymbolicVectorSystem (evaluated in C++) with
    discrete state [held, p_det (3)] sampled every `period` (the
    controller's), updated as held' = output, p_det' = p_det while held,
    else p."""

    def __init__(self, period):
        Diagram.__init__(self)
        if not period > 0:
            raise ValueError(f"period: must be > 0 (got {period!r})")
        flag, held = Variable("contact"), Variable("held")
        p = [Variable(f"p_{a}") for a in AXES]
        v = [Variable(f"v_{a}") for a in AXES]
        fd = [Variable(f"F_d_{a}") for a in AXES]
        p_det = [Variable(f"p_det_{a}") for a in AXES]
        depth = sum(fd[i] * (p[i] - p_det[i]) for i in range(3))
        on = if_then_else(logical_or(flag > 0.5, logical_and(held > 0.5, depth >= 0.0)),
                          1.0, 0.0)
        builder = DiagramBuilder()
        latch = builder.AddNamedSystem("latch", SymbolicVectorSystem(
            state=[held] + p_det, input=[flag] + p + v + fd,
            dynamics=[on] + [if_then_else(held > 0.5, p_det[i], p[i]) for i in range(3)],
            output=[on], time_period=float(period)))
        inputs = builder.AddNamedSystem("inputs", Multiplexer([1, 6, 3]))
        for j, name in enumerate(("contact", "measured_state", "desired_force")):
            builder.ExportInput(inputs.get_input_port(j), name)
        builder.Connect(inputs.get_output_port(), latch.get_input_port())
        builder.ExportOutput(latch.get_output_port(), "contact")
        builder.BuildInto(self)
        self.period = float(period)


def contact_detected(flag, positions, desired_force):
    """The latch's output on a sampled sequence, in numpy (the reference the
    tests check the C++ system against): flag (n,), positions (n, 3),
    desired_force (3,)."""
    out, held, p_det = np.zeros(len(flag)), False, np.zeros(3)
    fd = np.asarray(desired_force, float)
    for n, (f, p) in enumerate(zip(flag, np.asarray(positions, float))):
        on = f > 0.5 or (held and fd @ (p - p_det) >= 0.0)
        if not held:
            p_det = p.copy()
        out[n], held = float(on), on
    return out


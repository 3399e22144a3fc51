"""A force sensor that reads zero below a threshold beta (Section 2 of the paper)."""

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem


def thresholded_reading(force, threshold):
    """The paper's criterion: all axes read zero while ||F|| <= beta.

    Returns (reading, in_contact). A reading exactly at beta is not above it
    and so reads zero."""
    norm = (force[0] * force[0] + force[1] * force[1] + force[2] * force[2]) ** 0.5
    if norm > threshold:
        return force, True
    return [0.0, 0.0, 0.0], False


class ThresholdedForceSensor(LeafSystem):
    """Measured force = true force + sigma * noise, reported as zero on every
    axis while its norm is not above the threshold beta.

    The sensor is a memoryless map of its inputs, so a consumer that samples
    it at time t_n reads the sample taken at t_n with no latency. In the
    point-mass simulations its input is the plant's contact force, which the
    plant samples at every step, so the sensor is sampled at the plant's
    period; its noise input comes from a seeded `RandomSource` whose
    sampling interval is the sensor period.

    Input ports:
      force (3): the true force.
      noise (3): unit-variance white noise (leave unconnected for none).
    Output ports:
      measured_force (3), contact (1): 1.0 while the norm is above beta.
    Parameters (one vector): threshold beta (1), noise_std (3).
    """

    def __init__(self, threshold, noise_std=(0.0, 0.0, 0.0)):
        super().__init__()
        if not threshold >= 0:
            raise ValueError("threshold must be >= 0")
        self.DeclareNumericParameter(
            BasicVector(np.concatenate([[threshold], noise_std]).astype(float)))
        self._force = self.DeclareVectorInputPort("force", 3)
        self._noise = self.DeclareVectorInputPort("noise", 3)
        deps = {self.all_input_ports_ticket(), self.all_parameters_ticket()}
        self.DeclareVectorOutputPort("measured_force", 3, self._calc_force,
                                     prerequisites_of_calc=deps)
        self.DeclareVectorOutputPort("contact", 1, self._calc_contact,
                                     prerequisites_of_calc=deps)

    def _read(self, context):
        prm = context.get_numeric_parameter(0).value().tolist()
        f = self._force.Eval(context).tolist()
        if self._noise.HasValue(context):
            w = self._noise.Eval(context).tolist()
            f = [f[i] + prm[1 + i] * w[i] for i in range(3)]
        return thresholded_reading(f, prm[0])

    def _calc_force(self, context, output):
        output.set_value(self._read(context)[0])

    def _calc_contact(self, context, output):
        output.SetAtIndex(0, 1.0 if self._read(context)[1] else 0.0)

"""The paper's simulation plant: eq. (1), a point mass on three axes, each axis
pressing on its own Kelvin-Voigt surface (eq. (2))."""

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem


def kelvin_voigt_force(stiffness, damping, surface_position, p, v):
    """Eq. (2), unilateral: F_e = k (p - p_e) + b p' while penetrating.

    The surface pushes, never pulls: the force is clipped at zero when the
    damping term would make it negative (a retracting probe leaves the
    surface), and it is zero outside the surface (p <= p_e)."""
    if p <= surface_position:
        return 0.0
    return max(0.0, stiffness * (p - surface_position) + damping * v)


class PointMassPlant(LeafSystem):
    """M p'' + b p' + F_e = F_c (eq. 1) on each of three uncoupled axes.

    Discrete-time: every `time_step` the state advances under the control
    force held over the step (zero-order hold), integrated with `substeps`
    semi-implicit Euler substeps, so one step costs one Python call.

    Input port:
      control_force (3): F_c, held over the step.
    Output ports:
      state (6): [p, p'] after the most recent step.
      contact_force (3): F_e at that state (what a perfect sensor would read).
    Parameters (in the Context, one vector): stiffness (3), damping (3),
      surface_position (3), mass (1), viscous_friction (3).
    """

    # Slices of the parameter vector.
    STIFFNESS = slice(0, 3)
    DAMPING = slice(3, 6)
    SURFACE = slice(6, 9)
    MASS = 9
    FRICTION = slice(10, 13)

    def __init__(self, stiffness, damping, surface_position, mass=1.0,
                 viscous_friction=(0.0, 0.0, 0.0), initial_position=(0.0, 0.0, 0.0),
                 initial_velocity=(0.0, 0.0, 0.0), time_step=2e-4, substeps=4):
        super().__init__()
        if not time_step > 0:
            raise ValueError("time_step must be > 0")
        if int(substeps) < 1:
            raise ValueError("substeps must be >= 1")
        self._h = float(time_step) / int(substeps)
        self._substeps = int(substeps)
        params = np.concatenate([stiffness, damping, surface_position, [mass],
                                 viscous_friction]).astype(float)
        self.DeclareNumericParameter(BasicVector(params))
        self._control_force = self.DeclareVectorInputPort("control_force", 3)
        x0 = np.concatenate([initial_position, initial_velocity]).astype(float)
        self._state = self.DeclareDiscreteState(x0)
        f0 = [kelvin_voigt_force(*params[[i, 3 + i, 6 + i]], x0[i], x0[3 + i])
              for i in range(3)]
        self._force = self.DeclareDiscreteState(np.array(f0))
        self.DeclareStateOutputPort("state", self._state)
        self.DeclareStateOutputPort("contact_force", self._force)
        self.DeclarePeriodicDiscreteUpdateEvent(time_step, 0.0, self._step)
        self.time_step = float(time_step)

    def _step(self, context, discrete_state):
        # discrete_state arrives holding the current state (Drake's contract).
        x = discrete_state.value(0).tolist()
        prm = context.get_numeric_parameter(0).value().tolist()
        fc = self._control_force.Eval(context).tolist()
        h, mass, n = self._h, prm[self.MASS], self._substeps
        p, v, f = x[:3], x[3:], [0.0, 0.0, 0.0]
        for i in range(3):
            k, b, pe, c = prm[i], prm[3 + i], prm[6 + i], prm[10 + i]
            pi, vi, fci = p[i], v[i], fc[i]
            for _ in range(n):
                # eq. (1) with eq. (2) inlined (this loop is the plant's cost).
                fe = k * (pi - pe) + b * vi if pi > pe else 0.0
                vi += h * (fci - (fe if fe > 0.0 else 0.0) - c * vi) / mass
                pi += h * vi
            p[i], v[i] = pi, vi
            f[i] = kelvin_voigt_force(k, b, pe, pi, vi)
        discrete_state.set_value(0, np.array(p + v))
        discrete_state.set_value(1, np.array(f))

"""The paper's simulation plant: eq. (1), a point mass on three axes, each axis
pressing on its own Kelvin-Voigt surface (eq. (2))."""

import functools

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem
from scipy.linalg import expm


def kelvin_voigt_force(stiffness, damping, surface_position, p, v):
    """Eq. (2), unilateral: F_e = k (p - p_e) + b p' while penetrating.

    The surface pushes, never pulls: the force is clipped at zero when the
    damping term would make it negative (a retracting probe leaves the
    surface), and it is zero outside the surface (p <= p_e)."""
    if p <= surface_position:
        return 0.0
    return max(0.0, stiffness * (p - surface_position) + damping * v)


@functools.lru_cache(maxsize=256)
def zoh_matrices(stiffness, damping, mass, time_step):
    """Exact zero-order-hold discretisation of one axis in one regime,
    M x'' = F_c - k x - b x' with x = p - p_e (k = 0 out of contact; b
    includes the viscous friction): [x, x'](T) = Phi [x, x'](0) + gamma F_c.
    A pure function of its arguments, cached (the plant calls it every step).
    Returns (Phi00, Phi01, Phi10, Phi11, gamma0, gamma1)."""
    a = np.array([[0.0, 1.0, 0.0],
                  [-stiffness / mass, -damping / mass, 1.0 / mass],
                  [0.0, 0.0, 0.0]])
    e = expm(a * time_step)
    return e[0, 0], e[0, 1], e[1, 0], e[1, 1], e[0, 2], e[1, 2]


@functools.lru_cache(maxsize=256)
def axis_matrices(parameters, pressing, time_step):
    """zoh_matrices of the three axes for a parameter vector (a tuple) and
    each axis's regime (a tuple of bools): one cached call per plant step."""
    mass = parameters[PointMassPlant.MASS]
    return tuple(zoh_matrices(parameters[i] if pressing[i] else 0.0,
                              (parameters[3 + i] if pressing[i] else 0.0) + parameters[10 + i],
                              mass, time_step) for i in range(3))


class PointMassPlant(LeafSystem):
    """M p'' + b p' + F_e = F_c (eq. 1) on each of three uncoupled axes.

    Discrete-time: every `time_step` the state advances under the control
    force held over the step (zero-order hold), so one step costs one Python
    call. Within a step each axis follows a linear ODE (free, or pressing
    the surface), integrated exactly (`zoh_matrices`). On a step where an
    axis enters or leaves contact (the regime at the end differs from the
    start), that axis is integrated instead with `substeps` semi-implicit
    Euler substeps. (A regime change that starts and ends within one step
    is not seen.)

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
                 initial_velocity=(0.0, 0.0, 0.0), time_step=2e-4, substeps=64):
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
        dps = [p[i] - prm[6 + i] for i in range(3)]
        pressing = tuple(dps[i] > 0.0 and prm[i] * dps[i] + prm[3 + i] * v[i] > 0.0
                         for i in range(3))
        matrices = axis_matrices(tuple(prm), pressing, self.time_step)
        for i in range(3):
            k, b, pe, c = prm[i], prm[3 + i], prm[6 + i], prm[10 + i]
            dp, vi, fci = dps[i], v[i], fc[i]
            m00, m01, m10, m11, g0, g1 = matrices[i]
            dp1 = m00 * dp + m01 * vi + g0 * fci
            v1 = m10 * dp + m11 * vi + g1 * fci
            fe = k * dp1 + b * v1
            if (dp1 > 0.0 and fe > 0.0) != pressing[i]:
                dp1, v1 = dp, vi  # entering or leaving contact: substeps
                for _ in range(n):
                    fe = k * dp1 + b * v1 if dp1 > 0.0 else 0.0
                    v1 += h * (fci - (fe if fe > 0.0 else 0.0) - c * v1) / mass  # eq. (1)
                    dp1 += h * v1
                fe = k * dp1 + b * v1
            p[i], v[i] = pe + dp1, v1
            f[i] = fe if dp1 > 0.0 and fe > 0.0 else 0.0  # eq. (2), unilateral
        discrete_state.set_value(0, np.array(p + v))
        discrete_state.set_value(1, np.array(f))

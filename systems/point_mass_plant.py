"""The paper's simulation plant: eq. (1), a point mass on three axes, each axis
pressing on its own Kelvin-Voigt surface (eq. (2)).

The equations are written once, in Drake's symbolic algebra, and become a
SymbolicVectorSystem: Drake evaluates them in C++ every step, so the plant
costs the loop no Python call."""

import numpy as np
from scipy.linalg import expm
from pydrake.symbolic import Variable, if_then_else, logical_and
from pydrake.symbolic import max as sym_max
from pydrake.symbolic import min as sym_min
from pydrake.systems.framework import Diagram
from pydrake.systems.primitives import SymbolicVectorSystem

from systems.split_outputs import build_with_split_outputs


def kelvin_voigt_force(stiffness, damping, surface_position, p, v):
    """Eq. (2), unilateral: F_e = k (p - p_e) + b p' while penetrating.

    The surface pushes, never pulls: the force is clipped at zero when the
    damping term would make it negative (a retracting probe leaves the
    surface), and it is zero outside the surface (p <= p_e). Symbolic: p or
    v is an Expression or Variable."""
    d = p - surface_position
    return if_then_else(d > 0, sym_max(stiffness * d + damping * v, 0.0), 0.0)


def pressing(stiffness, damping, d, v):
    """Whether an axis at penetration d = p - p_e and speed v is in eq. (2)'s
    contact regime (inside the surface and pushed by it)."""
    return logical_and(d > 0, stiffness * d + damping * v > 0)


def zoh_matrices(stiffness, damping, mass, time_step):
    """Exact zero-order-hold discretisation of one axis in one regime,
    M x'' = F_c - k x - b x' with x = p - p_e (k = 0 out of contact; b
    includes the viscous friction): [x, x'](T) = Phi [x, x'](0) + gamma F_c.
    Returns (Phi00, Phi01, Phi10, Phi11, gamma0, gamma1)."""
    a = np.array([[0.0, 1.0, 0.0],
                  [-stiffness / mass, -damping / mass, 1.0 / mass],
                  [0.0, 0.0, 0.0]])
    e = expm(a * time_step)
    return e[0, 0], e[0, 1], e[1, 0], e[1, 1], e[0, 2], e[1, 2]


def exact_step(d, v, force, stiffness, damping, mass, h):
    """[d, v] after h under M d'' = F - k d - b d' (eq. 1 in one regime, F
    held), exactly: zoh_matrices, computed once (the parameters are numbers)."""
    m00, m01, m10, m11, g0, g1 = zoh_matrices(stiffness, damping, mass, h)
    return m00 * d + m01 * v + g0 * force, m10 * d + m11 * v + g1 * force


def trapezoid_step(d, v, force, stiffness, damping, mass, h):
    """[d, v] after h under M d'' = F - k d - b d' (eq. 1 in one regime, F
    held): the trapezoidal rule, solved in closed form, for a step h that is
    an expression. A-stable for any k and b >= 0, second order, exact at
    rest (d = F / k, v = 0)."""
    a = 0.5 * h / mass
    r0 = d + 0.5 * h * v
    r1 = v + a * (2.0 * force - stiffness * d - damping * v)
    det = 1.0 + a * damping + 0.5 * h * a * stiffness
    return ((1.0 + a * damping) * r0 + 0.5 * h * r1) / det, (r1 - a * stiffness * r0) / det


def _crossing(g0, g1):
    """Where, as a fraction of the step, a boundary function going from g0 to
    g1 crosses zero (linear interpolation), within [0, 1]."""
    return sym_min(sym_max(g0 / (g0 - g1), 0.0), 1.0)


def axis_step(d, v, force, stiffness, damping, friction, mass, h, regime_step=exact_step):
    """One plant step of one axis: [d, v] -> [d, v] after h.

    Within a regime (free, or pressing) the step `regime_step`: exact_step
    for k and b that are numbers, trapezoid_step where they are expressions
    of the state. When that step ends in the other regime, the axis enters
    or leaves contact within the step: the step is split where the regime's
    boundary function (outside the surface the penetration d, inside it the
    force k d + b v) crosses zero, linearly interpolated between the step's
    ends, and each part is integrated in its own regime by the trapezoidal
    rule. (A regime change that starts and ends within one step is not
    seen.) Drake evaluates an if_then_else's taken branch only: a step in
    one regime costs the regime's step and two sign tests."""
    k, b, c = stiffness, damping + friction, friction
    dp, vp = regime_step(d, v, force, k, b, mass, h)  # pressing throughout
    df, vf = regime_step(d, v, force, 0.0, c, mass, h)  # free throughout
    f0 = stiffness * d + damping * v
    # Leaving: pressing for s h, free for the rest. (Left through d <= 0 with
    # the force still positive, which takes an oscillation within one step,
    # the force's crossing is taken at the step's end: never 0 / 0.)
    s = _crossing(f0, sym_min(stiffness * dp + damping * vp, 0.0))
    dm, vm = trapezoid_step(d, v, force, k, b, mass, s * h)
    leaving = trapezoid_step(dm, vm, force, 0.0, c, mass, (1.0 - s) * h)
    # Entering: free for s h, pressing for the rest.
    s = if_then_else(d > 0, _crossing(f0, stiffness * df + damping * vf), _crossing(d, df))
    dm, vm = trapezoid_step(d, v, force, 0.0, c, mass, s * h)
    entering = trapezoid_step(dm, vm, force, k, b, mass, (1.0 - s) * h)
    press0 = pressing(stiffness, damping, d, v)
    stays_pressing = pressing(stiffness, damping, dp, vp)
    enters = pressing(stiffness, damping, df, vf)
    return tuple(if_then_else(press0, if_then_else(stays_pressing, within, left),
                              if_then_else(enters, entered, free))
                 for within, left, entered, free in zip((dp, vp), leaving, entering, (df, vf)))


class PointMassPlant(Diagram):
    """M p'' + b p' + F_e = F_c (eq. 1) on each of three uncoupled axes.

    Discrete-time: every `time_step` the state advances under the control
    force held over the step (zero-order hold), by `axis_step` on each axis.
    Built from Drake's SymbolicVectorSystem ("point_mass", state [p, p']) and
    a Demultiplexer ("split").

    .. pydrake_system::

        name: PointMassPlant
        input_ports:
        - control_force
        output_ports:
        - state
        - contact_force

    control_force (3) is F_c, held over the step; state (6) is [p, p'] after
    the most recent step; contact_force (3) is F_e at that state (what a
    perfect sensor would read).
    Parameters: stiffness, damping, surface_position, viscous_friction (3
      each) and mass are numbers in the plant's equations, not Context
      parameters: as symbolic parameters every coefficient would be
      re-evaluated each step; rebuild the plant to change them. They are
      readable as attributes.
    Initial state: SymbolicVectorSystem's default state is zero;
      `initialize_context` sets [initial_position, initial_velocity].
    """

    def __init__(self, stiffness, damping, surface_position, mass=1.0,
                 viscous_friction=(0.0, 0.0, 0.0), initial_position=(0.0, 0.0, 0.0),
                 initial_velocity=(0.0, 0.0, 0.0), time_step=2e-4):
        Diagram.__init__(self)
        if not time_step > 0:
            raise ValueError("time_step must be > 0")
        if not mass > 0:
            raise ValueError("mass must be > 0")
        self.time_step, self.mass = float(time_step), float(mass)
        self.stiffness, self.damping, self.surface_position, self.viscous_friction = (
            [float(a) for a in vector] for vector in
            (stiffness, damping, surface_position, viscous_friction))
        self.initial_state = np.concatenate([initial_position, initial_velocity]).astype(float)
        x = [Variable(f"{q}_{i}") for q in ("p", "v") for i in "xyz"]
        u = [Variable(f"F_c_{i}") for i in "xyz"]
        update, force = [None] * 6, []
        for i in range(3):
            k, b, pe = self.stiffness[i], self.damping[i], self.surface_position[i]
            d1, v1 = axis_step(x[i] - pe, x[3 + i], u[i], k, b, self.viscous_friction[i],
                               self.mass, self.time_step)
            update[i], update[3 + i] = pe + d1, v1
            force.append(kelvin_voigt_force(k, b, pe, x[i], x[3 + i]))
        self._point_mass = build_with_split_outputs(
            self, "point_mass", SymbolicVectorSystem(
                state=x, input=u, dynamics=update, output=x + force,
                time_period=self.time_step),
            "control_force", [("state", 6), ("contact_force", 3)])

    def initialize_context(self, context):
        """Set the initial [p, p'] in this plant's Context."""
        self.GetMutableSubsystemContext(self._point_mass, context).SetDiscreteState(
            self.initial_state)

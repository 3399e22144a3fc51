"""The one-axis contact loop linearised with Drake: the point-mass plant's
exact in-contact step under the hybrid controller's force branch, on a
Kelvin-Voigt surface F = k x + b x', at its equilibrium x = F_d / k."""

import numpy as np
from pydrake.symbolic import Variable
from pydrake.systems.primitives import Linearize, SymbolicVectorSystem

from systems.hybrid_controller import force_control
from systems.point_mass_plant import exact_step


def contact_loop_matrix(k: float, b: float, mass: float, period: float, kp2: float,
                        b_sem: float, fd: float = 10.0, pe: float = 0.0,
                        tolerance: float = 1e-6) -> np.ndarray:
    """The discrete A matrix of Drake's Linearize of that loop: the state
    [p, p'] one `period` later, the force branch's command held over it."""
    p, v = Variable("p"), Variable("v")
    fc = force_control(fd, k * (p - pe) + b * v, kp2, b_sem, v)
    d1, v1 = exact_step(p - pe, v, fc, k, b, mass, period)
    loop = SymbolicVectorSystem(state=[p, v], dynamics=[pe + d1, v1], time_period=period)
    context = loop.CreateDefaultContext()
    context.SetDiscreteState([pe + fd / k, 0.0])
    return Linearize(loop, context, equilibrium_check_tolerance=tolerance).A()

"""A point mass on one plane of any orientation: Kelvin-Voigt along the
plane's normal, Coulomb friction in it; k and b uniform, or varying over
the plane (systems/stiffness_field.py: a stiffer patch, a bump), taken at
the contact point.

The plane has the unit normal n (world, out of the surface) and passes
through the point p0. With the penetration d = n.(p0 - p) and its rate
d' = -n.p', the surface pushes with

    F_n = max(0, k d + b d')  while d > 0, else 0    (k_e = k n n', b_e = b n n')

along n, and friction f in the tangent plane opposes the tangential
velocity v_t = p' - (n.p') n with |f| <= mu F_n:

    f = -mu F_n v_t / max(|v_t|, v_s).

Above the stiction speed v_s that is Coulomb's law, |f| = mu F_n against
the sliding direction; below it the friction is viscous with the
coefficient mu F_n / v_s, a regularised stiction: a tangential load below
mu F_n holds the mass creeping at |v_t| = v_s |F_t| / (mu F_n) < v_s
(docs/design.md, "A tilted plane").

The normal motion is the paper's axis (systems/point_mass_plant.py,
axis_step: the exact step within a regime, the step split where contact
begins or ends), friction takes no part in it. The tangential motion takes
the friction's coefficient c = mu F_n / max(|v_t|, v_s) at the step's start
and integrates M v_t' = F_t - c v_t by backward Euler,
v_t+ = (v_t + h F_t / M) / (1 + h c / M): stable for any stiction speed.
With k and b varying over the plane, the step takes them at the contact
point at the step's start: over a patch of uniform k, b (no bump) the exact
step of the patch or of the base, as the point lies; with a bump the
trapezoidal step of the same law (point_mass_plant.trapezoid_step), k and b
its inputs from a second SymbolicVectorSystem evaluating the field at the
state.
Written in Drake's symbolic algebra, a SymbolicVectorSystem evaluated in C++
every step."""

import numpy as np
from pydrake.math import RollPitchYaw, RotationMatrix
from pydrake.symbolic import Expression, Variable, if_then_else
from pydrake.symbolic import max as sym_max
from pydrake.symbolic import sqrt as sym_sqrt
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import Demultiplexer, Multiplexer, SymbolicVectorSystem

from systems.point_mass_plant import axis_step, trapezoid_step
from systems.split_outputs import build_with_split_outputs
from systems.stiffness_field import StiffnessField


def plane_rotation(roll_deg, pitch_deg, yaw_deg) -> np.ndarray:
    """The plane frame's axes in world (columns x, y, z; z the normal): the
    rotation RollPitchYaw(roll, pitch, yaw) (degrees) of the horizontal."""
    return RotationMatrix(RollPitchYaw(np.radians([roll_deg, pitch_deg, yaw_deg]))).matrix()


def plane_normal(roll_deg, pitch_deg, yaw_deg):
    """The unit normal of a plane tilted from the horizontal by the rotation
    RollPitchYaw(roll, pitch, yaw) (degrees): that rotation's z axis."""
    return plane_rotation(roll_deg, pitch_deg, yaw_deg)[:, 2].copy()


def frame_completing(normal) -> np.ndarray:
    """A right-handed frame (columns x, y, z) whose z is the unit `normal`:
    the smallest rotation taking world z to it."""
    n = np.asarray(normal, float) / np.linalg.norm(normal)
    z = np.array([0.0, 0.0, 1.0])
    axis = np.cross(z, n)
    s, c = np.linalg.norm(axis), float(n @ z)
    if s < 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    k = axis / s
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + s * kx + (1.0 - c) * kx @ kx


def plane_contact_force(normal, point, stiffness, damping, friction, stiction_speed, p, v):
    """The force the mass exerts on the plane (what a force sensor on it
    reads), F_e = -(F_n n + f), at position p and velocity v (lists of
    numbers or of symbolic expressions), and F_n. The force on the mass is
    -F_e (M p'' = F_c - F_e)."""
    n = [float(c) for c in normal]
    d = sum(n[i] * (point[i] - p[i]) for i in range(3))  # d = n.(p0 - p)
    dv = -sum(n[i] * v[i] for i in range(3))             # d'
    fn = if_then_else(d > 0, sym_max(stiffness * d + damping * dv, 0.0), 0.0)
    vn = -dv
    vt = [v[i] - vn * n[i] for i in range(3)]
    speed = sym_sqrt(sum(c * c for c in vt))
    c = friction * fn / sym_max(speed, stiction_speed)   # |f| = c |v_t| <= mu F_n
    return [-fn * n[i] + c * vt[i] for i in range(3)], fn


class TiltedPlanePlant(Diagram):
    """M p'' = F_c - F_e on one tilted Kelvin-Voigt plane with Coulomb
    friction (the module's equations).

    .. pydrake_system::

        name: TiltedPlanePlant
        input_ports:
        - control_force
        output_ports:
        - state
        - contact_force
        - stiffness_truth
        - damping_truth
        - surface_position_2d

    control_force (3) is F_c, world, held over the step; state (6) is
    [p, p'] after the most recent step; contact_force (3) is F_e =
    -(F_n n + f), the force the mass exerts on the plane at that state
    (what a perfect sensor reads; positive into the surface, as the
    axis-aligned plant's); stiffness_truth (1) and damping_truth (1) are k
    and b at the point of the plane under p; surface_position_2d (2) is
    that point's plane coordinates s = [x_P.(p - p0), y_P.(p - p0)] (m).
    Parameters (numbers in the equations, readable as attributes; rebuild to
    change): normal (unit, normalised here), point, stiffness k, damping b,
    friction mu, stiction_speed v_s, mass, time_step; `field`, a
    StiffnessField over the plane (its stiffness and damping replace k and
    b; None: uniform); `axes`, the plane frame (3 x 3, columns x, y, z
    world, z the normal; None: frame_completing(normal)).
    Initial state: `initialize_context` sets [initial_position,
    initial_velocity].
    """

    def __init__(self, normal, point, stiffness, damping, friction=0.0,
                 stiction_speed=1e-4, mass=1.0, initial_position=(0.0, 0.0, 0.0),
                 initial_velocity=(0.0, 0.0, 0.0), time_step=2e-4, field=None, axes=None):
        Diagram.__init__(self)
        n = np.asarray(normal, float)
        if not (n.shape == (3,) and np.linalg.norm(n) > 0):
            raise ValueError("normal must be a nonzero 3-vector")
        self.field = field or StiffnessField(stiffness, damping)
        stiffness, damping = self.field.stiffness, self.field.damping
        if not (time_step > 0 and mass > 0 and stiffness > 0 and damping >= 0
                and friction >= 0 and stiction_speed > 0):
            raise ValueError("need time_step, mass, stiffness, stiction_speed > 0 and "
                             "damping, friction >= 0")
        self.normal = n / np.linalg.norm(n)
        self.axes = frame_completing(self.normal) if axes is None else np.asarray(axes, float)
        if not (self.axes.shape == (3, 3) and np.allclose(self.axes.T @ self.axes, np.eye(3))
                and np.allclose(self.axes[:, 2], self.normal)):
            raise ValueError("axes must be a rotation matrix whose z column is the normal")
        self.point = np.asarray(point, float)
        self.stiffness, self.damping, self.friction = float(stiffness), float(damping), \
            float(friction)
        self.stiction_speed, self.mass, self.time_step = float(stiction_speed), float(mass), \
            float(time_step)
        self.initial_state = np.concatenate([initial_position, initial_velocity]).astype(float)
        x = [Variable(f"{q}_{i}") for q in ("p", "v") for i in "xyz"]
        u = [Variable(f"F_c_{i}") for i in "xyz"]
        p, v = x[:3], x[3:]
        nn, p0, h, m = self.normal.tolist(), self.point.tolist(), self.time_step, self.mass
        mu = self.friction
        # The plane coordinates under p, and k, b there.
        s = [sum(self.axes[i, j] * (p[i] - p0[i]) for i in range(3)) for j in range(2)]
        k, b = self.field.at(s)
        f = self.field
        # With a bump, k and b enter the step as inputs, the field at the step's
        # start computed from the state beside it: within the step's expression
        # k(s) would be repeated at every use of k.
        k_step, b_step = (Variable("k"), Variable("b")) if f.has_bump else (k, b)
        force, _ = plane_contact_force(nn, p0, k, b, mu, self.stiction_speed, p, v)
        _, fn = plane_contact_force(nn, p0, k_step, b_step, mu, self.stiction_speed, p, v)
        # Normal: the paper's axis on d = n.(p0 - p), pushed by -n.F_c.
        d = sum(nn[i] * (p0[i] - p[i]) for i in range(3))
        dv = -sum(nn[i] * v[i] for i in range(3))
        un = -sum(nn[i] * u[i] for i in range(3))
        if f.is_uniform:
            d1, dv1 = axis_step(d, dv, un, f.stiffness, f.damping, 0.0, m, h)
        elif not f.has_bump:  # the patch's exact step or the base's, as the point lies
            inside = f.inside(s)
            patch = axis_step(d, dv, un, f.stiffness * f.patch_ratio,
                              f.damping * f.patch_damping_ratio, 0.0, m, h)
            base = axis_step(d, dv, un, f.stiffness, f.damping, 0.0, m, h)
            d1, dv1 = (if_then_else(inside, a, c) for a, c in zip(patch, base))
        else:
            d1, dv1 = axis_step(d, dv, un, k_step, b_step, 0.0, m, h,
                                regime_step=trapezoid_step)
        # Tangent: backward Euler with the friction's coefficient at the start.
        vt = [v[i] + dv * nn[i] for i in range(3)]
        ut = [u[i] - sum(nn[j] * u[j] for j in range(3)) * nn[i] for i in range(3)]
        speed = sym_sqrt(sum(c * c for c in vt))
        c = mu * fn / sym_max(speed, self.stiction_speed)
        vt1 = [(vt[i] + h * ut[i] / m) / (1.0 + h * c / m) for i in range(3)]
        height = sum(nn[i] * p[i] for i in range(3))
        offset = sum(nn[i] * p0[i] for i in range(3))
        # p+ = (tangential part of p, moved by the trapezoid) + n (n.p0 - d+).
        p1 = [p[i] - height * nn[i] + 0.5 * h * (vt[i] + vt1[i]) + (offset - d1) * nn[i]
              for i in range(3)]
        v1 = [vt1[i] - dv1 * nn[i] for i in range(3)]
        truth = force + [k + Expression(), b + Expression()] + s
        outputs = [("contact_force", 3), ("stiffness_truth", 1), ("damping_truth", 1),
                   ("surface_position_2d", 2)]
        if not f.has_bump:
            self._point_mass = build_with_split_outputs(
                self, "point_mass", SymbolicVectorSystem(
                    state=x, input=u, dynamics=p1 + v1, output=x + truth,
                    time_period=self.time_step),
                "control_force", [("state", 6)] + outputs)
            return
        builder = DiagramBuilder()
        self._point_mass = builder.AddNamedSystem("point_mass", SymbolicVectorSystem(
            state=x, input=u + [k_step, b_step], dynamics=p1 + v1, output=x,
            time_period=self.time_step))
        field = builder.AddNamedSystem("field", SymbolicVectorSystem(input=x, output=truth))
        command = builder.AddNamedSystem("command", Multiplexer([3, 1, 1]))
        split = builder.AddNamedSystem("split", Demultiplexer([size for _, size in outputs]))
        builder.Connect(self._point_mass.get_output_port(), field.get_input_port())
        builder.Connect(field.get_output_port(), split.get_input_port())
        for i in (1, 2):  # k and b at the step's start
            builder.Connect(split.get_output_port(i), command.get_input_port(i))
        builder.Connect(command.get_output_port(), self._point_mass.get_input_port())
        builder.ExportInput(command.get_input_port(0), "control_force")
        builder.ExportOutput(self._point_mass.get_output_port(), "state")
        for i, (name, _) in enumerate(outputs):
            builder.ExportOutput(split.get_output_port(i), name)
        builder.BuildInto(self)

    def initialize_context(self, context):
        """Set the initial [p, p'] in this plant's Context."""
        self.GetMutableSubsystemContext(self._point_mass, context).SetDiscreteState(
            self.initial_state)

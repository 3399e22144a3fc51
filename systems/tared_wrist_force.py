"""A wrist force/torque sensor read from a MultibodyPlant weld, tared."""

import numpy as np
from pydrake.common.containers import namedview
from pydrake.systems.framework import BasicVector, LeafSystem

from systems.named_vectors import axis_fields, axis_slice, field_index

# R_AW's entries, row-major (the rotation from world to task frame).
ROTATION_FIELDS = [f"r_aw_{row}{col}" for row in range(3) for col in range(3)]
WristForceParameters = namedview("WristForceParameters", ["mass"] + axis_fields(
    "com", "gravity") + ROTATION_FIELDS)
_MASS = field_index(WristForceParameters, "mass")
_COM, _GRAVITY = (axis_slice(WristForceParameters, name) for name in ("com", "gravity"))
_R_AW = slice(field_index(WristForceParameters, ROTATION_FIELDS[0]),
              field_index(WristForceParameters, ROTATION_FIELDS[-1]) + 1)


def cross(a, b):
    """a x b for 3-vectors (np.cross's per-call overhead is large next to six
    products)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


class TaredWristForce(LeafSystem):
    """The force the environment applies to a tool, from the reaction force at
    the weld between the sensing element and the tool, with the tool's
    weight and inertia compensated (what taring a real sensor does).

    Newton for the tool body B (mass m, centre of mass at r_B in B):
      F_joint + F_environment + m g = m a_Bcm,
    so F_environment = m (a_Bcm - g) - F_joint, with a_Bcm from the plant's
    body acceleration and velocity outputs. The output is the force the tool
    exerts on the environment (the paper's measured force F, positive when
    pressing), -F_environment, expressed in the task frame A (R_AW).

    .. pydrake_system::

        name: TaredWristForce
        input_ports:
        - reaction_forces
        - body_poses
        - body_spatial_velocities
        - body_spatial_accelerations
        output_ports:
        - force

    The inputs are a MultibodyPlant's outputs of the same names. force (3)
    is in frame A (zero until the plant's first step, when its sampled
    outputs are still all zero).
    Parameters (one vector), WristForceParameters: mass m (1), r_B (com, 3),
    gravity g_W (3), R_AW (9, row-major).
    """

    def __init__(self, plant, weld, tool_body, R_AW, gravity=(0.0, 0.0, -9.81)):
        super().__init__()
        self._joint = int(weld.index())
        self._body = int(tool_body.index())
        if weld.child_body().index() != tool_body.index():
            raise ValueError("the weld's child body must be the tool body")
        # Jc's orientation in B (the reaction is expressed in Jc).
        self._R_BJc = weld.frame_on_child().GetFixedPoseInBodyFrame().rotation().matrix()
        inertia = tool_body.default_spatial_inertia()
        self.DeclareNumericParameter(BasicVector(np.concatenate([
            [tool_body.default_mass()], inertia.get_com(), gravity,
            np.asarray(R_AW, float).reshape(-1)])))
        for name, port in (
                ("reaction_forces", plant.get_reaction_forces_output_port()),
                ("body_poses", plant.get_body_poses_output_port()),
                ("body_spatial_velocities", plant.get_body_spatial_velocities_output_port()),
                ("body_spatial_accelerations",
                 plant.get_body_spatial_accelerations_output_port())):
            self.DeclareAbstractInputPort(name, port.Allocate())
        self._ports = [self.get_input_port(i) for i in range(4)]
        # A function of the inputs and parameters only (not of time): kept
        # while they are unchanged.
        self.DeclareVectorOutputPort("force", 3, self._calc, prerequisites_of_calc={
            self.all_input_ports_ticket(), self.all_parameters_ticket()})

    def _calc(self, context, output):
        reactions_port, poses, velocities, accelerations = self._ports
        reactions = reactions_port.Eval(context)
        f_Jc = reactions[self._joint].translational()
        # (The weld's reaction is nonzero once the plant has stepped: check it first.)
        if not (f_Jc.any() or any(np.any(f.translational()) for f in reactions)):
            # A discrete plant's sampled outputs read zero until its first
            # step: no measurement yet, not a contact.
            output.set_value(np.zeros(3))
            return
        prm = context.get_numeric_parameter(0).value()
        m, r_B, g, R_AW = prm[_MASS], prm[_COM], prm[_GRAVITY], prm[_R_AW].reshape(3, 3)
        X_WB = poses.Eval(context)[self._body]
        V_WB = velocities.Eval(context)[self._body]
        A_WB = accelerations.Eval(context)[self._body]
        R_WB = X_WB.rotation().matrix()
        r_W = R_WB @ r_B
        w = V_WB.rotational()
        a_cm = A_WB.translational() + cross(A_WB.rotational(), r_W) + cross(w, cross(w, r_W))
        f_joint = R_WB @ self._R_BJc @ f_Jc
        f_environment = m * (a_cm - g) - f_joint
        output.set_value(-(R_AW @ f_environment))

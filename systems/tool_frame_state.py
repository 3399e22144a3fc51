"""Position and velocity of a point on a MultibodyPlant body, in a task frame."""

import numpy as np
from pydrake.common.containers import namedview
from pydrake.systems.framework import BasicVector, LeafSystem

from systems.named_vectors import axis_fields, axis_slice, field_index
from systems.tared_wrist_force import ROTATION_FIELDS, cross

ToolFrameParameters = namedview("ToolFrameParameters", axis_fields("p_BT") + ROTATION_FIELDS)
_P_BT = axis_slice(ToolFrameParameters, "p_BT")
_R_AW = slice(field_index(ToolFrameParameters, ROTATION_FIELDS[0]),
              field_index(ToolFrameParameters, ROTATION_FIELDS[-1]) + 1)


class ToolFrameState(LeafSystem):
    """[p, p'] of point T (fixed on body B at p_BT) expressed in the task
    frame A: p = R_AW p_WT, p' = R_AW v_WT, from the plant's body poses and
    velocities. What the robot's joint encoders and forward kinematics give.

    .. pydrake_system::

        name: ToolFrameState
        input_ports:
        - body_poses
        - body_spatial_velocities
        output_ports:
        - state

    The inputs are a MultibodyPlant's outputs of the same names; state (6)
    is [p, p'].
    Parameters (one vector), ToolFrameParameters: p_BT (3), R_AW (9,
    row-major).
    """

    def __init__(self, plant, body, p_BT, R_AW):
        super().__init__()
        self._body = int(body.index())
        self.DeclareNumericParameter(BasicVector(np.concatenate(
            [np.asarray(p_BT, float), np.asarray(R_AW, float).reshape(-1)])))
        self.DeclareAbstractInputPort("body_poses",
                                      plant.get_body_poses_output_port().Allocate())
        self.DeclareAbstractInputPort(
            "body_spatial_velocities",
            plant.get_body_spatial_velocities_output_port().Allocate())
        self._poses, self._velocities = self.get_input_port(0), self.get_input_port(1)
        # A function of the inputs and parameters only (not of time): kept
        # while they are unchanged.
        self.DeclareVectorOutputPort("state", 6, self._calc, prerequisites_of_calc={
            self.all_input_ports_ticket(), self.all_parameters_ticket()})

    def _calc(self, context, output):
        prm = context.get_numeric_parameter(0).value()
        p_BT, R_AW = prm[_P_BT], prm[_R_AW].reshape(3, 3)
        X_WB = self._poses.Eval(context)[self._body]
        V_WB = self._velocities.Eval(context)[self._body]
        r_W = X_WB.rotation().matrix() @ p_BT
        p_WT = X_WB.translation() + r_W
        v_WT = V_WB.translational() + cross(V_WB.rotational(), r_W)
        output.set_value(np.concatenate([R_AW @ p_WT, R_AW @ v_WT]))

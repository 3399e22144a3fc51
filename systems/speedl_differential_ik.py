"""Executes a Cartesian speed command on an arm, the way UR's speedl does:
differential inverse kinematics into joint velocity and position commands
that the arm's own joint servo tracks."""

import numpy as np
from pydrake.common.containers import namedview
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.symbolic import Variable
from pydrake.systems.framework import BasicVector, Diagram, DiagramBuilder, LeafSystem
from pydrake.systems.primitives import SymbolicVectorSystem

from systems.named_vectors import vector

SpeedlParameters = namedview("SpeedlParameters", ["hold_gain", "damping"])


def damped_pseudoinverse_solve(J, V, damping):
    """qdot minimising |J qdot - V|^2 + damping^2 |qdot|^2."""
    return J.T @ np.linalg.solve(J @ J.T + damping ** 2 * np.eye(J.shape[0]), V)


def joint_command_ramp(nq):
    """desired_state = [q_n + (t - t_n) qdot_n, qdot_n] from a held command
    [q_n, qdot_n, t_n]: the joint command integrated between speedl's
    updates. A SymbolicVectorSystem (evaluated in C++ at the plant's rate)."""
    t = Variable("t")
    q, qdot = ([Variable(f"{name}_{i}") for i in range(nq)] for name in ("q_n", "qdot_n"))
    t_n = Variable("t_n")
    return SymbolicVectorSystem(
        time=t, input=q + qdot + [t_n],
        output=[q[i] + (t - t_n) * qdot[i] for i in range(nq)] + qdot)


class SpeedlDifferentialIK(Diagram):
    """UR's speedl: `SpeedlSampler` (the differential IK, every `period`)
    and `joint_command_ramp` (the joint command between its updates, at the
    plant's rate, in C++).

    .. pydrake_system::

        name: SpeedlDifferentialIK
        input_ports:
        - velocity_command
        - robot_state
        output_ports:
        - desired_state

    The inputs are SpeedlSampler's; desired_state (2 nq) is the ramp's
    [q, qdot] joint command. Arguments: SpeedlSampler's, and sampler_type
    (SpeedlSampler or a system with its arguments and ports:
    systems.compiled's)."""

    def __init__(self, plant, model_instance, tool_frame, R_AW, q0, period, offset,
                 hold_gain=10.0, damping=1e-3, qdot0=None, translational=False,
                 sampler_type=None):
        Diagram.__init__(self)
        builder = DiagramBuilder()
        sampler = builder.AddNamedSystem("sampler", (sampler_type or SpeedlSampler)(
            plant, model_instance, tool_frame, R_AW, q0, period, offset, hold_gain, damping,
            qdot0, translational))
        ramp = builder.AddNamedSystem("ramp", joint_command_ramp(
            plant.num_positions(model_instance)))
        builder.Connect(sampler.GetOutputPort("command"), ramp.get_input_port())
        for name in ("velocity_command", "robot_state"):
            builder.ExportInput(sampler.GetInputPort(name), name)
        builder.ExportOutput(ramp.get_output_port(), "desired_state")
        builder.BuildInto(self)


class SpeedlSampler(LeafSystem):
    """Every `period` (at `offset`, the computation's latency after the
    controller), turns the task-frame velocity command into joint velocities
    by damped least squares on the tool frame's spatial Jacobian, with the
    approach axis (task z) following the command and the other five
    directions held at the start pose by a proportional correction
    (`hold_gain`, 1/s); with `translational`, all three translations follow
    the command and only the orientation is held. Joint speeds are scaled
    down together to respect the joints' velocity limits. The joint command
    is integrated between updates (by joint_command_ramp): desired q(t) =
    q_n + (t - t_n) qdot_n, desired qdot = qdot_n.

    .. pydrake_system::

        name: SpeedlSampler
        input_ports:
        - velocity_command
        - robot_state
        output_ports:
        - command

    velocity_command (3) is in the task frame; only its z component is
    executed (all three with `translational`). robot_state (2 nq) is the
    arm's measured [q, qdot]. command (2 nq + 1) is [q_n, qdot_n, t_n], the
    state.
    Parameters (one vector), SpeedlParameters: hold_gain (1), damping (1).
    Discrete state: [q_n (nq), qdot_n (nq), t_n (1)].
    The tool frame's start pose and the task frame are fixed at construction.
    A scratch plant Context evaluates the kinematics; it holds nothing
    between calls.
    """

    def __init__(self, plant, model_instance, tool_frame, R_AW, q0, period, offset,
                 hold_gain=10.0, damping=1e-3, qdot0=None, translational=False):
        super().__init__()
        self._translational = bool(translational)
        self._plant = plant
        self._instance = model_instance
        self._frame = tool_frame
        self._scratch = plant.CreateDefaultContext()
        nq = plant.num_positions(model_instance)
        self._nq = nq
        self._R_AW = np.asarray(R_AW, float)
        q0 = np.asarray(q0, float)
        plant.SetPositions(self._scratch, model_instance, q0)
        self._X_WT0 = tool_frame.CalcPoseInWorld(self._scratch)
        # The arm's columns of the plant's velocity vector (structure, fixed).
        self._columns = [plant.get_joint(j).velocity_start()
                         for j in plant.GetJointIndices(model_instance)
                         if plant.get_joint(j).num_velocities() == 1]
        self._vmax = plant.GetVelocityUpperLimits()[self._columns]
        self.DeclareNumericParameter(BasicVector(vector(
            SpeedlParameters, hold_gain=hold_gain, damping=damping)))
        # The state's parts: q_n, qdot_n and t_n.
        self._q, self._qdot, self._t = slice(0, nq), slice(nq, 2 * nq), 2 * nq
        self._command = self.DeclareVectorInputPort("velocity_command", 3)
        self._robot_state = self.DeclareVectorInputPort("robot_state", 2 * nq)
        qdot0 = np.zeros(nq) if qdot0 is None else np.asarray(qdot0, float)
        command = self.DeclareDiscreteState(np.concatenate([q0, qdot0, [0.0]]))
        self.DeclarePeriodicDiscreteUpdateEvent(period, offset, self._update)
        self.DeclareStateOutputPort("command", command)
        self._command_state = int(command)

    def _update(self, context, discrete_state):
        prm = SpeedlParameters(context.get_numeric_parameter(0).value())
        gain, damping = prm.hold_gain, prm.damping
        nq, plant = self._nq, self._plant
        x = discrete_state.value(self._command_state)
        t = context.get_time()
        q_cmd = x[self._q] + (t - x[self._t]) * x[self._qdot]
        measured = self._robot_state.Eval(context)
        plant.SetPositions(self._scratch, self._instance, measured[:nq])
        X_WT = self._frame.CalcPoseInWorld(self._scratch)
        if self._translational:  # every translation as commanded
            v_W = self._R_AW.T @ self._command.Eval(context)
        else:
            # Approach along task z as commanded; hold the rest at the start pose.
            v_A = np.array([0.0, 0.0, self._command.Eval(context)[2]])
            error_A = self._R_AW @ (self._X_WT0.translation() - X_WT.translation())
            error_A[2] = 0.0
            v_W = self._R_AW.T @ (v_A + gain * error_A)
        R_err = self._X_WT0.rotation().multiply(X_WT.rotation().inverse())
        angle_axis = R_err.ToAngleAxis()
        w_W = gain * angle_axis.angle() * angle_axis.axis()
        J = plant.CalcJacobianSpatialVelocity(
            self._scratch, JacobianWrtVariable.kV, self._frame, np.zeros(3),
            plant.world_frame(), plant.world_frame())[:, self._columns]
        qdot = damped_pseudoinverse_solve(J, np.concatenate([w_W, v_W]), damping)
        scale = np.max(np.abs(qdot) / self._vmax)
        if scale > 1.0:
            qdot = qdot / scale
        discrete_state.set_value(self._command_state, np.concatenate([q_cmd, qdot, [t]]))

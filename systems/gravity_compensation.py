"""Gravity feed-forward for an arm's joint servo."""

import numpy as np
from pydrake.systems.framework import LeafSystem


class GravityCompensation(LeafSystem):
    """Every `period`, the joint torques that hold the arm against gravity at
    its measured configuration, -tau_g(q), held until the next sample (the
    feed-forward term a robot's servo adds to its PD law).

    .. pydrake_system::

        name: GravityCompensation
        input_ports:
        - robot_state
        output_ports:
        - actuation

    robot_state (2 nq) is the arm's [q, qdot]; actuation (nq) the torques.
    Discrete state: the held torques. A scratch plant Context evaluates
    tau_g; it holds nothing between calls."""

    def __init__(self, plant, model_instance, q0, period, offset=0.0):
        super().__init__()
        self._plant, self._instance = plant, model_instance
        self._scratch = plant.CreateDefaultContext()
        nq = plant.num_positions(model_instance)
        self._robot_state = self.DeclareVectorInputPort("robot_state", 2 * nq)
        held = self.DeclareDiscreteState(self._torques(np.asarray(q0, float)))
        self.DeclarePeriodicDiscreteUpdateEvent(period, offset, self._update)
        self.DeclareStateOutputPort("actuation", held)
        self._held = int(held)

    def _torques(self, q):
        self._plant.SetPositions(self._scratch, self._instance, q)
        tau_g = self._plant.CalcGravityGeneralizedForces(self._scratch)
        return -self._plant.GetVelocitiesFromArray(self._instance, tau_g)

    def _update(self, context, discrete_state):
        nq = self._plant.num_positions(self._instance)
        q = self._robot_state.Eval(context)[:nq]
        discrete_state.set_value(self._held, self._torques(q))

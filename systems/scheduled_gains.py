"""The "estimate" gain schedule's force-branch gains (k_p2, b_sem) per axis,
recomputed only when the estimate changes."""

import numpy as np
from pydrake.systems.framework import LeafSystem


class ScheduledGains(LeafSystem):
    """(k_p2, b_sem) of systems.gain_schedule.scheduled_gains for each axis's
    estimate (k, b) and has_estimate, as HybridController's force branch
    uses them with gain_schedule "estimate".

    .. pydrake_system::

        name: ScheduledGains
        input_ports:
        - stiffness
        - damping
        - has_estimate
        output_ports:
        - gains

    stiffness (3), damping (3) and has_estimate (3) are the estimator's;
    gains (6) is [k_p2 (3), b_sem (3)]. The output depends on these inputs
    alone: the estimator holds them between its updates, so a consumer
    sampling every plant step reuses the cached gains and the schedule is
    computed once per estimator period. `gains_of(k, b, has, axis)` is the
    per-axis schedule (k, b, has floats, axis 0-2; returns (k_p2, b_sem)),
    e.g. a HybridController's `axis_gains`.
    """

    def __init__(self, gains_of):
        super().__init__()
        self._gains_of = gains_of
        self._k = self.DeclareVectorInputPort("stiffness", 3)
        self._b = self.DeclareVectorInputPort("damping", 3)
        self._has = self.DeclareVectorInputPort("has_estimate", 3)
        self.DeclareVectorOutputPort(
            "gains", 6, self._calc,
            prerequisites_of_calc={self.input_port_ticket(p.get_index())
                                   for p in (self._k, self._b, self._has)})

    def _calc(self, context, output):
        k, b, has = (p.Eval(context).tolist() for p in (self._k, self._b, self._has))
        gains = [self._gains_of(k[i], b[i], has[i], i) for i in range(3)]
        output.set_value(np.array([g[0] for g in gains] + [g[1] for g in gains]))

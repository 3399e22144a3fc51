"""The position/force switching controller with virtual semi-active damping,
eqs. (4)-(6)."""

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem


def motion_control(mass, kp1, kd, p, v, pd, vd, ad):
    """Eq. (4), motion branch, in its stable form:
    F_c = M p''_d - k_p1 (p - p_d) - k_d (p' - p'_d).
    (As printed, + k_p1 (p - p_d) + k_d p' is positive feedback.)"""
    return mass * ad - kp1 * (p - pd) - kd * (v - vd)


def force_control(fd, force, kp2, bf, lam, bv_max, p, v, pfd):
    """Eq. (4), force branch: F_c = F_d + k_p2 (F_d - F) - b_sem p', with
    b_sem = b_f + b_v (eq. 5) and b_v = min(lambda |p - p_fd|, b_v_max) (eq. 6).
    pfd None (no estimate yet) means the maximum virtual damping b_v_max."""
    bv = bv_max if pfd is None else min(lam * abs(p - pfd), bv_max)
    return fd + kp2 * (fd - force) - (bf + bv) * v


class HybridController(LeafSystem):
    """Switches on the measured force: motion control while ||F|| = 0 (the
    thresholded sensor reads zero, i.e. ||F|| <= beta), force control with
    virtual semi-active damping otherwise, on all three axes together.

    While an axis has no estimate yet, its virtual damping is b_v_max (the
    damping eq. (6) gives at the moment of contact is its largest).

    With period == 0 the control force is a direct function of the inputs,
    computed when a consumer samples it (a discrete plant samples it once a
    step: zero latency). With period > 0 it is sampled every period into the
    discrete state and held (a latency of one period).

    Input ports:
      measured_state (6): [p, p'];  measured_force (3);
      desired_state (9): [p_d, p'_d, p''_d];  desired_force (3): F_d;
      virtual_desired_position (3): p_fd;  has_estimate (3).
    Output ports:
      control_force (3): F_c;  mode (1): 0 motion control, 1 force control.
    Parameters (one vector): mass M (1), k_p1, k_d, k_p2, b_f, lambda,
      b_v_max (3 each).
    """

    def __init__(self, mass, kp1, kd, kp2, bf, lam, bv_max, period=0.0):
        super().__init__()
        if not mass > 0:
            raise ValueError("mass must be > 0")
        if not period >= 0:
            raise ValueError("period must be >= 0")
        vec = [np.broadcast_to(np.asarray(g, float), (3,)) for g in
               (kp1, kd, kp2, bf, lam, bv_max)]
        self.DeclareNumericParameter(BasicVector(np.concatenate([[mass], *vec])))
        self._state = self.DeclareVectorInputPort("measured_state", 6)
        self._force = self.DeclareVectorInputPort("measured_force", 3)
        self._desired = self.DeclareVectorInputPort("desired_state", 9)
        self._fd = self.DeclareVectorInputPort("desired_force", 3)
        self._pfd = self.DeclareVectorInputPort("virtual_desired_position", 3)
        self._has = self.DeclareVectorInputPort("has_estimate", 3)
        self.period = float(period)
        if self.period > 0:
            held = self.DeclareDiscreteState(4)
            self.DeclarePeriodicDiscreteUpdateEvent(self.period, 0.0, self._sample)
            self.DeclareVectorOutputPort(
                "control_force", 3,
                lambda c, o: o.set_value(c.get_discrete_state(0).value()[:3]),
                prerequisites_of_calc={self.discrete_state_ticket(held)})
            self.DeclareVectorOutputPort(
                "mode", 1,
                lambda c, o: o.set_value(c.get_discrete_state(0).value()[3:]),
                prerequisites_of_calc={self.discrete_state_ticket(held)})
        else:
            deps = {self.all_input_ports_ticket(), self.all_parameters_ticket()}
            self.DeclareVectorOutputPort("control_force", 3, self._calc_control_force,
                                         prerequisites_of_calc=deps)
            self.DeclareVectorOutputPort(
                "mode", 1, lambda c, o: o.SetAtIndex(0, self._control(c)[1]),
                prerequisites_of_calc=deps)

    def _calc_control_force(self, context, output):
        output.set_value(self._control(context)[0])

    def _sample(self, context, discrete_state):
        fc, mode = self._control(context)
        discrete_state.set_value(0, np.array(fc + [mode]))

    def _control(self, context):
        """(F_c, mode) from the current inputs: eq. (4)."""
        x = self._state.Eval(context).tolist()
        f = self._force.Eval(context).tolist()
        prm = context.get_numeric_parameter(0).value().tolist()
        mass = prm[0]
        if f[0] == 0.0 and f[1] == 0.0 and f[2] == 0.0:  # ||F|| = 0
            des = self._desired.Eval(context).tolist()
            return [motion_control(mass, prm[1 + i], prm[4 + i], x[i], x[3 + i],
                                   des[i], des[3 + i], des[6 + i])
                    for i in range(3)], 0.0
        fd = self._fd.Eval(context).tolist()
        pfd = self._pfd.Eval(context).tolist()
        has = self._has.Eval(context).tolist()
        return [force_control(fd[i], f[i], prm[7 + i], prm[10 + i], prm[13 + i],
                              prm[16 + i], x[i], x[3 + i],
                              pfd[i] if has[i] > 0.5 else None)
                for i in range(3)], 1.0

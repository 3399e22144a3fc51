"""The position/force switching controller with virtual semi-active damping,
eqs. (4)-(6)."""

import math

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem


def motion_control(mass, kp1, kd, p, v, pd, vd, ad):
    """Eq. (4), motion branch, in its stable form:
    F_c = M p''_d - k_p1 (p - p_d) - k_d (p' - p'_d).
    (As printed, + k_p1 (p - p_d) + k_d p' is positive feedback.)"""
    return mass * ad - kp1 * (p - pd) - kd * (v - vd)


def semi_active_damping(bf, lam, bv_max, p, pfd):
    """b_sem = b_f + b_v (eq. 5), b_v = min(lambda |p - p_fd|, b_v_max) (eq. 6).
    pfd None (no estimate yet) means the maximum virtual damping b_v_max."""
    return bf + (bv_max if pfd is None else min(lam * abs(p - pfd), bv_max))


def force_control(fd, force, kp2, b_sem, v):
    """Eq. (4), force branch: F_c = F_d + k_p2 (F_d - F) - b_sem p'."""
    return fd + kp2 * (fd - force) - b_sem * v


class HybridController(LeafSystem):
    """Switches on the sensor's contact flag: motion control while it is 0
    (the thresholded sensor reads ||F|| = 0, i.e. ||F|| <= beta), force
    control with virtual semi-active damping otherwise, on all three axes
    together.

    Fallbacks, so that the command stays finite and bounded whatever the
    sensor and the estimator report: while an axis has no estimate yet, or
    its p_fd is not finite, its virtual damping is b_v_max (the damping eq.
    (6) gives at the moment of contact is its largest); p_fd enters only
    through b_v, so an implausible one changes b_v within [0, b_v_max] and
    nothing else; a reading that is not finite (a sensor dropout) carries no
    force error: that axis's k_p2 (F_d - F) term is dropped for the sample.

    With period == 0 the control force is a direct function of the inputs,
    computed when a consumer samples it (a discrete plant samples it once a
    step: zero latency). With period > 0 the controller is sampled every
    period and also runs the experiments' speed-control mode: it integrates
    p'' = (F_c - F) / M into a velocity command held in its state (what UR's
    speedl executes), explicitly,
        v[n+1] = v[n] + T (F_c - F) / M,
    or, with implicit_damping, with the force branch's damping taken at the
    new velocity, v[n+1] = (v[n] + T (F_d + k_p2 (F_d - F) - F) / M) /
    (1 + T b_sem / M), which stays stable for any b_sem (REFERENCE.md
    section 2). The motion branch is always explicit.

    Input ports:
      measured_state (6): [p, p'];  measured_force (3);  contact (1);
      desired_state (9): [p_d, p'_d, p''_d];  desired_force (3): F_d;
      virtual_desired_position (3): p_fd;  has_estimate (3).
    Output ports:
      control_force (3): F_c;  mode (1): 0 motion control, 1 force control;
      velocity_command (3) (period > 0 only).
    Parameters (one vector): mass M (1), k_p1, k_d, k_p2, b_f, lambda,
      b_v_max (3 each), implicit_damping (1: 0 or 1).
    Discrete state (period > 0): [F_c (3), mode (1), velocity command (3)].
    """

    def __init__(self, mass, kp1, kd, kp2, bf, lam, bv_max, period=0.0,
                 implicit_damping=False, initial_velocity=(0.0, 0.0, 0.0), offset=0.0):
        super().__init__()
        if not mass > 0:
            raise ValueError("mass must be > 0")
        if not period >= 0:
            raise ValueError("period must be >= 0")
        vec = [np.broadcast_to(np.asarray(g, float), (3,)) for g in
               (kp1, kd, kp2, bf, lam, bv_max)]
        self.DeclareNumericParameter(BasicVector(np.concatenate(
            [[mass], *vec, [1.0 if implicit_damping else 0.0]])))
        self._state = self.DeclareVectorInputPort("measured_state", 6)
        self._force = self.DeclareVectorInputPort("measured_force", 3)
        self._contact = self.DeclareVectorInputPort("contact", 1)
        self._desired = self.DeclareVectorInputPort("desired_state", 9)
        self._fd = self.DeclareVectorInputPort("desired_force", 3)
        self._pfd = self.DeclareVectorInputPort("virtual_desired_position", 3)
        self._has = self.DeclareVectorInputPort("has_estimate", 3)
        self.period = float(period)
        if self.period > 0:
            held = self.DeclareDiscreteState(
                np.concatenate([np.zeros(4), np.asarray(initial_velocity, float)]))
            self.DeclarePeriodicDiscreteUpdateEvent(self.period, offset, self._sample)
            deps = {self.discrete_state_ticket(held)}
            for name, sl in (("control_force", slice(0, 3)), ("mode", slice(3, 4)),
                             ("velocity_command", slice(4, 7))):
                self.DeclareVectorOutputPort(
                    name, sl.stop - sl.start,
                    lambda c, o, sl=sl: o.set_value(c.get_discrete_state(0).value()[sl]),
                    prerequisites_of_calc=deps)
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
        fc, mode, b_sem = self._control(context)
        prm = context.get_numeric_parameter(0).value().tolist()
        mass, dt = prm[0], self.period
        fd = self._fd.Eval(context).tolist()
        # A dropout (NaN reading) carries no information: in contact no force
        # error (F = F_d), in free motion no force (what the sensor read).
        f = [fi if math.isfinite(fi) else (fd[i] if mode else 0.0)
             for i, fi in enumerate(self._force.Eval(context).tolist())]
        v = discrete_state.value(0)[4:].tolist()
        if mode and prm[19] > 0.5:  # implicit damping: b_sem acts on v[n+1]
            v = [(v[i] + dt * (fc[i] + b_sem[i] * self._state.Eval(context)[3 + i] - f[i])
                  / mass) / (1.0 + dt * b_sem[i] / mass) for i in range(3)]
        else:
            v = [v[i] + dt * (fc[i] - f[i]) / mass for i in range(3)]
        discrete_state.set_value(0, np.array(fc + [mode] + v))

    def _control(self, context):
        """(F_c, mode, b_sem) from the current inputs: eq. (4)."""
        x = self._state.Eval(context).tolist()
        prm = context.get_numeric_parameter(0).value().tolist()
        mass = prm[0]
        if not self._contact.Eval(context)[0] > 0.5:  # ||F|| = 0
            des = self._desired.Eval(context).tolist()
            return [motion_control(mass, prm[1 + i], prm[4 + i], x[i], x[3 + i],
                                   des[i], des[3 + i], des[6 + i])
                    for i in range(3)], 0.0, None
        f = self._force.Eval(context).tolist()
        fd = self._fd.Eval(context).tolist()
        pfd = self._pfd.Eval(context).tolist()
        has = self._has.Eval(context).tolist()
        b_sem = [semi_active_damping(prm[10 + i], prm[13 + i], prm[16 + i], x[i],
                                     pfd[i] if has[i] > 0.5 and math.isfinite(pfd[i])
                                     else None) for i in range(3)]
        return [force_control(fd[i], f[i] if math.isfinite(f[i]) else fd[i], prm[7 + i],
                              b_sem[i], x[3 + i]) for i in range(3)], 1.0, b_sem

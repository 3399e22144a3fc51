"""The position/force switching controller with virtual semi-active damping,
eqs. (4)-(6)."""

import functools
import math

import numpy as np
from pydrake.common.containers import namedview
from pydrake.systems.framework import BasicVector, LeafSystem

from systems.gain_schedule import MODES as SCHEDULE_MODES
from systems.gain_schedule import default_bandwidth, scheduled_gains
from systems.named_vectors import axis_fields, axis_slice, field_index, vector

GAIN_SCHEDULES = ("paper", "estimate")

# Parameter vector 0: the gains of eqs. (4)-(6).
ControllerParameters = namedview("ControllerParameters", ["mass"] + axis_fields(
    "kp1", "kd", "kp2", "bf", "lam", "bv_max") + ["implicit_damping"])
# Parameter vector 1: the gain schedule and the guarded approach.
ScheduleParameters = namedview("ScheduleParameters", [
    "damping_ratio", "target_bandwidth", "max_expected_stiffness", "schedule_period"]
    + axis_fields("max_approach_speed") + ["max_contact_speed"] + axis_fields("force_step"))
# The discrete state (period > 0): the sample's outputs.
ControllerState = namedview("ControllerState", axis_fields("control_force") + ["mode"]
                            + axis_fields("velocity_command"))

# Indices for the per-step code (systems.named_vectors); a per-axis
# quantity's _X index is its x entry's, axis i's is that + i.
_MASS = field_index(ControllerParameters, "mass")
_IMPLICIT = field_index(ControllerParameters, "implicit_damping")
_KP1_X, _KD_X, _KP2_X, _BF_X, _LAM_X, _BV_MAX_X = (
    field_index(ControllerParameters, f"{name}_x")
    for name in ("kp1", "kd", "kp2", "bf", "lam", "bv_max"))
_ZETA, _BANDWIDTH, _K_MAX, _T = (
    field_index(ScheduleParameters, name) for name in (
        "damping_ratio", "target_bandwidth", "max_expected_stiffness", "schedule_period"))
_V_MAX = axis_slice(ScheduleParameters, "max_approach_speed")
_V_CONTACT = field_index(ScheduleParameters, "max_contact_speed")
_FORCE_STEP_X = field_index(ScheduleParameters, "force_step_x")
_FC, _VELOCITY = (axis_slice(ControllerState, name)
                  for name in ("control_force", "velocity_command"))
_MODE = field_index(ControllerState, "mode")


def motion_control(mass, kp1, kd, p, v, pd, vd, ad):
    """Eq. (4), motion branch, in its stable form:
    F_c = M p''_d - k_p1 (p - p_d) - k_d (p' - p'_d).
    (As printed, + k_p1 (p - p_d) + k_d p' is positive feedback: docs/design.md,
    "The sign of eq. (4)".)"""
    return mass * ad - kp1 * (p - pd) - kd * (v - vd)


def guarded_motion_control(mass, kp1, kd, p, v, pd, vd, ad, v_max):
    """Eq. (4)'s motion branch with its speed limited to v_max. Eq. (4) is
    F_c = M p''_d - k_d (p' - v_ref) with v_ref = p'_d + (k_p1 / k_d) (p_d - p);
    while |v_ref| <= v_max it is unchanged, otherwise the branch tracks the
    clipped speed, F_c = -k_d (p' - sign(v_ref) v_max) (no feed-forward: the
    reference is not being followed)."""
    v_ref = vd + kp1 / kd * (pd - p)
    if abs(v_ref) <= v_max:
        return motion_control(mass, kp1, kd, p, v, pd, vd, ad)
    return -kd * (v - math.copysign(v_max, v_ref))


def semi_active_damping(bf, lam, bv_max, p, pfd):
    """b_sem = b_f + b_v (eq. 5), b_v = min(lambda |p - p_fd|, b_v_max) (eq. 6).
    pfd None (no estimate yet) means the maximum virtual damping b_v_max."""
    return bf + (bv_max if pfd is None else min(lam * abs(p - pfd), bv_max))


def force_control(fd, force, kp2, b_sem, v):
    """Eq. (4), force branch: F_c = F_d + k_p2 (F_d - F) - b_sem p'."""
    return fd + kp2 * (fd - force) - b_sem * v


@functools.lru_cache(maxsize=256)
def _scheduled(*args):
    """scheduled_gains, memoised: the estimate changes once per estimator
    period, the force branch runs every plant step."""
    return scheduled_gains(*args)


class HybridController(LeafSystem):
    """Switches on the sensor's contact flag: motion control while it is 0
    (the thresholded sensor reads ||F|| = 0, i.e. ||F|| <= beta), force
    control with virtual semi-active damping otherwise, on all three axes
    together.

    .. pydrake_system::

        name: HybridController
        input_ports:
        - measured_state
        - measured_force
        - contact
        - desired_state
        - desired_force
        - virtual_desired_position
        - has_estimate
        - estimate_started
        - stiffness
        - damping
        output_ports:
        - control_force
        - mode
        - velocity_command

    measured_state (6) is [p, p'], measured_force (3) the sensor's reading,
    contact (1) its flag, desired_state (9) [p_d, p'_d, p''_d],
    desired_force (3) F_d, virtual_desired_position (3) p_fd,
    has_estimate (3) and estimate_started (3) the estimator's; stiffness (3)
    and damping (3), the
    estimate (k, b), are read only with gain_schedule "estimate".
    control_force (3) is F_c, mode (1) 0 in motion control and 1 in force
    control; velocity_command (3) exists with period > 0 only.

    Fallbacks, so that the command stays finite and bounded whatever the
    sensor and the estimator report: while an axis's estimate has not
    started (estimate_started 0: p_fd means nothing yet; once started, p_fd
    is the estimator's starting point or its estimate, which eq. (6) uses),
    or its p_fd is not finite, its virtual damping is b_v_max (the damping eq.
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
    (1 + T b_sem / M): the damping alone then scales the velocity by
    1 / (1 + T b_sem / M), inside the unit circle for any b_sem >= 0, where
    the explicit step's 1 - T b_sem / M leaves it once T b_sem / M > 2
    (docs/design.md, "Sampling limits"). The motion branch is always
    explicit.

    Gain schedule (one of GAIN_SCHEDULES). With gain_schedule "paper" the
    force branch uses the fixed k_p2 and b_sem = b_f + b_v of eqs. (4)-(6).
    With "estimate" it uses, per axis, systems.gain_schedule.scheduled_gains
    of the estimator's (k, b) (the stiffness and damping inputs): k_p2 and
    b_sem (replacing b_f + b_v) placing the sampled contact loop at
    target_bandwidth with damping_ratio. Until an axis's has_estimate is 1
    (the estimator has accepted an estimate from its contact data) the gains
    assume max_expected_stiffness. With an estimate the bandwidth is also
    limited so that a step of force_step (per axis, N; typically |F_d|)
    moves the probe at most max_contact_speed (m/s; inf: off;
    gain_schedule.speed_limited_bandwidth). The loop is modelled as
    schedule_mode (one of SCHEDULE_MODES) "force" (the command is a force;
    latency 0 with period 0, else one period) or "speed" (the velocity
    command of the speed-control mode, one period of latency), sampled
    every schedule_period (with period 0 the plant's step; with period > 0
    the period). target_bandwidth 0 means gain_schedule.default_bandwidth.

    Guarded approach: max_approach_speed (per axis, inf = off) limits the
    motion branch's speed (guarded_motion_control).

    The loop runs this law evaluated in C++ (systems/symbolic_hybrid_controller.py,
    SymbolicHybridController: the same arguments and ports), tested against
    this class bit for bit.

    Parameters: vector 0 is ControllerParameters (mass M; k_p1, k_d, k_p2,
    b_f, lam (lambda) and b_v_max per axis; implicit_damping, 0 or 1);
    vector 1 is ScheduleParameters (damping ratio, target bandwidth in rad/s with the
    default resolved, max expected stiffness in N/m, schedule period in s,
    max approach speed per axis in m/s, max contact speed in m/s, force step
    per axis in N). Discrete state (period > 0): ControllerState, [F_c (3),
    mode (1), velocity command (3)].
    """

    def __init__(self, mass, kp1, kd, kp2, bf, lam, bv_max, period=0.0,
                 implicit_damping=False, initial_velocity=(0.0, 0.0, 0.0), offset=0.0,
                 gain_schedule="paper", damping_ratio=1.0, target_bandwidth=0.0,
                 max_expected_stiffness=1e6, schedule_period=None, schedule_mode=None,
                 max_approach_speed=(math.inf, math.inf, math.inf),
                 max_contact_speed=math.inf, force_step=(0.0, 0.0, 0.0)):
        super().__init__()
        if not mass > 0:
            raise ValueError("mass must be > 0")
        if not period >= 0:
            raise ValueError("period must be >= 0")
        if gain_schedule not in GAIN_SCHEDULES:
            raise ValueError(f"gain_schedule must be one of {list(GAIN_SCHEDULES)} "
                             f"(got {gain_schedule!r})")
        self.gain_schedule = gain_schedule
        self.schedule_mode = schedule_mode or ("force" if period == 0 else "speed")
        if self.schedule_mode not in SCHEDULE_MODES:
            raise ValueError(f"schedule_mode must be 'force' or 'speed' "
                             f"(got {schedule_mode!r})")
        self.schedule_latency = 0 if period == 0 else 1
        T = float(schedule_period if schedule_period is not None else period)
        implicit = bool(implicit_damping) and self.schedule_mode == "speed"
        if gain_schedule == "estimate":
            if not T > 0:
                raise ValueError("schedule_period must be > 0 (with period 0, the "
                                 "plant's step) for gain_schedule 'estimate'")
            if not damping_ratio > 0:
                raise ValueError("damping_ratio must be > 0")
            if not max_expected_stiffness > 0:
                raise ValueError("max_expected_stiffness must be > 0")
            if not target_bandwidth > 0:
                target_bandwidth = default_bandwidth(T, damping_ratio, self.schedule_mode,
                                                     self.schedule_latency, implicit)
        v_max = np.broadcast_to(np.asarray(max_approach_speed, float), (3,))
        if not np.all(v_max > 0):
            raise ValueError("max_approach_speed must be > 0 (inf: off)")
        if np.any(np.isfinite(v_max) & ~(np.broadcast_to(np.asarray(kd, float), (3,)) > 0)):
            raise ValueError("kd must be > 0 on an axis with a max_approach_speed")
        if not max_contact_speed > 0:
            raise ValueError("max_contact_speed must be > 0 (inf: off)")
        self._gains = self.DeclareNumericParameter(BasicVector(vector(
            ControllerParameters, mass=mass, kp1=kp1, kd=kd, kp2=kp2, bf=bf, lam=lam,
            bv_max=bv_max, implicit_damping=1.0 if implicit_damping else 0.0)))
        self._schedule = self.DeclareNumericParameter(BasicVector(vector(
            ScheduleParameters, damping_ratio=damping_ratio, target_bandwidth=target_bandwidth,
            max_expected_stiffness=max_expected_stiffness, schedule_period=T,
            max_approach_speed=v_max, max_contact_speed=max_contact_speed,
            force_step=np.abs(np.broadcast_to(np.asarray(force_step, float), (3,))))))
        self._state = self.DeclareVectorInputPort("measured_state", 6)
        self._force = self.DeclareVectorInputPort("measured_force", 3)
        self._contact = self.DeclareVectorInputPort("contact", 1)
        self._desired = self.DeclareVectorInputPort("desired_state", 9)
        self._fd = self.DeclareVectorInputPort("desired_force", 3)
        self._pfd = self.DeclareVectorInputPort("virtual_desired_position", 3)
        self._has = self.DeclareVectorInputPort("has_estimate", 3)
        self._started = self.DeclareVectorInputPort("estimate_started", 3)
        self._k = self.DeclareVectorInputPort("stiffness", 3)
        self._b = self.DeclareVectorInputPort("damping", 3)
        self.period = float(period)
        if self.period > 0:
            held = self.DeclareDiscreteState(vector(
                ControllerState, control_force=0.0, mode=0.0,
                velocity_command=initial_velocity))
            self.DeclarePeriodicDiscreteUpdateEvent(self.period, offset, self._sample)
            deps = {self.discrete_state_ticket(held)}
            for name, sl in (("control_force", _FC), ("mode", slice(_MODE, _MODE + 1)),
                             ("velocity_command", _VELOCITY)):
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
        prm = context.get_numeric_parameter(self._gains).value().tolist()
        mass, dt = prm[_MASS], self.period
        fd = self._fd.Eval(context).tolist()
        # A dropout (NaN reading) carries no information: in contact no force
        # error (F = F_d), in free motion no force (what the sensor read).
        f = [fi if math.isfinite(fi) else (fd[i] if mode else 0.0)
             for i, fi in enumerate(self._force.Eval(context).tolist())]
        v = discrete_state.value(0)[_VELOCITY].tolist()
        if mode and prm[_IMPLICIT] > 0.5:  # implicit damping: b_sem acts on v[n+1]
            v = [(v[i] + dt * (fc[i] + b_sem[i] * self._state.Eval(context)[3 + i] - f[i])
                  / mass) / (1.0 + dt * b_sem[i] / mass) for i in range(3)]
        else:
            v = [v[i] + dt * (fc[i] - f[i]) / mass for i in range(3)]
        discrete_state.set_value(0, np.array(fc + [mode] + v))  # ControllerState's order

    def _control(self, context):
        """(F_c, mode, b_sem) from the current inputs: eq. (4)."""
        x = self._state.Eval(context).tolist()  # [p, p']
        prm = context.get_numeric_parameter(self._gains).value().tolist()
        mass = prm[_MASS]
        if not self._contact.Eval(context)[0] > 0.5:  # ||F|| = 0
            des = self._desired.Eval(context).tolist()  # [p_d, p'_d, p''_d]
            v_max = context.get_numeric_parameter(self._schedule).value()[_V_MAX].tolist()
            return [motion_control(mass, prm[_KP1_X + i], prm[_KD_X + i], x[i], x[3 + i],
                                   des[i], des[3 + i], des[6 + i])
                    if math.isinf(v_max[i]) else
                    guarded_motion_control(mass, prm[_KP1_X + i], prm[_KD_X + i], x[i],
                                           x[3 + i], des[i], des[3 + i], des[6 + i], v_max[i])
                    for i in range(3)], 0.0, None
        f = self._force.Eval(context).tolist()
        fd = self._fd.Eval(context).tolist()
        if self.gain_schedule == "estimate":
            return self._scheduled_force(context, x, f, fd, mass, prm[_IMPLICIT] > 0.5)
        pfd = self._pfd.Eval(context).tolist()
        started = self._started.Eval(context).tolist()
        b_sem = [semi_active_damping(prm[_BF_X + i], prm[_LAM_X + i], prm[_BV_MAX_X + i],
                                     x[i], pfd[i] if started[i] > 0.5 and math.isfinite(pfd[i])
                                     else None) for i in range(3)]
        return [force_control(fd[i], f[i] if math.isfinite(f[i]) else fd[i],
                              prm[_KP2_X + i], b_sem[i], x[3 + i]) for i in range(3)], \
            1.0, b_sem

    def _scheduled_force(self, context, x, f, fd, mass, implicit):
        """The force branch with gain_schedule "estimate": eq. (4) with k_p2 and
        b_sem from scheduled_gains of the estimate (k, b); x is [p, p']."""
        prm = context.get_numeric_parameter(self._schedule).value().tolist()
        k, b = self._k.Eval(context).tolist(), self._b.Eval(context).tolist()
        has = self._has.Eval(context).tolist()
        gains = [self.axis_gains(prm, mass, implicit, k[i], b[i], has[i], i) for i in range(3)]
        return [force_control(fd[i], f[i] if math.isfinite(f[i]) else fd[i], gains[i][0],
                              gains[i][1], x[3 + i]) for i in range(3)], 1.0, \
            [g[1] for g in gains]

    def axis_gains(self, schedule, mass, implicit, k, b, has, axis):
        """Axis `axis`'s (k_p2, b_sem) with gain_schedule "estimate":
        scheduled_gains of the estimate (k, b), has_estimate `has`, under the
        ScheduleParameters `schedule` (a list), the mass and implicit_damping
        (a bool)."""
        return _scheduled(float(k), float(b), has > 0.5, schedule[_K_MAX], mass, schedule[_T],
                          schedule[_ZETA], schedule[_BANDWIDTH], self.schedule_mode,
                          self.schedule_latency, implicit, schedule[_FORCE_STEP_X + axis],
                          schedule[_V_CONTACT])

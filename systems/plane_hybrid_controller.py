"""The paper's position/force switching controller (eqs. 4-6) in the frame of
an estimated surface: the force branch along the estimated normal, position
and velocity control in the estimated tangent plane."""

import math

import numpy as np
from pydrake.systems.framework import LeafSystem

from systems.gain_schedule import MODES as SCHEDULE_MODES
from systems.gain_schedule import default_bandwidth
from systems.hybrid_controller import (GAIN_SCHEDULES, _scheduled, force_control, motion_control,
                                       semi_active_damping)


class PlaneHybridController(LeafSystem):
    """Motion control in world while the sensor reads zero; in contact, with
    n the estimated unit normal (out of the surface) and e = -n the pressing
    direction:

        F_c = e F_c,n + P [M p''_d - k_p1 (p - p_d) - k_d (p' - p'_d) + F]

    with P = I - n n' the estimated tangent plane's projector and

        F_c,n = F_d + k_p2 (F_d - e.F) - b_sem e.p'              (eq. 4)
        b_sem = b_f + min(lambda |e.(p - p_fd)|, b_v_max)       (eqs. 5, 6)

    F_d = |desired_force| the desired normal force, F the reading (the force
    the tool exerts on the surface). The tangential reading P F is fed
    forward: it cancels the friction the surface returns, which the PD would
    otherwise meet as a steady error mu F_n / k_p1.

    .. pydrake_system::

        name: PlaneHybridController
        input_ports:
        - measured_state
        - measured_force
        - contact
        - desired_state
        - desired_force
        - surface_normal
        - virtual_desired_position
        - estimate_started
        output_ports:
        - control_force
        - mode
        - velocity_command

    measured_state (6) [p, p'], measured_force (3), contact (1) the sensor's
    flag, desired_state (9) [p_d, p'_d, p''_d] (world; in contact its
    tangential part is tracked), desired_force (3) (its norm is F_d),
    surface_normal (3), virtual_desired_position (3) and estimate_started
    (3) the estimator's. control_force (3) is F_c (world), mode (1) 0 in
    motion control, 1 in force control. With period 0 (like HybridController's)
    the output is a direct function of the inputs (sampled by the plant every
    step), and there is no velocity_command.

    With period > 0, the speed-control mode of the UR10 (UR's speedl): sampled
    every period from `offset`, it integrates p'' = (F_c - F) / M into the
    velocity command velocity_command (3), held in its state, explicitly,
    v[n+1] = v[n] + T (F_c - F) / M, or with implicit_damping the force
    branch's damping taken at the new velocity along the normal,
    e.v[n+1] = (e.v[n] + T (F_d + k_p2 (F_d - e.F) - e.F) / M) / (1 + T b_sem / M),
    as HybridController does per axis; the tangential part P v[n+1] =
    P v[n] + T P (motion) / M (the fed-forward reading cancels P F). A reading
    that is not finite counts as F_d along e in contact, a component that is
    not finite as zero in free motion. control_force and mode are then the
    sampled values. Discrete state (period > 0): [F_c (3), mode (1),
    velocity command (3)], starting at initial_velocity. Before the estimate
    has started (or with a p_fd that is not finite) b_v is b_v_max; a reading that is not finite carries no force
    error and no feed-forward.
    Parameters (numbers, attributes): mass, kp1, kd (the motion and the
    tangential loop), kp2, bf, lam, bv_max (the force branch); period,
    implicit_damping, initial_velocity, offset (the speed mode).

    Gain schedule (HybridController's, along the normal): with gain_schedule
    "estimate" the force branch's k_p2 and b_sem (replacing b_f + b_v) are
    systems.gain_schedule.scheduled_gains of the estimate (k, b) along the
    normal, read from three more input ports, has_estimate, stiffness and
    damping (3 each, the plane estimator's; their first entries), placing the
    sampled contact loop at target_bandwidth with damping_ratio (0: the
    default bandwidth), the gains assuming max_expected_stiffness until
    has_estimate; with an estimate the bandwidth is limited so that a step of
    force_step (N) moves the probe at most max_contact_speed (m/s). The loop
    is modelled as schedule_mode ("force" or "speed") sampled every
    schedule_period (default: period) with one period of latency when
    period > 0.
    """

    def __init__(self, mass, kp1, kd, kp2, bf, lam, bv_max, period=0.0,
                 implicit_damping=False, initial_velocity=(0.0, 0.0, 0.0), offset=0.0,
                 gain_schedule="paper", damping_ratio=1.0, target_bandwidth=0.0,
                 max_expected_stiffness=1e6, schedule_period=None, schedule_mode=None,
                 max_contact_speed=math.inf, force_step=0.0):
        super().__init__()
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
        self.schedule_period = float(schedule_period if schedule_period is not None
                                     else period)
        self.schedule_implicit = bool(implicit_damping) and self.schedule_mode == "speed"
        if gain_schedule == "estimate":
            if not self.schedule_period > 0:
                raise ValueError("schedule_period must be > 0 for gain_schedule 'estimate'")
            if not (damping_ratio > 0 and max_expected_stiffness > 0
                    and max_contact_speed > 0):
                raise ValueError("damping_ratio, max_expected_stiffness and "
                                 "max_contact_speed must be > 0")
            if not target_bandwidth > 0:
                target_bandwidth = default_bandwidth(
                    self.schedule_period, damping_ratio, self.schedule_mode,
                    self.schedule_latency, self.schedule_implicit)
        self.damping_ratio, self.target_bandwidth = float(damping_ratio), \
            float(target_bandwidth)
        self.max_expected_stiffness = float(max_expected_stiffness)
        self.max_contact_speed, self.force_step = float(max_contact_speed), \
            abs(float(force_step))
        self.period, self.implicit_damping = float(period), bool(implicit_damping)
        if not mass > 0:
            raise ValueError("mass must be > 0")
        self.mass, self.kp1, self.kd = float(mass), float(kp1), float(kd)
        self.kp2, self.bf, self.lam, self.bv_max = float(kp2), float(bf), float(lam), \
            float(bv_max)
        self._state = self.DeclareVectorInputPort("measured_state", 6)
        self._force = self.DeclareVectorInputPort("measured_force", 3)
        self._contact = self.DeclareVectorInputPort("contact", 1)
        self._desired = self.DeclareVectorInputPort("desired_state", 9)
        self._fd = self.DeclareVectorInputPort("desired_force", 3)
        self._normal = self.DeclareVectorInputPort("surface_normal", 3)
        self._pfd = self.DeclareVectorInputPort("virtual_desired_position", 3)
        self._started = self.DeclareVectorInputPort("estimate_started", 3)
        if gain_schedule == "estimate":
            self._has = self.DeclareVectorInputPort("has_estimate", 3)
            self._k = self.DeclareVectorInputPort("stiffness", 3)
            self._b = self.DeclareVectorInputPort("damping", 3)
        if self.period > 0:
            held = self.DeclareDiscreteState(np.concatenate(
                [np.zeros(4), np.asarray(initial_velocity, float)]))
            self.DeclarePeriodicDiscreteUpdateEvent(self.period, offset, self._sample)
            deps = {self.discrete_state_ticket(held)}
            for name, sl in (("control_force", slice(0, 3)), ("mode", slice(3, 4)),
                             ("velocity_command", slice(4, 7))):
                self.DeclareVectorOutputPort(
                    name, sl.stop - sl.start,
                    lambda c, o, sl=sl: o.set_value(c.get_discrete_state(0).value()[sl]),
                    prerequisites_of_calc=deps)
            return
        deps = {self.all_input_ports_ticket()}
        self.DeclareVectorOutputPort("control_force", 3,
                                     lambda c, o: o.set_value(self.control(c)[0]),
                                     prerequisites_of_calc=deps)
        self.DeclareVectorOutputPort("mode", 1,
                                     lambda c, o: o.SetAtIndex(0, self.control(c)[1]),
                                     prerequisites_of_calc=deps)

    def _sample(self, context, discrete_state):
        """The speed mode's step: F_c, the mode and the new velocity command."""
        fc, mode, terms = self.control(context, terms=True)
        m, dt = self.mass, self.period
        v = discrete_state.value(0)[4:7].copy()
        f = self._force.Eval(context)
        if not mode:
            v = v + dt * (np.asarray(fc) - np.nan_to_num(f, nan=0.0)) / m
        else:
            n, b_sem, fd = terms
            f = f if np.all(np.isfinite(f)) else -n * fd  # no force error
            e = -n
            tangent = np.asarray(fc) - np.asarray(f)
            tangent = tangent - n * (n @ tangent)
            if self.implicit_damping:  # b_sem acts on the new velocity along e
                speed = self._state.Eval(context)[3:]
                ve = (e @ v + dt * (e @ fc + b_sem * (e @ speed) - e @ f) / m) / \
                    (1.0 + dt * b_sem / m)
            else:
                ve = e @ v + dt * (e @ fc - e @ f) / m
            v = e * ve + (v - n * (n @ v)) + dt * tangent / m
        discrete_state.set_value(0, np.concatenate([fc, [mode], v]))

    def control(self, context, terms=False):
        """(F_c, mode) from the current inputs (plain floats: this runs
        every plant step); with `terms`, also (n, b_sem, F_d) in contact
        (None in free motion) as a third entry."""
        x = self._state.Eval(context).tolist()
        des = self._desired.Eval(context).tolist()
        m, kp1, kd = self.mass, self.kp1, self.kd
        # Eq. (4)'s motion branch per axis: M p''_d - k_p1 (p - p_d) - k_d (p' - p'_d).
        motion = [motion_control(m, kp1, kd, x[i], x[3 + i], des[i], des[3 + i], des[6 + i])
                  for i in range(3)]
        if not self._contact.Eval(context)[0] > 0.5:
            return (motion, 0.0, None) if terms else (motion, 0.0)
        n = self._normal.Eval(context).tolist()
        size = math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2])
        n = [c / size for c in n]
        f = self._force.Eval(context).tolist()
        finite = all(map(math.isfinite, f))
        fd = self._fd.Eval(context).tolist()
        fd = math.sqrt(fd[0] * fd[0] + fd[1] * fd[1] + fd[2] * fd[2])
        pfd = self._pfd.Eval(context).tolist()
        known = self._started.Eval(context)[0] > 0.5 and all(map(math.isfinite, pfd))

        def into(a):  # e.a, e = -n
            return -(n[0] * a[0] + n[1] * a[1] + n[2] * a[2])
        kp2 = self.kp2
        if self.gain_schedule == "estimate":
            kp2, b_sem = self.scheduled_gains(context)
        else:
            b_sem = semi_active_damping(self.bf, self.lam, self.bv_max, into(x[:3]),
                                        into(pfd) if known else None)
        fn = force_control(fd, into(f) if finite else fd, kp2, b_sem, into(x[3:]))
        if finite:
            motion = [motion[i] + f[i] for i in range(3)]  # the tangential reading fed forward
        along = -into(motion)  # n.(motion)
        fc = [-n[i] * fn + motion[i] - along * n[i] for i in range(3)]
        if terms:
            return fc, 1.0, (np.array(n), b_sem, fd)
        return fc, 1.0

    def scheduled_gains(self, context) -> tuple[float, float]:
        """(k_p2, b_sem) of gain_schedule "estimate" from the estimate (k, b)
        along the normal."""
        k, b = self._k.Eval(context)[0], self._b.Eval(context)[0]
        return _scheduled(float(k), float(b), self._has.Eval(context)[0] > 0.5,
                          self.max_expected_stiffness, self.mass, self.schedule_period,
                          self.damping_ratio, self.target_bandwidth, self.schedule_mode,
                          self.schedule_latency, self.schedule_implicit, self.force_step,
                          self.max_contact_speed)


def raster_path(line_length, lines, spacing) -> list:
    """The waypoints (in the slide's plane coordinates [along t, along w])
    of a raster of `lines` lines of line_length, alternately forth and back,
    each next line `spacing` further along w, from [0, 0]."""
    points = [(0.0, 0.0)]
    for i in range(lines):
        a_end = line_length if i % 2 == 0 else 0.0
        points.append((a_end, i * spacing))
        if i + 1 < lines:
            points.append((a_end, (i + 1) * spacing))
    return points


class SurfaceSlideReference(LeafSystem):
    """The task's desired motion: approach along `approach_velocity` from
    `start`; from the first contact sample hold the position there (the
    anchor) for `settle_time`, then slide along `path` at `slide_speed` in
    the estimated tangent plane, and hold its end (with `hold_end` the end
    point is latched at the first sample past it, and the normal read no
    more).

    The path is a polyline of waypoints [a, c] from [0, 0] in the tangent
    plane's coordinates: a along t = P d / |P d|, the estimated plane's
    direction nearest `slide_direction` (P = I - n n', n the estimated
    normal, read live), c along w = n x t. The default path is one line,
    [[0, 0], [slide_distance, 0]]; raster_path gives a raster.

    .. pydrake_system::

        name: SurfaceSlideReference
        input_ports:
        - contact
        - measured_state
        - surface_normal
        output_ports:
        - desired_state
        - desired_force
        - path_progress

    contact (1), measured_state (6), surface_normal (3); desired_state (9)
    [p_d, p'_d, p''_d] (world): before contact start + approach_velocity t;
    after it anchor + a(s) t + c(s) w with s = clip(slide_speed (t - t_c -
    settle_time), 0, L) the distance along the path (L its length) and
    [a(s), c(s)] the path's point there, p'_d = slide_speed times the
    path's direction while s is inside (0, L), p''_d = 0. path_progress (1)
    is s (0 before the slide). desired_force (3) is `desired_force`, F_d,
    modulated over the slide by |F_d| + force_amplitude sin(2 pi
    force_frequency (t - t_c - settle_time)) along F_d, over the whole
    periods that cover the slide (unmodulated before it and after them).
    Discrete state [detected, t_c, anchor (3)], with `hold_end` also
    [ended, end (3)], sampled every `period`.
    """

    def __init__(self, start, approach_velocity, settle_time, slide_direction, slide_distance,
                 slide_speed, period, hold_end=False, path=None, desired_force=(0.0, 0.0, 0.0),
                 force_amplitude=0.0, force_frequency=1.0):
        super().__init__()
        if not (period > 0 and settle_time >= 0 and slide_distance >= 0 and slide_speed > 0):
            raise ValueError("need period, slide_speed > 0 and settle_time, slide_distance "
                             ">= 0")
        if not (force_amplitude >= 0 and force_frequency > 0):
            raise ValueError("need force_amplitude >= 0 and force_frequency > 0")
        self.start = np.asarray(start, float)
        self.approach_velocity = np.asarray(approach_velocity, float)
        self.settle_time = float(settle_time)
        self.slide_speed = float(slide_speed)
        self.slide_direction = np.asarray(slide_direction, float)
        self.hold_end = bool(hold_end)
        points = np.asarray(path if path is not None else [(0.0, 0.0), (slide_distance, 0.0)],
                            float)
        if not (points.ndim == 2 and points.shape[1] == 2 and len(points) >= 2
                and np.all(points[0] == 0.0)):
            raise ValueError("path must be two or more waypoints [a, c] from [0, 0]")
        self.path = points
        self._legs = np.diff(points, axis=0)
        self._leg_lengths = np.linalg.norm(self._legs, axis=1)
        self._leg_starts = np.concatenate([[0.0], np.cumsum(self._leg_lengths)])
        self.slide_distance = float(self._leg_starts[-1])  # L, the path's length
        self.desired_force = np.asarray(desired_force, float)
        self.force_amplitude, self.force_frequency = float(force_amplitude), \
            float(force_frequency)
        # The modulation covers the slide with whole periods.
        self.modulation_time = math.ceil(
            self.slide_distance / self.slide_speed * self.force_frequency - 1e-9) \
            / self.force_frequency
        self._contact = self.DeclareVectorInputPort("contact", 1)
        self._state = self.DeclareVectorInputPort("measured_state", 6)
        self._normal = self.DeclareVectorInputPort("surface_normal", 3)
        self._latch = self.DeclareDiscreteState(np.zeros(9 if self.hold_end else 5))
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._update)
        timed = {self.time_ticket(), self.discrete_state_ticket(self._latch)}
        self.DeclareVectorOutputPort(
            "desired_state", 9, self._calc,
            prerequisites_of_calc=timed | {self.input_port_ticket(self._normal.get_index())})
        self.DeclareVectorOutputPort("desired_force", 3, self._calc_force,
                                     prerequisites_of_calc=timed)
        self.DeclareVectorOutputPort(
            "path_progress", 1, lambda c, o: o.SetAtIndex(0, self._progress(c)[0]),
            prerequisites_of_calc=timed)

    def _update(self, context, discrete_state):
        latch = context.get_discrete_state(self._latch).value()
        if latch[0] == 0.0 and self._contact.Eval(context)[0] > 0.5:
            p = self._state.Eval(context)[:3]
            discrete_state.set_value(self._latch, np.concatenate(
                [[1.0, context.get_time()], p, latch[5:]]))
        elif self.hold_end and latch[0] != 0.0 and latch[5] == 0.0 and self.slide_speed * (
                context.get_time() - latch[1] - self.settle_time) >= self.slide_distance:
            end = latch[2:5] + self.frame(self._normal.Eval(context)) @ self.path[-1]
            discrete_state.set_value(self._latch, np.concatenate([latch[:5], [1.0], end]))

    def tangent(self, normal):
        """The slide direction in the plane of `normal`."""
        n = normal / np.linalg.norm(normal)
        d = self.slide_direction - n * (n @ self.slide_direction)
        return d / np.linalg.norm(d)

    def frame(self, normal):
        """[t, w] (3 x 2): the path's axes in the plane of `normal`."""
        n = normal / np.linalg.norm(normal)
        t = self.tangent(n)
        return np.column_stack([t, np.cross(n, t)])

    def point(self, s):
        """The path's point [a, c] at distance s along it and the unit
        direction of the leg there (the last leg's at its end)."""
        i = int(np.clip(np.searchsorted(self._leg_starts, s, side="right") - 1, 0,
                        len(self._legs) - 1))
        direction = self._legs[i] / self._leg_lengths[i] if self._leg_lengths[i] > 0 \
            else np.zeros(2)
        return self.path[i] + (s - self._leg_starts[i]) * direction, direction

    def _progress(self, context):
        """(s, the time since the slide's start; None before contact)."""
        latch = context.get_discrete_state(self._latch).value()
        if latch[0] == 0.0:
            return 0.0, None
        since = context.get_time() - latch[1] - self.settle_time
        return min(max(self.slide_speed * since, 0.0), self.slide_distance), since

    def _calc(self, context, output):
        t = context.get_time()
        latch = context.get_discrete_state(self._latch).value()
        if latch[0] == 0.0:
            output.set_value(np.concatenate([self.start + self.approach_velocity * t,
                                             self.approach_velocity, np.zeros(3)]))
            return
        if self.hold_end and latch[5] != 0.0:
            output.set_value(np.concatenate([latch[6:], np.zeros(6)]))
            return
        axes = self.frame(self._normal.Eval(context))
        s, since = self._progress(context)
        travel = self.slide_speed * since
        where, direction = self.point(s)
        speed = self.slide_speed if 0.0 < travel < self.slide_distance else 0.0
        output.set_value(np.concatenate([latch[2:5] + axes @ where, speed * (axes @ direction),
                                         np.zeros(3)]))

    def _calc_force(self, context, output):
        _, since = self._progress(context)
        fd = self.desired_force
        if self.force_amplitude > 0.0 and since is not None and \
                0.0 <= since < self.modulation_time:
            size = np.linalg.norm(fd)
            fd = fd * (1.0 + self.force_amplitude / size
                       * math.sin(2.0 * math.pi * self.force_frequency * since))
        output.set_value(fd)

"""What the loop's controllers derive from a scenario's controller section:
the sampled loop the gain schedule is designed for, the guarded approach's
speeds, the UR10's approach speed, and the hybrid controller's schedule
keywords (systems/gain_schedule.py, systems/hybrid_controller.py)."""

import math

from systems import gain_schedule as gs


def schedule_model(s) -> tuple[float, str, int, bool]:
    """(T, mode, latency, implicit) of the sampled contact loop the gain
    schedule is designed for: period 0 is the plant's step, a force command
    with no latency; period > 0 is one period of latency, on the UR10 the
    speed-control mode's velocity command."""
    c = s.controller
    if c.period > 0:
        return (c.period, s.station.command, 1,
                bool(c.implicit_damping))
    return s.station.time_step, "force", 0, False


def max_target_bandwidth(s) -> float:
    """The largest controller.target_bandwidth the schedule takes: a
    stability margin under the sampled loop's largest bandwidth."""
    period, mode, latency, implicit = schedule_model(s)
    return gs.STABILITY_MARGIN * gs.max_bandwidth(period, s.controller.damping_ratio, mode,
                                                  latency, implicit)


def guarded_approach_speeds(s) -> list[float]:
    """Per axis, the approach speed that keeps the impact bound
    beta + k_max v (T + latency + t_b) at most (1 - margin) F_d (inf where
    F_d = 0: no contact is sought); T is the slower of the sensor's and the
    schedule's sampling periods, the latency one controller period when
    period > 0, t_b the braking time of the loop before an estimate (with
    gain_schedule "paper" 0: the bound at the first reading)."""
    c = s.controller
    period, mode, latency, implicit = schedule_model(s)
    T = max(period, s.sensor.period)
    braking = 0.0
    if c.gain_schedule == "estimate":
        w = c.target_bandwidth or gs.default_bandwidth(period, c.damping_ratio, mode,
                                                       latency, implicit)
        braking = gs.braking_time(gs.pre_estimate_bandwidth(
            w, c.max_expected_stiffness, c.mass), c.damping_ratio)
    return [gs.guarded_approach_speed(fd, s.sensor.threshold, c.max_expected_stiffness, T,
                                      latency * period, c.guarded_approach_margin, braking)
            if fd > 0 else math.inf for fd in c.desired_force]


def approach_speed(s) -> float:
    """The UR10's free-motion speed toward the surface: its task's (a
    `!Straight` approach's speed, or a `!PressAndSlide`'s approach_speed),
    limited with the guarded approach to what keeps the impact bound below
    F_d (guarded_approach_speeds)."""
    speed = s.task.approach_speed
    if s.controller.guarded_approach:
        return min(speed, guarded_approach_speeds(s)[2])
    return speed


def schedule_options(s) -> dict:
    """The hybrid controller's gain-schedule and guarded-approach keywords from the
    scenario's controller section (the schedule's sampled loop from
    schedule_model; the guarded approach limits the motion branch's speed on
    the point mass; the UR10's approach speed is its own field)."""
    cc = s.controller
    period, mode, _, _ = schedule_model(s)
    guarded = cc.guarded_approach and s.station.command == "force"
    return dict(gain_schedule=cc.gain_schedule, damping_ratio=cc.damping_ratio,
                target_bandwidth=cc.target_bandwidth,
                max_expected_stiffness=cc.max_expected_stiffness, schedule_period=period,
                schedule_mode=mode, max_approach_speed=guarded_approach_speeds(s)
                if guarded else [float("inf")] * 3, max_contact_speed=cc.max_contact_speed,
                force_step=cc.desired_force)

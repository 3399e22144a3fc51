"""HybridController's law, eqs. (4)-(6), as Drake symbolic expressions
evaluated in C++ every step."""

import math

import numpy as np
from pydrake.symbolic import Variable, if_then_else, logical_and
from pydrake.symbolic import abs as sym_abs
from pydrake.symbolic import min as sym_min
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import (ConstantVectorSource, Demultiplexer, Multiplexer,
                                        SymbolicVectorSystem)

from systems.hybrid_controller import (_BF_X, _BV_MAX_X, _IMPLICIT, _KD_X, _KP1_X, _KP2_X,
                                       _LAM_X, _MASS, _V_MAX, HybridController,
                                       force_control, motion_control)
from systems.named_vectors import AXES
from systems.scheduled_gains import ScheduledGains

# The input ports, in HybridController's order, and their sizes.
INPUTS = (("measured_state", 6), ("measured_force", 3), ("contact", 1),
          ("desired_state", 9), ("desired_force", 3), ("virtual_desired_position", 3),
          ("has_estimate", 3), ("estimate_started", 3), ("stiffness", 3), ("damping", 3))
OUTPUTS = (("control_force", 3), ("mode", 1), ("velocity_command", 3))
# The per-axis gains' slices in ControllerParameters.
_KP1, _KD, _KP2, _BF, _LAM, _BV_MAX = (slice(x, x + 3) for x in (
    _KP1_X, _KD_X, _KP2_X, _BF_X, _LAM_X, _BV_MAX_X))


def is_finite(x):
    """The formula -inf < x < inf (false for NaN)."""
    return logical_and(x > -math.inf, x < math.inf)


def symbolic_guarded_motion_control(mass, kp1, kd, p, v, pd, vd, ad, v_max):
    """hybrid_controller.guarded_motion_control as an expression, off
    (motion_control) while v_max is inf:
    v_ref = p'_d + (k_p1 / k_d) (p_d - p); while |v_ref| <= v_max eq. (4),
    else F_c = -k_d (p' - sign(v_ref) v_max)."""
    free = motion_control(mass, kp1, kd, p, v, pd, vd, ad)
    v_ref = vd + kp1 / kd * (pd - p)
    clipped = -kd * (v - if_then_else(v_ref < 0.0, -v_max, v_max))
    return if_then_else(v_max == math.inf, free,
                        if_then_else(sym_abs(v_ref) <= v_max, free, clipped))


def symbolic_semi_active_damping(bf, lam, bv_max, p, pfd, started):
    """hybrid_controller.semi_active_damping as an expression:
    b_sem = b_f + min(lambda |p - p_fd|, b_v_max) (eqs. 5, 6) once the estimate
    has started and p_fd is finite, else b_f + b_v_max."""
    return if_then_else(logical_and(started > 0.5, is_finite(pfd)),
                        bf + sym_min(lam * sym_abs(p - pfd), bv_max), bf + bv_max)


def _axes(name):
    return [Variable(f"{name}_{axis}") for axis in AXES]


class SymbolicHybridController(Diagram):
    """HybridController (systems/hybrid_controller.py, the reference it is
    tested against bit for bit) with its per-step law evaluated in C++:
    the same constructor arguments, ports, gains and fallbacks.

    .. pydrake_system::

        name: SymbolicHybridController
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

    Inside: `law`, a SymbolicVectorSystem of eq. (4)-(6) on all the inputs
    (multiplexed) and the gains (a ConstantVectorSource, `gains`, holding
    HybridController's ControllerParameters, the max approach speeds and
    the period), output [F_c (3), mode (1), b_sem (3)]. With gain_schedule
    "estimate" a ScheduledGains system (Python, its output a function of
    the estimate alone, so computed once per estimator period) feeds the
    law k_p2 and b_sem. With period > 0, `speedl`, a SymbolicVectorSystem
    with discrete state [F_c (3), mode (1), v (3), started (1)] sampled
    every period, holds the law's output and integrates the velocity
    command (explicit or implicit damping, HybridController's equations);
    `started` is 0 until the first sample, while v reads initial_velocity.

    The expressions are built so that Drake evaluates them in the reference's
    order of operations (every gain a variable, no constant folded; sums of
    three terms ordered by the variables' creation order), which the tests
    check on random inputs and on recorded runs. A nonzero offset is not
    supported (SymbolicVectorSystem samples from t = 0)."""

    def __init__(self, **options):
        Diagram.__init__(self)
        reference = HybridController(**options)
        if options.get("offset", 0.0) != 0.0:
            raise ValueError("offset: must be 0 for SymbolicHybridController "
                             f"(got {options['offset']!r})")
        context = reference.CreateDefaultContext()
        prm = context.get_numeric_parameter(0).value().copy()
        schedule = context.get_numeric_parameter(1).value().copy()
        self.period, self.gain_schedule = reference.period, reference.gain_schedule
        estimate = self.gain_schedule == "estimate"

        # Variables in this order (the sums' evaluation order depends on it):
        # the gains, the scheduled gains, then the inputs.
        mass = Variable("mass")
        kp1, kd, kp2, bf, lam, bv_max = (_axes(n) for n in (
            "kp1", "kd", "kp2", "bf", "lam", "bv_max"))
        v_max = _axes("max_approach_speed")
        scheduled_kp2, scheduled_b = _axes("scheduled_kp2"), _axes("scheduled_b_sem")
        p, v = _axes("p"), _axes("v")
        f, contact = _axes("F"), Variable("contact")
        pd, vd, ad = _axes("p_d"), _axes("v_d"), _axes("a_d")
        fd, pfd, started = _axes("F_d"), _axes("p_fd"), _axes("started")
        # The law's inputs by port; the schedule's own (has_estimate,
        # stiffness, damping) feed ScheduledGains.
        port_vars = {"measured_state": p + v, "measured_force": f, "contact": [contact],
                     "desired_state": pd + vd + ad, "desired_force": fd}
        if not estimate:
            port_vars.update(virtual_desired_position=pfd, estimate_started=started)

        in_contact = contact > 0.5
        fc, b_sem = [], []
        for i in range(3):
            motion = symbolic_guarded_motion_control(mass, kp1[i], kd[i], p[i], v[i], pd[i],
                                                     vd[i], ad[i], v_max[i])
            # A reading that is not finite carries no force error.
            reading = if_then_else(is_finite(f[i]), f[i], fd[i])
            if estimate:
                gain, damping = scheduled_kp2[i], scheduled_b[i]
            else:
                gain = kp2[i]
                damping = symbolic_semi_active_damping(bf[i], lam[i], bv_max[i], p[i],
                                                       pfd[i], started[i])
            fc.append(if_then_else(in_contact, force_control(fd[i], reading, gain, damping,
                                                             v[i]), motion))
            b_sem.append(if_then_else(in_contact, damping, 0.0))
        gain_vars, gain_values = [mass, *kp1, *kd], [prm[_MASS], *prm[_KP1], *prm[_KD]]
        if not estimate:
            gain_vars += kp2 + bf + lam + bv_max
            gain_values += [*prm[_KP2], *prm[_BF], *prm[_LAM], *prm[_BV_MAX]]
        gain_vars, gain_values = gain_vars + v_max, gain_values + list(schedule[_V_MAX])
        builder = DiagramBuilder()
        law = builder.AddNamedSystem("law", SymbolicVectorSystem(
            input=gain_vars + (scheduled_kp2 + scheduled_b if estimate else [])
            + [x for xs in port_vars.values() for x in xs],
            output=fc + [if_then_else(in_contact, 1.0, 0.0)]
            + (b_sem if self.period > 0 else [])))
        gains = builder.AddNamedSystem("gains", ConstantVectorSource(np.array(gain_values)))
        sources = [gains.get_output_port()]
        if estimate:
            scheduler = builder.AddNamedSystem("scheduled_gains", ScheduledGains(
                lambda k, b, has, axis: reference.axis_gains(
                    schedule.tolist(), prm[_MASS], bool(prm[_IMPLICIT] > 0.5), k, b, has,
                    axis)))
            sources.append(scheduler.GetOutputPort("gains"))
        mux = builder.AddNamedSystem("inputs", Multiplexer(
            [port.size() for port in sources] + [len(xs) for xs in port_vars.values()]))
        for j, port in enumerate(sources):
            builder.Connect(port, mux.get_input_port(j))
        for j, name in enumerate(port_vars):
            builder.ExportInput(mux.get_input_port(len(sources) + j), name)
        builder.Connect(mux.get_output_port(), law.get_input_port())
        # The ports the law does not read go to the schedule or, unread, to
        # a multiplexer nothing evaluates.
        rest = [(name, n) for name, n in INPUTS if name not in port_vars]
        unread = builder.AddNamedSystem("unread_inputs", Multiplexer([n for _, n in rest]))
        for j, (name, _) in enumerate(rest):
            builder.ExportInput(unread.get_input_port(j), name)
            if estimate and name in ("stiffness", "damping", "has_estimate"):
                builder.ConnectInput(name, scheduler.GetInputPort(name))
        outputs = OUTPUTS if self.period > 0 else OUTPUTS[:2]
        held = self._add_speedl(builder, law, prm, options) if self.period > 0 else law
        split = builder.AddNamedSystem("split", Demultiplexer([n for _, n in outputs]))
        builder.Connect(held.get_output_port(), split.get_input_port())
        for j, (name, _) in enumerate(outputs):
            builder.ExportOutput(split.get_output_port(j), name)
        builder.BuildInto(self)

    def _add_speedl(self, builder, law, prm, options):
        """The speed mode: the sampled state [F_c, mode, v, started] and the
        velocity command's integration p'' = (F_c - F) / M (HybridController's
        _sample), from the law's output [F_c, mode, b_sem], the mass and
        implicit_damping (a ConstantVectorSource, `speedl_gains`) and the
        measurements."""
        v0 = np.broadcast_to(np.asarray(options.get("initial_velocity", (0.0,) * 3), float),
                             (3,))
        dt = self.period
        mass, implicit = Variable("mass"), Variable("implicit_damping")
        fc_in, b_in = _axes("F_c"), _axes("b_sem")
        mode_in = Variable("mode")
        v, f, fd = _axes("v"), _axes("F"), _axes("F_d")
        held_fc, held_v = _axes("held_F_c"), _axes("held_v")
        held_mode, started = Variable("held_mode"), Variable("started")
        in_contact = mode_in > 0.5
        v_new = []
        for i in range(3):
            # A dropout carries no information: in contact no force error,
            # in free motion no force.
            reading = if_then_else(is_finite(f[i]), f[i], if_then_else(in_contact, fd[i], 0.0))
            previous = if_then_else(started > 0.5, held_v[i], v0[i])
            explicit = previous + dt * (fc_in[i] - reading) / mass
            # implicit damping: b_sem acts on v[n+1]
            implied = (previous + dt * (fc_in[i] + b_in[i] * v[i] - reading) / mass) \
                / (1.0 + dt * b_in[i] / mass)
            v_new.append(if_then_else(logical_and(in_contact, implicit > 0.5), implied,
                                      explicit))
        speedl = builder.AddNamedSystem("speedl", SymbolicVectorSystem(
            state=held_fc + [held_mode] + held_v + [started],
            input=[mass, implicit] + fc_in + [mode_in] + b_in + v + f + fd,
            dynamics=fc_in + [mode_in] + v_new + [1.0],
            output=held_fc + [held_mode] + [if_then_else(started > 0.5, held_v[i], v0[i])
                                            for i in range(3)],
            time_period=dt))
        gains = builder.AddNamedSystem("speedl_gains", ConstantVectorSource(
            np.array([prm[_MASS], prm[_IMPLICIT]])))
        velocity = builder.AddNamedSystem("measured_velocity", Demultiplexer([3, 3]))
        builder.ConnectInput("measured_state", velocity.get_input_port())
        mux = builder.AddNamedSystem("speedl_inputs", Multiplexer([2, 7, 3, 3, 3]))
        builder.Connect(gains.get_output_port(), mux.get_input_port(0))
        builder.Connect(law.get_output_port(), mux.get_input_port(1))
        builder.Connect(velocity.get_output_port(1), mux.get_input_port(2))
        for j, name in enumerate(("measured_force", "desired_force")):
            builder.ConnectInput(name, mux.get_input_port(3 + j))
        builder.Connect(mux.get_output_port(), speedl.get_input_port())
        return speedl


def make_hybrid_controller(**options):
    """The controller these options describe (HybridController's keyword
    arguments): SymbolicHybridController, or the Python HybridController
    where that does not apply (a nonzero offset)."""
    if options.get("offset", 0.0) != 0.0:
        return HybridController(**options)
    return SymbolicHybridController(**options)

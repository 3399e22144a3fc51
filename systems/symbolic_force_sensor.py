"""ThresholdedForceSensor's per-sample work as Drake symbolic expressions
evaluated in C++, its random numbers drawn ahead of time; make_force_sensor
picks, of the sensor systems, the one a loop runs."""

import math

import numpy as np
from pydrake.symbolic import Expression, Variable, floor, if_then_else, logical_and, logical_or
from pydrake.symbolic import max as sym_max
from pydrake.symbolic import min as sym_min
from pydrake.symbolic import pow as sym_pow
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import (ConstantVectorSource, Demultiplexer, Multiplexer,
                                        SymbolicVectorSystem, TrajectorySource)
from pydrake.trajectories import PiecewisePolynomial

from systems.named_vectors import AXES
from systems.symbolic_hybrid_controller import is_finite
from systems.thresholded_force_sensor import (IdealThresholdedForceSensor, SensorParameters,
                                              ThresholdedForceSensor, block_draws)


def whole(e):
    """e evaluated as a unit: max(e, -inf), equal to e (NaN included). Drake
    keeps sums in a canonical form that merges a sum's terms into the sum it
    is added to, which would change the order of the additions; a sum
    inside max stays one term."""
    return sym_max(e, -math.inf)


def round_half_even(y):
    """Python's round(y): the nearest integer, ties to the even one."""
    r = floor(y)
    frac = y - r
    return if_then_else(frac > 0.5, r + 1.0, if_then_else(
        frac < 0.5, r, if_then_else(floor(r / 2.0) * 2.0 == r, r, r + 1.0)))


def _axes(name):
    return [Variable(f"{name}_{axis}") for axis in AXES]


class SymbolicForceSensor(Diagram):
    """ThresholdedForceSensor (systems/thresholded_force_sensor.py, the
    reference it is tested against bit for bit) with its per-sample
    arithmetic in C++: the same constructor arguments (and `duration`),
    ports, stages and readings.

    .. pydrake_system::

        name: SymbolicForceSensor
        input_ports:
        - force
        output_ports:
        - measured_force
        - contact

    Inside, three SymbolicVectorSystems and their sources: `raw` (r[n],
    the stages before the delay), `read` (the delay line's oldest sample,
    the dropout, the threshold and the contact flag) and `sample`, with
    discrete state [filter output (3), walking bias (3), last output (3),
    last contact (1), started (1), sample index n (1), delay line (3
    delay_samples)] sampled every period; ConstantVectorSources of the
    reference's parameters (and the filter's alpha, sqrt(period), the NaN a
    NaN dropout reads); TrajectorySources of the random numbers,
    sample_draws(seed, n) for every sample of [0, duration] (block_draws,
    computed at construction), their row k holding samples k and k + 1
    over [t_k - period / 2, t_k + period / 2), so that wherever the state's
    index is, k or k + 1, the sample's own draws are read (also between
    samples). `started` is 0 until the first sample, while the filter and
    the delay line read the current input (the reference's initialisation).
    Each system reads only what the stages on at construction use: a stage
    off (its parameter 0) stays off whatever the Context's parameters say
    later. The stateless sensor needs none of this: make_force_sensor gives
    IdealThresholdedForceSensor.

    Only offset 0 is supported (SymbolicVectorSystem samples from t = 0),
    and times up to `duration` (the draws end there: later samples would
    repeat the last one's).
    """

    def __init__(self, threshold, duration, **settings):
        Diagram.__init__(self)
        reference = ThresholdedForceSensor(threshold, **settings)
        if settings.get("offset", 0.0) != 0.0:
            raise ValueError("offset: must be 0 for SymbolicForceSensor "
                             f"(got {settings['offset']!r})")
        if not duration > 0:
            raise ValueError(f"duration: must be > 0 (got {duration!r})")
        prm = SensorParameters(reference.CreateDefaultContext().get_numeric_parameter(0)
                               .value().copy())
        period, delay, alpha = reference.period, reference._delay, reference._alpha
        self.period = period
        on = {"noise": max(prm.noise_std_x, prm.noise_std_y, prm.noise_std_z) > 0,
              "walk": max(prm.bias_walk_std_x, prm.bias_walk_std_y, prm.bias_walk_std_z) > 0,
              "bias": prm.bias_x != 0 or prm.bias_y != 0 or prm.bias_z != 0,
              "lowpass": alpha > 0, "quantum": prm.quantum > 0, "range": prm.range > 0,
              "spike": prm.spike_probability > 0, "dropout": prm.dropout_probability > 0}
        nan_dropouts = reference._nan_dropouts
        samples = int(math.floor(duration / period)) + 2
        draws = block_draws(prm.seed, 0, samples)  # sample_draws' nine columns
        builder = DiagramBuilder()

        def constants(name, values):
            """Variables for `values`, and a ConstantVectorSource of them."""
            source = builder.AddNamedSystem(name, ConstantVectorSource(
                np.array([v for _, v in values], float)))
            return [Variable(n) for n, _ in values], source.get_output_port()

        def table(name, columns, needed):
            """The draws `columns` as a TrajectorySource whose row k is
            [k, columns of sample k, columns of sample k + 1] (none when not
            `needed`); its variables."""
            names = [f"{name}_row"] + [f"{name}_{c}_{k}" for k in ("k", "k+1") for c in columns]
            if not needed:
                return [Variable(n) for n in names], None
            rows = np.hstack([np.arange(samples - 1)[:, None], draws[:-1, columns],
                              draws[1:, columns]])
            breaks = (np.arange(samples) - 0.5) * period
            source = builder.AddNamedSystem(name, TrajectorySource(
                PiecewisePolynomial.ZeroOrderHold(breaks, np.vstack([rows, rows[-1:]]).T)))
            return [Variable(n) for n in names], source.get_output_port()

        def current(variables, index):
            """The current sample's draws from a table's variables."""
            n = (len(variables) - 1) // 2
            return [if_then_else(index == variables[0], variables[1 + j], variables[1 + n + j])
                    for j in range(n)]

        # Variables in creation order (a product's evaluation order depends
        # on it): constants, draws, the input, the state, the stages'
        # outputs. The raw stage's parameters: a source per stage of it (the
        # stages off unread).
        c, raw_feeds = {}, []
        for group, values in (
                ("alpha", [("alpha", alpha)]),
                ("noise_std", [(f"noise_std_{a}", getattr(prm, f"noise_std_{a}")) for a in AXES]),
                ("bias", [(f"bias_{a}", getattr(prm, f"bias_{a}")) for a in AXES]),
                ("quantum", [("quantum", prm.quantum)]), ("range", [("range", prm.range)]),
                ("spike", [("spike_probability", prm.spike_probability),
                           ("spike_magnitude", prm.spike_magnitude)])):
            variables, port = constants(f"{group}_parameter", values)
            c.update(zip([n for n, _ in values], variables))
            raw_feeds.append((port, variables))
        c_read, read_consts_port = constants("read_parameters", [
            ("threshold", prm.threshold), ("dropout_probability", prm.dropout_probability),
            ("nan", math.nan)])
        c_sample, sample_consts_port = constants("sample_parameters", [
            (f"bias_walk_std_{a}", getattr(prm, f"bias_walk_std_{a}")) for a in AXES]
            + [("sqrt_period", math.sqrt(period))])
        noise_table, noise_port = table("noise_draws", [0, 1, 2, 7, 8],
                                        on["noise"] or on["spike"])
        dropout_table, dropout_port = table("dropout_draws", [6], on["dropout"])
        walk_table, walk_port = table("walk_draws", [3, 4, 5], on["walk"])
        u = _axes("force")
        filtered, walk, last = _axes("filter"), _axes("walk"), _axes("last")
        last_contact, started, index = (Variable(n) for n in (
            "last_contact", "started", "index"))
        line = [Variable(f"line_{k}_{axis}") for k in range(delay) for axis in AXES]
        state = filtered + walk + last + [last_contact, started, index] + line
        lowpassed_in, raw_in, reading_in = _axes("lowpassed"), _axes("raw"), _axes("reading")
        contact_in = Variable("sampled_contact")
        is_started = started > 0.5

        # Stage 1, r[n]: ThresholdedForceSensor._raw's stages in its order.
        noise_draw, (spike_draw, spike_sign_draw) = (lambda d: (d[:3], d[3:]))(
            current(noise_table, index))
        lowpassed, raw = [], []
        for i in range(3):
            a = AXES[i]
            f = u[i] + c[f"noise_std_{a}"] * noise_draw[i] if on["noise"] else u[i]
            if on["lowpass"]:
                f = c["alpha"] * if_then_else(is_started, filtered[i], u[i]) \
                    + (1.0 - c["alpha"]) * f
            lowpassed.append(f)
            if on["walk"]:
                f = whole(f) + whole(c[f"bias_{a}"] + walk[i])
            elif on["bias"]:
                f = whole(f) + c[f"bias_{a}"]
            if on["quantum"]:
                f = c["quantum"] * round_half_even(whole(f) / c["quantum"])
            if on["range"]:
                f = sym_min(sym_max(f, -c["range"]), c["range"])
            if on["spike"]:
                jump = if_then_else(spike_sign_draw < 0.5, c["spike_magnitude"],
                                    -c["spike_magnitude"])
                f = if_then_else(spike_draw < c["spike_probability"], f + jump, f)
            raw.append(f)

        # Stage 2, _read: the oldest reading in the delay line or this
        # sample's, the dropout (NaN or the last output) and the threshold.
        threshold_var, dropout_probability, nan = c_read
        f = [if_then_else(is_started, line[i], u[i]) for i in range(3)] if delay else raw_in
        norm = sym_pow(f[0] * whole(f[0]) + f[1] * whole(f[1]) + f[2] * whole(f[2]), 0.5)
        in_contact = if_then_else(norm > threshold_var, 1.0, 0.0)
        thresholded = [if_then_else(in_contact > 0.5, f[i], 0.0) for i in range(3)]
        if on["dropout"]:
            dropout = current(dropout_table, index)[0] < dropout_probability
            held = [nan] * 3 if nan_dropouts else last
            reading = [if_then_else(dropout, held[i], thresholded[i]) for i in range(3)]
            sampled_contact = if_then_else(
                dropout, if_then_else(last_contact > 0.5, 1.0, 0.0), in_contact)
            # The contact output (_calc_contact): a NaN dropout holds the last
            # flag, a stale one reads nonzero while its repeated reading is.
            contact = sampled_contact if nan_dropouts else if_then_else(
                dropout, if_then_else(logical_or(logical_or(
                    last[0] != 0.0, last[1] != 0.0), last[2] != 0.0), 1.0, 0.0), in_contact)
        else:
            reading, sampled_contact, contact = thresholded, in_contact, in_contact

        # Stage 3, the state's update (_sample).
        walk_std, root = c_sample[:3], c_sample[3]
        walk_draw = current(walk_table, index)
        finite = logical_and(logical_and(is_finite(reading_in[0]), is_finite(reading_in[1])),
                             is_finite(reading_in[2]))
        # (A NaN dropout keeps the last output.)
        last_next = [if_then_else(finite, reading_in[i], last[i]) for i in range(3)]
        line_next = [if_then_else(is_started, x, u[k % 3])
                     for k, x in enumerate(line[3:])] + raw_in if delay else []
        dynamics = ((lowpassed_in if on["lowpass"] else filtered)
                    + ([walk[i] + walk_std[i] * root * walk_draw[i] for i in range(3)]
                       if on["walk"] else walk)
                    + last_next + [contact_in, 1.0, index + 1.0] + line_next)
        # The state as the other stages read it (the delay line's oldest).
        shown = filtered + walk + last + [last_contact, started, index] + line[:3]

        def stage(name, expressions, feeds, **kwargs):
            """A SymbolicVectorSystem on the variables of `feeds` ((port,
            variables) pairs, multiplexed), those its expressions use."""
            used = set()
            for e in expressions:
                e = e if isinstance(e, Expression) else Expression(e)
                used |= {v.get_id() for v in e.GetVariables()}
            if "state" in kwargs:
                used -= {v.get_id() for v in kwargs["state"]}
            feeds = [(port, xs) for port, xs in feeds if any(x.get_id() in used for x in xs)]
            system = builder.AddNamedSystem(name, SymbolicVectorSystem(
                input=[x for _, xs in feeds for x in xs], **kwargs))
            mux = builder.AddNamedSystem(f"{name}_inputs", Multiplexer(
                [len(xs) for _, xs in feeds]))
            for j, (port, _) in enumerate(feeds):
                builder.Connect(port, mux.get_input_port(j))
            builder.Connect(mux.get_output_port(), system.get_input_port())
            return system

        # The force input, passed on to each stage that reads it.
        force = builder.AddNamedSystem("force", Multiplexer([3]))
        builder.ExportInput(force.get_input_port(0), "force")
        force_port = force.get_output_port()
        groups = [filtered, walk, last, [last_contact], [started], [index], line[:3]]
        state_out = builder.AddNamedSystem("state", Demultiplexer([len(g) for g in groups if g]))
        state_feeds = [(state_out.get_output_port(j), g) for j, g in enumerate(
            g for g in groups if g)]
        raw_system = stage("raw", lowpassed + raw, [
            *raw_feeds, (noise_port, noise_table), (force_port, u), *state_feeds],
            output=lowpassed + raw)
        raw_split = builder.AddNamedSystem("raw_outputs", Demultiplexer([3, 3]))
        builder.Connect(raw_system.get_output_port(), raw_split.get_input_port())
        read_system = stage("read", reading + [contact, sampled_contact], [
            (read_consts_port, c_read), (dropout_port, dropout_table), (force_port, u),
            *state_feeds, (raw_split.get_output_port(1), raw_in)],
            output=reading + [contact, sampled_contact])
        read_split = builder.AddNamedSystem("read_outputs", Demultiplexer([3, 1, 1]))
        builder.Connect(read_system.get_output_port(), read_split.get_input_port())
        sample_system = stage("sample", dynamics + shown, [
            (sample_consts_port, c_sample), (walk_port, walk_table), (force_port, u),
            (raw_split.get_output_port(0), lowpassed_in), (raw_split.get_output_port(1), raw_in),
            (read_split.get_output_port(0), reading_in),
            (read_split.get_output_port(2), [contact_in])],
            state=state, dynamics=dynamics, output=shown, time_period=period)
        builder.Connect(sample_system.get_output_port(), state_out.get_input_port())
        builder.ExportOutput(read_split.get_output_port(0), "measured_force")
        builder.ExportOutput(read_split.get_output_port(1), "contact")
        builder.BuildInto(self)


def make_force_sensor(threshold, duration=None, **settings):
    """The sensor these settings describe (ThresholdedForceSensor's keyword
    arguments, validated by its constructor): IdealThresholdedForceSensor
    when every stage but a constant bias is off; with a stateful stage and
    the run's `duration` (s) given, SymbolicForceSensor (the same readings,
    evaluated in C++; not for a nonzero offset); else ThresholdedForceSensor."""
    sensor = ThresholdedForceSensor(threshold, **settings)
    if sensor.stateful:
        if duration is not None and settings.get("offset", 0.0) == 0.0:
            return SymbolicForceSensor(threshold, duration, **settings)
        return sensor
    if settings.get("quantum", 0.0) > 0 or settings.get("range", 0.0) > 0:
        return sensor
    return IdealThresholdedForceSensor(threshold, settings.get("bias", (0.0, 0.0, 0.0)))

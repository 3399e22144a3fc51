"""A force sensor that reads zero below a threshold beta (Section 2 of the
paper), with the imperfections of a real one: noise, filtering, bias and its
drift, quantisation, saturation, spikes, delay and dropouts (docs/design.md,
"The sensor model")."""

import math

import numpy as np
from pydrake.common.containers import namedview
from pydrake.symbolic import Variable, if_then_else
from pydrake.systems.framework import BasicVector, Diagram, LeafSystem
from pydrake.systems.primitives import SymbolicVectorSystem

from systems.named_vectors import axis_fields, axis_slice, field_index, vector
from systems.split_outputs import build_with_split_outputs


def thresholded_reading(force, threshold):
    """The paper's criterion: all axes read zero while ||F|| <= beta.

    Returns (reading, in_contact). A reading exactly at beta is not above it
    and so reads zero."""
    norm = (force[0] * force[0] + force[1] * force[1] + force[2] * force[2]) ** 0.5
    if norm > threshold:
        return force, True
    return [0.0, 0.0, 0.0], False


def lowpass_coefficient(cutoff_hz, period):
    """alpha of the first-order filter y[n] = alpha y[n-1] + (1 - alpha) u[n]
    with the given -3 dB cutoff (exact discretisation); 0 = no filter."""
    return math.exp(-2.0 * math.pi * cutoff_hz * period) if cutoff_hz > 0 else 0.0


def sample_draws(seed, index):
    """The random numbers of sample `index` of a sensor seeded with `seed`:
    six unit Gaussians (white noise w, bias walk w_b) and three uniforms on
    [0, 1) (dropout, spike, spike sign). A pure function of both
    (counter-based), so the noise is reproducible and its whole state is the
    sample index in the Context."""
    rng = np.random.default_rng((int(seed), int(index)))
    return rng.standard_normal(6).tolist() + rng.random(3).tolist()


# numpy's SeedSequence (pool of 4 uint32 words) and its hash constants, for
# block_draws: the seeding of sample_draws' generators done for many
# indices at once.
_POOL_SIZE = 4
_INIT_A, _MULT_A, _INIT_B, _MULT_B = 0x43b0d7e5, 0x931e8875, 0x8b51f9dd, 0x58f38ded
_MIX_MULT_L, _MIX_MULT_R, _XSHIFT = 0xca01f9dd, 0x4973f715, np.uint32(16)


def _seed_states(seed, indices):
    """SeedSequence((seed, n)).generate_state(4, uint64) for each n of
    `indices` (uint32 values, seed too), as rows: numpy's SeedSequence
    algorithm (mix_entropy, then generate_state) on uint32 arrays, one entry
    per index."""
    u32 = np.uint32
    hash_const = [u32(_INIT_A)]

    def hashmix(value):
        value = value ^ hash_const[0]
        hash_const[0] = hash_const[0] * u32(_MULT_A)
        value = value * hash_const[0]
        return value ^ (value >> _XSHIFT)

    def mix(x, y):
        result = u32(_MIX_MULT_L) * x - u32(_MIX_MULT_R) * y
        return result ^ (result >> _XSHIFT)

    entropy = [np.full(len(indices), seed, u32), np.asarray(indices, u32)]
    with np.errstate(over="ignore"):  # uint32 arithmetic wraps, as in SeedSequence
        mixer = [hashmix(entropy[i] if i < len(entropy) else np.zeros(len(indices), u32))
                 for i in range(_POOL_SIZE)]
        for src in range(_POOL_SIZE):
            for dst in range(_POOL_SIZE):
                if src != dst:
                    mixer[dst] = mix(mixer[dst], hashmix(mixer[src]))
        words = np.empty((len(indices), 2 * _POOL_SIZE), u32)
        hash_const_b = u32(_INIT_B)
        for i in range(2 * _POOL_SIZE):
            value = mixer[i % _POOL_SIZE] ^ hash_const_b
            hash_const_b = hash_const_b * u32(_MULT_B)
            value = value * hash_const_b
            words[:, i] = value ^ (value >> _XSHIFT)
    return words.view(np.uint64)


class _SeedWords(np.random.bit_generator.ISeedSequence):
    """A seed sequence whose state words are already computed."""

    def __init__(self, words):
        self.words = words

    def generate_state(self, n_words, dtype=np.uint32):
        return self.words


def block_draws(seed, start, count):
    """sample_draws(seed, n) for n in [start, start + count), as the rows of a
    (count, 9) array, equal bit for bit: the generators' seeding computed
    for the whole block at once (seed and indices below 2**32; otherwise
    sample_draws one by one)."""
    seed, start, count = int(seed), int(start), int(count)
    if not (0 <= seed < 2 ** 32 and 0 <= start and start + count <= 2 ** 32):
        return np.array([sample_draws(seed, n) for n in range(start, start + count)])
    out = np.empty((count, 9))
    for row, words in zip(out, _seed_states(seed, np.arange(start, start + count))):
        rng = np.random.Generator(np.random.PCG64(_SeedWords(words)))
        row[:6] = rng.standard_normal(6)
        row[6:] = rng.random(3)
    return out


DROPOUT_MODES = ("stale", "nan")

SensorParameters = namedview("SensorParameters", ["threshold"] + axis_fields(
    "noise_std", "bias", "bias_walk_std") + [
    "quantum", "range", "seed", "spike_probability", "spike_magnitude",
    "dropout_probability"])
# The discrete state's fixed part; the delay line (3 per sample of delay,
# oldest first) follows it. The draws are sample_draws' nine numbers.
SensorState = namedview("SensorState", axis_fields("filter", "walk") + ["index"]
                        + axis_fields("noise_draw", "walk_draw")
                        + ["dropout_draw", "spike_draw", "spike_sign_draw"]
                        + axis_fields("last") + ["last_contact"])

# Indices and slices for the per-sample code (systems.named_vectors).
_THRESHOLD, _QUANTUM, _RANGE, _SEED, _SPIKE_PROBABILITY, _SPIKE_MAGNITUDE, \
    _DROPOUT_PROBABILITY = (field_index(SensorParameters, name) for name in (
        "threshold", "quantum", "range", "seed", "spike_probability", "spike_magnitude",
        "dropout_probability"))
_NOISE_STD, _BIAS, _BIAS_WALK_STD = (axis_slice(SensorParameters, name)
                                     for name in ("noise_std", "bias", "bias_walk_std"))
_DRAWS_START = field_index(SensorState, "noise_draw_x")
# Within a sample's draws (sample_draws' order).
_NOISE_DRAW_X, _WALK_DRAW_X, _DROPOUT_DRAW, _SPIKE_DRAW, _SPIKE_SIGN_DRAW = (
    field_index(SensorState, name) - _DRAWS_START for name in (
        "noise_draw_x", "walk_draw_x", "dropout_draw", "spike_draw", "spike_sign_draw"))


class ThresholdedForceSensor(LeafSystem):
    """The measured force, as a real sensor reports it, every `period`:

    .. pydrake_system::

        name: ThresholdedForceSensor
        input_ports:
        - force
        output_ports:
        - measured_force
        - contact

      r[n] = saturate(quantise(lowpass(u[n] + sigma w[n]) + bias[n])) + spike[n]
      y[n] = threshold_beta(dropout(r[n - delay]))

    white noise sigma w, a first-order low-pass filter, a bias (constant
    plus a random walk, bias[n+1] = bias[n] + sigma_b sqrt(period) w_b[n]),
    quantisation to `quantum`, saturation at +-`range`, spikes of
    +-`spike_magnitude` on every axis with probability `spike_probability`,
    a pure delay of `delay_samples` samples, dropouts with probability
    `dropout_probability` (the reading repeats the last one, "stale", or is
    NaN, "nan", with the contact flag held), then the threshold: every axis
    reads zero while the norm is not above beta. Each stage is off at its
    default (0). The random numbers are seeded per sample (`sample_draws`).
    (Drake's RandomSource is not used: it updates before discrete updates
    at the same instant, so a logger and an estimator sampling at t_n would
    see different noise.)

    Without delay the output at t_n is a function of the input at t_n and of
    the state, so a consumer sampling it at t_n reads the sample taken at t_n
    with no latency; consumers must sample it at its period. With every
    stateful stage off the sensor has no state and declares no event (in
    the point-mass simulations the plant, which samples it every step, sets
    the rate). The loop runs this sensor evaluated in C++
    (systems/symbolic_force_sensor.py, SymbolicForceSensor, via
    make_force_sensor), tested against this class bit for bit.

    force (3) is the true force; measured_force (3) the reading, contact
    (1) 1.0 while the norm is above beta.
    Parameters (one vector), SensorParameters: threshold beta (1), noise_std
      sigma (3), bias (3), bias_walk_std sigma_b (3, N/sqrt(s)), quantum (1),
      range (1), seed (1), spike_probability (1), spike_magnitude (1),
      dropout_probability (1).
    Discrete state (only with a stateful stage on): SensorState, [filter
      output y[n-1] (3), walking bias (3), sample index n (1), this sample's
      draws (9), last output (3), last contact flag (1)], then the delay
      line (3 delay_samples, oldest first).
    """

    # The state's entries (SensorState), as indices and slices; DELAY is
    # where the delay line starts.
    FILTER, WALK, LAST = (axis_slice(SensorState, name) for name in ("filter", "walk", "last"))
    INDEX, LAST_CONTACT = (field_index(SensorState, name)
                           for name in ("index", "last_contact"))
    DRAWS = slice(_DRAWS_START, field_index(SensorState, "spike_sign_draw") + 1)
    DELAY = len(SensorState.get_fields())

    def __init__(self, threshold, noise_std=(0.0, 0.0, 0.0), period=1e-3,
                 lowpass_cutoff_hz=0.0, bias=(0.0, 0.0, 0.0),
                 bias_walk_std=(0.0, 0.0, 0.0), quantum=0.0, range=0.0, seed=0,
                 offset=0.0, spike_probability=0.0, spike_magnitude=0.0,
                 dropout_probability=0.0, dropout_mode="stale", delay_samples=0):
        super().__init__()
        if not threshold >= 0:
            raise ValueError("threshold must be >= 0")
        if not period > 0:
            raise ValueError("period must be > 0")
        if not (lowpass_cutoff_hz >= 0 and quantum >= 0 and range >= 0
                and spike_magnitude >= 0):
            raise ValueError("lowpass_cutoff_hz, quantum, range and spike_magnitude "
                             "must be >= 0")
        if not (0 <= spike_probability <= 1 and 0 <= dropout_probability <= 1):
            raise ValueError("spike_probability and dropout_probability must be in [0, 1]")
        if dropout_mode not in DROPOUT_MODES:
            raise ValueError(f"dropout_mode must be one of {DROPOUT_MODES}")
        if int(delay_samples) != delay_samples or delay_samples < 0:
            raise ValueError("delay_samples must be an integer >= 0")
        self.period = float(period)
        self._alpha = lowpass_coefficient(lowpass_cutoff_hz, period)
        self._delay = int(delay_samples)
        self._nan_dropouts = dropout_mode == "nan"
        self.DeclareNumericParameter(BasicVector(vector(
            SensorParameters, threshold=threshold, noise_std=noise_std, bias=bias,
            bias_walk_std=bias_walk_std, quantum=quantum, range=range, seed=seed,
            spike_probability=spike_probability, spike_magnitude=spike_magnitude,
            dropout_probability=dropout_probability)))
        self._force = self.DeclareVectorInputPort("force", 3)
        self.stateful = (self._alpha > 0 or any(s > 0 for s in noise_std)
                          or any(s > 0 for s in bias_walk_std) or spike_probability > 0
                          or dropout_probability > 0 or self._delay > 0)
        if self.stateful:
            self.DeclareDiscreteState(np.zeros(self.DELAY + 3 * self._delay))
            self.DeclarePeriodicDiscreteUpdateEvent(self.period, offset, self._sample)
            self.DeclareInitializationDiscreteUpdateEvent(self._start)
        deps = {self.all_input_ports_ticket(), self.all_parameters_ticket(),
                self.xd_ticket()}
        self._reading = self.DeclareVectorOutputPort("measured_force", 3, self._calc_force,
                                                     prerequisites_of_calc=deps)
        self.DeclareVectorOutputPort("contact", 1, self._calc_contact,
                                     prerequisites_of_calc=deps)

    def _raw(self, context, prm, x):
        """(r[n], the new filter output) of the current sample, before delay,
        dropout and threshold; x is the state as a list (None: stateless)."""
        f = self._force.Eval(context).tolist()
        bias = prm[_BIAS]
        lowpassed = None
        if x is not None:
            a, draws = self._alpha, x[self.DRAWS]
            filtered, walk, noise_std = x[self.FILTER], x[self.WALK], prm[_NOISE_STD]
            f = [a * filtered[i] + (1.0 - a) * (f[i] + noise_std[i] * draws[_NOISE_DRAW_X + i])
                 for i in range(3)]
            lowpassed = f
            bias = [bias[i] + walk[i] for i in range(3)]
        quantum, limit = prm[_QUANTUM], prm[_RANGE]
        if bias[0] or bias[1] or bias[2]:
            f = [f[i] + bias[i] for i in range(3)]
        if quantum > 0:
            f = [quantum * round(fi / quantum) for fi in f]
        if limit > 0:
            f = [min(max(fi, -limit), limit) for fi in f]
        if x is not None and x[self.DRAWS][_SPIKE_DRAW] < prm[_SPIKE_PROBABILITY]:
            # a spike on every axis
            jump = prm[_SPIKE_MAGNITUDE] if x[self.DRAWS][_SPIKE_SIGN_DRAW] < 0.5 \
                else -prm[_SPIKE_MAGNITUDE]
            f = [fi + jump for fi in f]
        return f, lowpassed

    def _read(self, context, prm=None, x=None, raw=None):
        """(reading, in_contact) at the current sample; prm, x (as lists) and
        raw (this sample's _raw reading) may be passed in when already known."""
        if prm is None:
            prm = context.get_numeric_parameter(0).value().tolist()
        if not self.stateful:
            return thresholded_reading(self._raw(context, prm, None)[0], prm[_THRESHOLD])
        if x is None:
            x = context.get_discrete_state(0).value().tolist()
        if self._delay:
            f = x[self.DELAY:self.DELAY + 3]  # the oldest reading in the line
        else:
            f = raw if raw is not None else self._raw(context, prm, x)[0]
        if x[self.DRAWS][_DROPOUT_DRAW] < prm[_DROPOUT_PROBABILITY]:  # a dropout
            if self._nan_dropouts:
                return [math.nan] * 3, x[self.LAST_CONTACT] > 0.5
            return x[self.LAST], x[self.LAST_CONTACT] > 0.5
        return thresholded_reading(f, prm[_THRESHOLD])

    def _start(self, context, discrete_state):
        # Sample 0's draws; the filter starts settled on the first reading
        # and the delay line full of it.
        prm = context.get_numeric_parameter(0).value().tolist()
        f = self._force.Eval(context).tolist()
        # In SensorState's order: filter, walk, index, draws, last, last_contact.
        x = (f + [0.0] * 3 + [0.0] + sample_draws(prm[_SEED], 0) + [0.0] * 3 + [0.0]
             + f * self._delay)
        discrete_state.set_value(0, np.array(x))

    def _sample(self, context, discrete_state):
        prm = context.get_numeric_parameter(0).value().tolist()
        x = discrete_state.value(0).tolist()
        raw, lowpassed = self._raw(context, prm, x)
        # (discrete_state arrives holding the current state: x is the context's.)
        reading, contact = self._read(context, prm, x, raw)
        root = math.sqrt(self.period)
        walk, walk_std, draws = x[self.WALK], prm[_BIAS_WALK_STD], x[self.DRAWS]
        walk = [walk[i] + walk_std[i] * root * draws[_WALK_DRAW_X + i] for i in range(3)]
        index = x[self.INDEX] + 1.0
        if not all(map(math.isfinite, reading)):  # a NaN dropout: keep the last output
            reading = x[self.LAST]
        line = (x[self.DELAY + 3:] + raw) if self._delay else []
        discrete_state.set_value(0, np.array(  # in SensorState's order, then the line
            lowpassed + walk + [index] + sample_draws(prm[_SEED], index) + list(reading)
            + [1.0 if contact else 0.0] + line))

    def _calc_force(self, context, output):
        output.set_value(self._read(context)[0])

    def _calc_contact(self, context, output):
        # From the (cached) reading rather than a second _read: a thresholded
        # reading is nonzero exactly while in contact; a NaN dropout holds
        # the last contact flag (a stale one repeats the last reading).
        f = self._reading.Eval(context)
        if math.isnan(f[0]):
            contact = context.get_discrete_state(0).value()[self.LAST_CONTACT] > 0.5
        else:
            contact = f[0] != 0.0 or f[1] != 0.0 or f[2] != 0.0
        output.SetAtIndex(0, 1.0 if contact else 0.0)


class IdealThresholdedForceSensor(Diagram):
    """The sensor with every imperfection but a constant bias off: reading =
    F + bias while ||F + bias|| > beta, else zero on every axis (the rule of
    `thresholded_reading`, a reading exactly at beta reads zero), and the
    contact flag.

    .. pydrake_system::

        name: IdealThresholdedForceSensor
        input_ports:
        - force
        output_ports:
        - measured_force
        - contact

    Ports as ThresholdedForceSensor's: force (3) in; measured_force (3),
    contact (1) out. What `ThresholdedForceSensor` computes in that case, as
    a Drake SymbolicVectorSystem evaluated in C++, so that the sensor costs
    the loop no Python call per sample. Stateless: a consumer samples it at
    its own rate. threshold and bias are constants of the equations, not
    Context parameters (as for PointMassPlant)."""

    def __init__(self, threshold, bias=(0.0, 0.0, 0.0)):
        Diagram.__init__(self)
        if not threshold >= 0:
            raise ValueError("threshold must be >= 0")
        self.threshold, self.bias = float(threshold), [float(b) for b in bias]
        f = [Variable(f"F_{i}") for i in "xyz"]
        biased = [f[i] + self.bias[i] for i in range(3)]
        above = (biased[0] * biased[0] + biased[1] * biased[1] + biased[2] * biased[2]
                 > self.threshold * self.threshold)
        build_with_split_outputs(self, "threshold", SymbolicVectorSystem(
            input=f, output=[if_then_else(above, b, 0.0) for b in biased]
            + [if_then_else(above, 1.0, 0.0)]), "force", [("measured_force", 3), ("contact", 1)])


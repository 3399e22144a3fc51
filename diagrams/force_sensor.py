"""The robot's thresholded force sensor, built from a scenario's `sensor`
section: what both stations hold (diagrams/point_mass_station.py,
diagrams/ur10_station.py)."""

from systems import compiled
from systems.symbolic_force_sensor import make_force_sensor

# The loop's time-tabled sources (the desired trajectory, the sensor's
# draws) are valid this long past the scenario's duration (s).
VALID_PAST_END = 1.0


def scenario_force_sensor(sensor, duration: float, offset: float = 0.0,
                          use_compiled: bool = False):
    """The thresholded force sensor a `sensor` section describes, sampling
    from `offset`: with use_compiled the C++ LeafSystem
    (systems.compiled.make_force_sensor, drawing its noise as it goes), else
    make_force_sensor's (evaluated in C++, its noise drawn for `duration`,
    the run's, and VALID_PAST_END more, unless `offset` is nonzero). Input
    port `force`; outputs `measured_force`, `contact`."""
    sc = sensor
    make = compiled.make_force_sensor if use_compiled else make_force_sensor
    return make(
        threshold=sc.threshold, duration=duration + VALID_PAST_END,
        noise_std=sc.noise_std, period=sc.period,
        lowpass_cutoff_hz=sc.lowpass_cutoff_hz, bias=sc.bias,
        bias_walk_std=sc.bias_walk_std, quantum=sc.quantum, range=sc.range,
        seed=sc.seed, offset=offset, spike_probability=sc.spike_probability,
        spike_magnitude=sc.spike_magnitude, dropout_probability=sc.dropout_probability,
        dropout_mode=sc.dropout_mode, delay_samples=sc.delay_samples)

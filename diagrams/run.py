"""One run of a scenario: build, simulate with progress, report."""

import json
import sys
import time
from pathlib import Path

import numpy as np
from pydrake.systems.analysis import Simulator

from diagrams.point_mass_station import build_point_mass_station
from diagrams.ur10_station import build_ur10_station
from diagrams.results import collect_logs, summarize, write_figures
from diagrams.scenario import validate


def _progress(fraction, started, stream):
    """A bar redrawn in place on a terminal; a line per 10 % elsewhere (logs)."""
    tty = stream.isatty()
    if not tty and round(100 * fraction) % 10:
        return
    width = 30
    done = int(round(width * fraction))
    elapsed = time.perf_counter() - started
    stream.write(f"{chr(13) if tty else ''}[{'#' * done}{'.' * (width - done)}] "
                 f"{100 * fraction:5.1f}% {elapsed:6.1f} s")
    if fraction >= 1.0 or not tty:
        stream.write("\n")
    stream.flush()


def build_station(scenario, meshcat=None):
    """The diagram the scenario's `station` names."""
    if scenario.station == "ur10":
        return build_ur10_station(scenario, meshcat=meshcat)
    return build_point_mass_station(scenario)


class SimulationError(RuntimeError):
    """Drake's Simulator stopped (e.g. the contact solver did not converge).
    Holds what was simulated up to then: station, logs, wall_time_s, time_s."""

    def __init__(self, message, station, logs, wall_time_s, time_s):
        super().__init__(message)
        self.station, self.logs = station, logs
        self.wall_time_s, self.time_s = wall_time_s, time_s


def simulate(scenario, progress=None, chunks=50, meshcat=None, record=False):
    """Build and simulate; returns (station, logs, wall_time_s).
    progress: a text stream for a progress bar, or None. With a Meshcat the
    run is shown live, and with record also recorded for playback. If the
    Simulator stops, raises SimulationError (one line) with the logs so far."""
    station = build_station(scenario, meshcat=meshcat)
    simulator = Simulator(station.diagram)
    station.initialize(simulator.get_mutable_context())
    if meshcat is not None:
        frame_tool_and_surface(meshcat, station)
        if record:
            meshcat.StartRecording(set_visualizations_while_recording=True)
    started = time.perf_counter()
    simulator.Initialize()
    end = scenario.simulation_duration
    for n in range(1, chunks + 1):
        try:
            simulator.AdvanceTo(end * n / chunks)
        except RuntimeError as e:
            t = simulator.get_context().get_time()
            first = next((line.strip() for line in str(e).splitlines() if line.strip()), "")
            first = first.split(". ")[0].rstrip(".") + "."  # its first sentence
            if progress is not None:
                progress.write("\n")
            raise SimulationError(
                f"the simulation stopped at t = {t:.6g} s of {end:g} s: {first}", station,
                collect_logs(station, simulator.get_context()),
                time.perf_counter() - started, t) from None
        if progress is not None:
            _progress(n / chunks, started, progress)
    wall = time.perf_counter() - started
    if meshcat is not None and record:
        meshcat.StopRecording()
        meshcat.PublishRecording()
    return station, collect_logs(station, simulator.get_context()), wall


def start_meshcat(host="localhost", port=None):
    """A Meshcat server (on localhost unless asked otherwise)."""
    from pydrake.geometry import Meshcat, MeshcatParams
    params = MeshcatParams(host=host)
    if port is not None:
        params.port = port
    return Meshcat(params)


def frame_tool_and_surface(meshcat, station):
    """Point the camera at the probe's tip and the surface beneath it."""
    target = np.asarray(station.camera_target, float)
    meshcat.SetCameraPose(target + [0.45, -0.55, 0.25], target)


def run(scenario, name="scenario", out_dir=None, progress=sys.stderr, meshcat=None):
    """Simulate a scenario and return its summary; with out_dir, also write
    summary.json, log.npz and the figures there, and for a 3-D station
    replay.html, a self-contained Meshcat recording. With a Meshcat the run
    is also shown live."""
    validate(scenario)  # a Scenario built in Python gets the same checks as a file
    record = out_dir is not None and scenario.station == "ur10"
    if record and meshcat is None:
        meshcat = start_meshcat()
    try:
        station, logs, wall = simulate(scenario, progress=progress, meshcat=meshcat,
                                       record=record)
    except SimulationError as e:
        if out_dir is not None:  # keep what was simulated
            summary = summarize(scenario, name, e.logs, e.wall_time_s, e.station.axes,
                                e.station.truth)
            summary["sim_time_s"] = e.time_s
            summary["failure"] = str(e)
            _write(out_dir, scenario, e.logs, summary, e.station, None)
        raise
    summary = summarize(scenario, name, logs, wall, station.axes, station.truth)
    sc = scenario.sensor
    nan_dropouts = sc.dropout_mode == "nan" and sc.dropout_probability > 0
    for key, value in logs.items():
        if key == "measured_force" and nan_dropouts:
            continue  # NaN readings were asked for
        if not np.all(np.isfinite(value)):
            raise FloatingPointError(f"non-finite values in the logged {key}")
    if out_dir is not None:
        _write(out_dir, scenario, logs, summary, station, meshcat if record else None)
    return summary


def _write(out_dir, scenario, logs, summary, station, meshcat):
    """log.npz, the figures, replay.html (with a recording Meshcat) and
    summary.json in out_dir."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    reading = np.nan_to_num(logs["measured_force"])
    mode = (np.linalg.norm(reading, axis=1) > 0).astype(float)
    np.savez_compressed(out / "log.npz", control_mode=mode, **logs)
    if len(logs["time"]) > 1:
        summary["figures"] = [p.name for p in write_figures(
            logs, summary, out, zoom_s=max(0.06, 100 * scenario.estimator.period))]
    else:
        summary["figures"] = []
    if meshcat is not None:
        frame_tool_and_surface(meshcat, station)
        (out / "replay.html").write_text(meshcat.StaticHtml())
        summary["replay"] = "replay.html"
    with open(out / "summary.json", "w") as f:
        json.dump(summary, f, indent=2)

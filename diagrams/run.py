"""One run of a scenario: build, simulate with progress, report."""

import contextlib
import dataclasses
import json
import math
import os
import re
import signal
import sys
import threading
import time
import zipfile
from pathlib import Path

import numpy as np
from diagrams.schema import dump
from pydrake.systems.analysis import Simulator

from diagrams.figures import write_figures
from diagrams.loop import ClosedLoop, build_closed_loop
from diagrams.meshcat_drawing import (draw_plane_estimate, draw_scan_map, frame_tool_and_surface,
                                     replay_html, start_meshcat)
from diagrams.results import (VERDICTS, collect_logs, plane_measures, stiffness_map_measures,
                              summarize)
from diagrams.scenario import MODEL_FILE_SUFFIXES, Scenario, SurfaceModel, Ur10, validate

__all__ = ["Interrupts", "OutDirError", "SimulationError", "build_station", "catch_interrupts",
           "check_out_dir", "run", "scenario_name", "simulate", "start_meshcat",
           "write_scenario"]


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


def build_station(scenario: Scenario, meshcat=None) -> ClosedLoop:
    """The closed loop of the station the scenario's `station` names (a
    sub-diagram "station" and the loop of its task around it,
    diagrams/loop.py); with a Meshcat, shown there (the UR10)."""
    return build_closed_loop(scenario, meshcat=meshcat)


class SimulationError(RuntimeError):
    """The run could not go on: Drake's Simulator stopped (the contact solver
    did not converge: verdict "solver_failure"), the loop diverged (a
    non-finite or absurd state, or an arithmetic error on the way: verdict
    "diverged"), or a signal ended it (SIGINT or SIGTERM: verdict
    "interrupted", `signum` the signal). Holds what was simulated up to
    then: station, logs, wall_time_s, time_s, verdict."""

    def __init__(self, message, station, logs, wall_time_s, time_s, verdict, signum=None):
        super().__init__(message)
        self.station, self.logs = station, logs
        self.wall_time_s, self.time_s, self.verdict = wall_time_s, time_s, verdict
        self.signum = signum

    @property
    def exit_code(self) -> int:
        """scripts/simulate.py's exit code: the verdict's, or for a signal the
        shell's 128 + its number (130 for SIGINT, 143 for SIGTERM)."""
        return 128 + self.signum if self.signum is not None else VERDICTS[self.verdict]


class OutDirError(ValueError):
    """--out cannot hold the results: one line naming the path and why."""


def check_out_dir(out_dir: str | os.PathLike) -> Path:
    """Make sure out_dir is (or can be made) a writable directory before
    anything is simulated: creates it, writes and removes a probe file;
    raises OutDirError (one line) when it is a file, under a file, or not
    writable."""
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise OutDirError(f"--out: {out} exists and is not a directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / f".write_probe_{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as e:
        raise OutDirError(f"--out: cannot write results to {out}: "
                          f"{e.strerror or type(e).__name__}") from None
    return out


class Interrupts:
    """SIGINT and SIGTERM as a request to end the simulation at its next
    chunk: `signum` is the first signal caught (None until one is); a
    second one raises KeyboardInterrupt at once."""

    def __init__(self):
        self.signum = None

    def handle(self, signum, frame):
        if self.signum is not None:
            raise KeyboardInterrupt
        self.signum = signum

    @property
    def name(self) -> str | None:
        return None if self.signum is None else signal.Signals(self.signum).name


@contextlib.contextmanager
def catch_interrupts():
    """Within the block, SIGINT and SIGTERM set the yielded Interrupts'
    signum instead of stopping the process (in the main thread only, where
    Python takes signals; elsewhere nothing is installed; a signal the
    process ignores stays ignored); the previous handlers come back after
    it."""
    interrupts = Interrupts()
    if threading.current_thread() is not threading.main_thread():
        yield interrupts
        return
    # A signal the process ignores (SIGINT in a shell's background job) stays ignored.
    previous = {s: signal.signal(s, interrupts.handle) for s in (signal.SIGINT, signal.SIGTERM)
                if signal.getsignal(s) is not signal.SIG_IGN}
    try:
        yield interrupts
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


# A loop signal this large (m, m/s, N) has left every physical meaning.
DIVERGED = 1e6


def _divergence(station, context, nan_readings):
    """A sentence naming the first loop signal that is not finite or beyond
    DIVERGED, or None. (NaN readings are no divergence when the scenario asks
    for NaN dropouts.)"""
    for name in station.loop_logged:
        value = station.diagram.GetOutputPort(name).Eval(context)
        if name == "measured_force" and nan_readings:
            value = np.nan_to_num(value)
        if not np.all(np.abs(value) < DIVERGED):  # also false for NaN
            return f"{name} reached {np.array2string(np.asarray(value), precision=3)}"
    return None


def simulate(scenario, progress=None, chunks=50, meshcat=None, record=False,
             closed: ClosedLoop | None = None, interrupts: Interrupts | None = None):
    """Build and simulate (or simulate `closed`, a closed loop of the
    scenario built otherwise: diagrams.loop.assemble); returns (station,
    logs, wall_time_s), station the ClosedLoop.
    progress: a text stream for a progress bar, or None. With a Meshcat the
    run is shown live, and with record also recorded for playback. The run
    ends early when the protective stop trips (logs["protective_stop"] says
    so). If the Simulator stops or the loop diverges (checked after every
    chunk), raises SimulationError (one line) with the logs so far; so
    does a signal that `interrupts` (catch_interrupts) caught, at the end
    of the chunk it came in (verdict "interrupted"). A
    plane-task recording also draws the estimated normal and tangent plane
    at the tool (diagrams.meshcat_drawing.draw_plane_estimate), a raster's
    the scanned path coloured by the estimated k (draw_scan_map)."""
    station = closed or build_station(scenario, meshcat=meshcat)
    simulator = Simulator(station.diagram)
    station.initialize(simulator.get_mutable_context())
    if meshcat is not None:
        frame_tool_and_surface(meshcat, station.station)
        if record:
            meshcat.StartRecording(set_visualizations_while_recording=True)
    started = time.perf_counter()
    end = scenario.simulation_duration
    sc = scenario.sensor
    nan_readings = sc.dropout_mode == "nan" and sc.dropout_probability > 0
    context = simulator.get_context()

    def stopped(verdict, reason, signum=None):
        if progress is not None:
            progress.write("\n")
        t = context.get_time()
        return SimulationError(
            f"the simulation stopped at t = {t:.6g} s of {end:g} s: {reason}", station,
            collect_logs(station, context), time.perf_counter() - started, t, verdict,
            signum)

    with np.errstate(over="ignore", invalid="ignore"):  # a divergence is reported below
        try:
            simulator.Initialize()
            for n in range(1, chunks + 1):
                status = simulator.AdvanceTo(end * n / chunks)
                diverged = _divergence(station, context, nan_readings)
                if diverged is not None:
                    raise stopped("diverged", f"the loop diverged ({diverged}).")
                if interrupts is not None and interrupts.signum is not None:
                    raise stopped("interrupted", f"{interrupts.name} interrupted it.",
                                  interrupts.signum)
                if progress is not None:
                    _progress(n / chunks, started, progress)
                if status.reason() == status.ReturnReason.kReachedTerminationCondition:
                    if progress is not None:
                        progress.write("\n")
                    break
        except RuntimeError as e:
            if isinstance(e, SimulationError):
                raise
            diverged = _divergence(station, context, nan_readings)
            if diverged is not None:  # the solver failed on a diverged state
                raise stopped("diverged", f"the loop diverged ({diverged}).") from None
            first = next((line.strip() for line in str(e).splitlines() if line.strip()), "")
            first = first.split(". ")[0].rstrip(".") + "."  # its first sentence
            raise stopped("solver_failure", first) from None
        except ArithmeticError as e:  # OverflowError, ZeroDivisionError, FloatingPointError
            raise stopped("diverged", f"the loop diverged ({type(e).__name__}: {e}).") \
                from None
    wall = time.perf_counter() - started
    logs = collect_logs(station, context)
    if meshcat is not None and record:
        meshcat.StopRecording()
        if station.task.frame == "plane":
            draw_plane_estimate(meshcat, logs, station.station.R_SW)
            if station.task.raster:
                draw_scan_map(meshcat, logs, station.task.config.path, station.station.R_SW)
        meshcat.PublishRecording()
    return station, logs, wall


def run(scenario: Scenario, name: str = "scenario", out_dir: str | os.PathLike | None = None,
        progress=sys.stderr, meshcat=None, source: str | None = None,
        scenario_text: str | None = None, interrupts: Interrupts | None = None,
        process_started: float | None = None) -> dict:
    """Simulate a scenario and return its summary, whose `verdict` says how
    the run ended; with out_dir, also write summary.json, log.npz,
    scenario.yaml (the resolved scenario, every field: `scripts/simulate.py
    DIR/scenario.yaml` reruns it bit for bit) and the figures there, and for
    a 3-D station replay.html, a self-contained Meshcat recording. `source`
    (the scenario's name or file, default `name`) and `scenario_text` (its
    overrides) are recorded in the summary. With a Meshcat the run is also
    shown live. A run that the Simulator stops, that diverges or that a
    signal caught by `interrupts` ends raises SimulationError after writing
    what ran (its summary has the verdict and the failure). The summary's
    "timing" holds the simulation's wall time, the results' writing time and
    the process's time up to the summary's writing (from `process_started`,
    a time.perf_counter() reading; default the call of run)."""
    process_started = time.perf_counter() if process_started is None else process_started
    validate(scenario)  # a Scenario built in Python gets the same checks as a file
    origin = {"source": name if source is None else source, "scenario_text": scenario_text}
    record = out_dir is not None and isinstance(scenario.station, Ur10)
    if record and meshcat is None:
        meshcat = start_meshcat()
    try:
        station, logs, wall = simulate(scenario, progress=progress, meshcat=meshcat,
                                       record=record, interrupts=interrupts)
    except SimulationError as e:
        summary = _summarize(scenario, name, e.station, e.logs, e.wall_time_s,
                             failure=(e.verdict, str(e)), **origin)
        summary["sim_time_s"] = e.time_s
        summary["realtime_factor"] = e.time_s / e.wall_time_s if e.wall_time_s > 0 else None
        summary["failure"] = str(e)
        if e.signum is not None:
            summary["interrupted_by"] = signal.Signals(e.signum).name
        e.summary = summary
        _finish(out_dir, scenario, e.logs, summary, e.station, None, process_started)
        raise
    summary = _summarize(scenario, name, station, logs, wall, **origin)
    _finish(out_dir, scenario, logs, summary, station, meshcat if record else None,
            process_started)
    return summary


def _finish(out_dir, scenario, logs, summary, station, meshcat, process_started):
    """The summary's timing, and with out_dir the results written there."""
    written = time.perf_counter()
    summary["timing"] = {"simulation_s": summary["wall_time_s"], "write_s": 0.0,
                         "process_s": written - process_started}
    if out_dir is not None:
        _write(out_dir, scenario, logs, summary, station, meshcat,
               lambda: summary["timing"].update(
                   write_s=time.perf_counter() - written,
                   process_s=time.perf_counter() - process_started))


def _summarize(scenario, name, closed, logs, wall, **kw):
    """summarize in the closed loop's task frame; a plane task's run also
    carries the plane's measures ("tilted_plane": diagrams.results.plane_measures),
    a raster over a plane its map ("stiffness_map": stiffness_map_measures)."""
    summary = summarize(scenario, name, logs, wall, closed.directions, closed.truth, **kw)
    if closed.task.frame == "plane":
        summary["tilted_plane"] = plane_measures(closed.task, logs, summary["truth"])
        if closed.task.raster and getattr(closed.station, "stiffness_field", None):
            summary["stiffness_map"] = stiffness_map_measures(closed.task, closed.station, logs)
    return summary


# scenario.yaml's comment line that keeps the run's name (a rerun from the
# file reports the original scenario's name, not "scenario").
_NAME_LINE = re.compile(r"^# name: (.+)$", re.MULTILINE)


def write_scenario(path: str | os.PathLike, scenario: Scenario, name: str,
                   source: str | None = None, scenario_text: str | None = None) -> Path:
    """Write the resolved scenario, every field, as YAML that load_scenario
    reads back equal (floats round-trip exactly). A header of comments says
    where it came from and keeps `name` (read back by `scenario_name`). A
    relative model file path is made absolute, so that the file reruns from
    any directory."""
    env = scenario.environment
    if isinstance(env, SurfaceModel) and env.model.endswith(MODEL_FILE_SUFFIXES) and \
            os.path.isfile(env.model):
        scenario = dataclasses.replace(scenario, environment=dataclasses.replace(
            env, model=os.path.abspath(env.model)))

    def one_line(text):
        return " ".join(str(text).split())
    header = [f"# The resolved scenario of a run, every field (from {one_line(source or name)}"
              + (f", overridden by {json.dumps(one_line(scenario_text))})." if scenario_text
                 else ")."),
              "# Rerun it with: scripts/simulate.py THIS_FILE [--out DIR]",
              f"# name: {one_line(name)}"]
    path = Path(path)
    path.write_text("\n".join(header) + "\n" + dump(scenario))
    return path


def scenario_name(scenario: str) -> str:
    """The name a run of `scenario` (a name or a YAML file) reports: a file's
    recorded name (the `# name:` line that write_scenario writes), else the
    file's name without its extension; a name as it is."""
    if os.path.isfile(scenario):
        try:
            with open(scenario) as f:
                head = "".join(line for _, line in zip(range(10), f))
        except (OSError, UnicodeDecodeError):
            head = ""
        found = _NAME_LINE.search(head)
        if found:
            return found.group(1).strip()
    return os.path.splitext(os.path.basename(scenario))[0]


def _write(out_dir, scenario, logs, summary, station, meshcat, before_summary=None):
    """scenario.yaml, log.npz, the figures, replay.html (with a recording
    Meshcat) and summary.json in out_dir (before_summary() called just
    before it is written)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    write_scenario(out / "scenario.yaml", scenario, summary["scenario"],
                   summary.get("scenario_source"), summary.get("scenario_text"))
    reading = np.nan_to_num(logs["measured_force"])
    mode = (np.linalg.norm(reading, axis=1) > 0).astype(float)
    save_log(out / "log.npz", control_mode=mode, **logs)
    if len(logs["time"]) > 1:
        with np.errstate(all="ignore"):  # a diverged run's logs are plotted as they are
            summary["figures"] = [p.name for p in write_figures(
                logs, summary, out, zoom_s=max(0.06, 100 * scenario.estimator.period),
                # an axis down in the world (the UR10's task z), or a plane's
                # depth: its figures plot heights
                world_down_axes=station.task.world_down)]
    else:
        summary["figures"] = []
    if meshcat is not None:
        frame_tool_and_surface(meshcat, station.station)
        (out / "replay.html").write_text(replay_html(meshcat, summary))
        summary["replay"] = "replay.html"
    if before_summary is not None:
        before_summary()
    with open(out / "summary.json", "w") as f:
        json.dump(_finite_or_null(summary), f, indent=2, allow_nan=False)


def save_log(path, **arrays) -> None:
    """arrays as a .npz file that np.load reads, deflated at zlib's fastest
    level: a long run's log (sim 2's 150000 samples) is written 2.5x faster
    than by np.savez_compressed's default level, at a few percent more
    bytes."""
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED, compresslevel=1) as archive:
        for name, value in arrays.items():
            with archive.open(f"{name}.npy", "w", force_zip64=True) as f:
                np.lib.format.write_array(f, np.asanyarray(value), allow_pickle=False)


def _finite_or_null(value):
    """The summary with every non-finite number (a diverged run's) as null,
    so that summary.json stays standard JSON."""
    if isinstance(value, dict):
        return {key: _finite_or_null(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite_or_null(item) for item in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value

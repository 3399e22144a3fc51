"""Over which environment stiffness does the experiments' 0.01 s speed loop
settle, with the paper's fixed gains and with the gain schedule on the
estimate? (docs/stiffness_range.md)

Runs the scenario with the plate's stiffness (environment.stiffness,
k = E A / H) swept from 3e3 to 1e6 N/m (the plate's 100 mm deep layer
carries k H, 300 N and more, far above F_d), with the paper's fixed gains,
with the gain schedule on the estimate (told the stiffest swept k as
max_expected_stiffness), and with the schedule and the guarded approach;
prints per stiffness the worst force error over the last second, the
overshoot, the contact losses after detection (the true force falling to
zero), the reading's drops under the threshold and the run's verdict. Then
the desired force swept at FORCE_STIFFNESSES, with the paper's gains and with
the schedule and the guarded approach.
"""

import sys
import time
from pathlib import Path

import numpy as np

from campaigns.provenance import page_header
from diagrams.results import summarize
from diagrams.run import SimulationError, simulate
from diagrams.controllers import approach_speed
from diagrams.scenario import ScenarioError, load_scenario
from systems import gain_schedule as gs

SETTLED = 0.05  # worst |F - F_d| / F_d over the last second
STIFFNESS = (3.0e3, 1.0e6)  # N/m, the swept range
# The desired-force sweep's plate stiffnesses (N/m) and controllers.
FORCE_STIFFNESSES = (1.0e4, 1.0e5, 1.0e6)
FORCE_SERIES = ("paper", "estimate, guarded")
# The compared controllers: label -> controller overrides.
SERIES = {
    "paper": "",
    "estimate": "gain_schedule: estimate, max_expected_stiffness: {k_max:.6g}",
    "estimate, guarded": "gain_schedule: estimate, max_expected_stiffness: {k_max:.6g}, "
                         "guarded_approach: true",
}


def measure(scenario):
    """(worst relative force error over the last second, overshoot, contact
    losses (the true force falling to zero after detection), verdict,
    reading drops after detection) of one run."""
    try:
        station, logs, wall = simulate(scenario)
    except SimulationError as e:
        return float("nan"), float("nan"), 0, e.verdict, 0
    summary = summarize(scenario, "stiffness_range", logs, wall, station.axes, station.truth)
    fd = scenario.controller.desired_force[2]
    t, f = logs["time"], logs["true_force"][:, 2]
    last = t >= t[-1] - 1.0
    worst = float(np.abs(f[last] - fd).max() / fd)
    detected = np.nan_to_num(logs["measured_force"][:, 2]) != 0.0
    det = int(np.argmax(detected)) if detected.any() else len(t)
    losses = int(np.count_nonzero((f[det:-1] > 0.0) & (f[det + 1:] <= 0.0)))
    return (worst, summary["force_overshoot"][0], losses, summary["verdict"],
            summary["reading_drops"][0])


def plot_worst(plt, path, series, xlabel, title):
    """A log-log figure at `path` of each series' worst force error against
    its swept value: series maps a label to (rows, style), rows of (x,
    worst, overshoot, losses, verdict); runs not settled get a red x."""
    fig, ax = plt.subplots(figsize=(6.5, 4))
    for label, (data, style) in series.items():
        xs = np.array([r[0] for r in data])
        worst = np.nan_to_num(np.array([r[1] for r in data]), nan=10.0)
        ax.loglog(xs, 100 * np.maximum(worst, 1e-4), style, label=label)
        for r, w in zip(data, worst):
            if r[4] != "settled":
                ax.plot(r[0], 100 * max(w, 1e-4), "rx", ms=10)
    ax.axhline(100 * SETTLED, color="k", ls="--", lw=0.8, label="5 %")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("worst |F - F_d| / F_d over the last second [%]")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(f"figure: {path}")


def run_one(scenario_name, label, k, fd=None):
    """measure() of the scenario with controller `label` (SERIES) on a plate
    of stiffness k (and desired force fd, N, if given); prints a line."""
    controller = SERIES[label].format(k_max=STIFFNESS[1])
    if fd is not None:
        controller = ", ".join(c for c in (controller, f"desired_force: [0, 0, {fd:g}]") if c)
    text = (f"{{controller: {{{controller}}}, " if controller else "{") + \
        f"environment: {{stiffness: {k:.6g}}}}}"
    try:
        scenario = load_scenario(scenario_name, text)
        # Long enough to reach the surface at the (guarded) approach speed
        # and settle for the scenario's time after it.
        reach = scenario.station.start_gap / approach_speed(scenario)
        if reach > 0.5 * scenario.simulation_duration:
            duration = reach + scenario.simulation_duration
            scenario = load_scenario(scenario_name,
                                     text[:-1] + f", simulation_duration: {duration:.6g}}}")
    except ScenarioError:
        if fd is None:
            raise
        # A force the plate model cannot hold (or the sensor cannot read) is
        # refused by validation: recorded, not run.
        print(f"{label:18s} k = {k:9.0f} N/m  F_d = {fd:5g} N  refused", flush=True)
        return float("nan"), float("nan"), 0, "refused", 0
    worst, overshoot, losses, verdict, drops = measure(scenario)
    print(f"{label:18s} k = {k:9.0f} N/m" + (f"  F_d = {fd:5g} N" if fd is not None else "")
          + f"  worst force error over the last second {100 * worst:7.1f} %  overshoot "
          f"{100 * overshoot:6.1f} %  contact losses {losses:4d}  reading drops {drops:4d}  "
          f"verdict {verdict}", flush=True)
    return worst, overshoot, losses, verdict, drops


def study(scenario_name="ur10_aluminium_plate", points=11,
          desired_forces=(10, 30, 50, 100, 150), out="out/stiffness_range", doc=None,
          command="scripts/stiffness_range.py"):
    """Both sweeps, a line printed per run; the figures stiffness_range.png and
    force_range.png in `out`, with `doc` the page. Returns the rows of both
    sweeps. Raises ScenarioError for a scenario the sweep cannot load."""
    started = time.perf_counter()
    stiffnesses = np.geomspace(*STIFFNESS, points)
    rows = {label: [] for label in SERIES}
    forces = {(label, k): [] for label in FORCE_SERIES for k in FORCE_STIFFNESSES}
    for label in SERIES:
        for k in stiffnesses:
            rows[label].append((k, *run_one(scenario_name, label, k)))
        ok = [r[0] for r in rows[label] if r[4] == "settled"]
        print(f"{label}: settles for k in [{min(ok):.0f}, {max(ok):.0f}] N/m" if ok
              else f"{label}: settles nowhere")
    for (label, k), data in forces.items():
        for fd in desired_forces:
            data.append((fd, *run_one(scenario_name, label, k, fd)))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    series = {label: (data, "o-") for label, data in rows.items()}
    plot_worst(plt, out / "stiffness_range.png", series,
               "environment stiffness k = E A / H [N/m]",
               f"{scenario_name}: where the 0.01 s speed loop settles (x: not)")
    series = {f"{label}, k = {k:.0e} N/m": (data, "o-" if label == "paper" else "s--")
              for (label, k), data in forces.items()}
    plot_worst(plt, out / "force_range.png", series, "desired force F_d [N]",
               f"{scenario_name}: the desired force swept (x: not settled)")
    if doc:
        lines = page_header("Where the UR10's speed loop settles", command,
                            time.perf_counter() - started) + [
            f"`{scenario_name}` with the plate's stiffness swept (`environment.stiffness`), "
            "F_d = 50 N at the scenario's 0.03 m/s approach, 0.01 s speed loop. Three "
            "controllers: the paper's fixed gains; `controller.gain_schedule: estimate` "
            f"(`max_expected_stiffness` {STIFFNESS[1]:g} N/m, the stiffest swept); and the "
            "schedule with `guarded_approach: true` (the approach slowed so that the impact "
            "bound beta + k v (T + latency) stays below F_d; docs/controller.md). Worst error: "
            "the true force's largest deviation from F_d over the last second. Where the "
            "guarded approach needs more than half the scenario's duration to cover "
            "`ur10.start_gap`, the run is that much longer. Contact losses: the true force "
            "falling to zero after detection (the probe leaving the plate); reading drops: the "
            "thresholded reading falling back to zero with the probe still pressing. The sweep "
            "starts at 3e3 N/m, the softest plate whose 100 mm compliant layer carries 300 N "
            "(k H, models/README.md); the balloons (docs/balloon.md) are softer.", "",
            "The impact bound is beta + k v (T + latency) at the scenario's approach speed "
            "(T the sensor's and the loop's period, the latency one loop period): where it "
            "exceeds F_d (bold) no gains avoid the overshoot at that speed, and only the "
            "guarded approach's slower one does.", "",
            "| k [N/m] | impact bound [N] | " + " | ".join(
                f"{label}: worst, overshoot, losses, drops, verdict" for label in SERIES) + " |",
            "|---|---|" + "---|" * len(SERIES)]
        base = load_scenario(scenario_name)
        period = max(base.controller.period, base.sensor.period)
        for i, k in enumerate(stiffnesses):
            cells = [f"{100 * r[1]:.1f} %, {100 * r[2]:.1f} %, {r[3]}, {r[5]}, {r[4]}"
                     for r in (rows[label][i] for label in SERIES)]
            bound = gs.impact_force_bound(base.sensor.threshold, k, base.task.approach_speed,
                                          period, base.controller.period)
            mark = f"**{bound:.0f}**" if bound > base.controller.desired_force[2] \
                else f"{bound:.0f}"
            lines.append(f"| {k:.3g} | {mark} | " + " | ".join(cells) + " |")
        lines += ["", "![stiffness range](figures/ur10_stiffness_range.png)", "",
                  "## The desired force swept", "",
                  f"F_d from {min(desired_forces):g} to {max(desired_forces):g} N on plates of "
                  + ", ".join(f"{k:.0e}" for k in FORCE_STIFFNESSES)
                  + " N/m, with the paper's gains and with the schedule and the guarded "
                  "approach (`max_expected_stiffness` as above; why the softest plate's row at "
                  "the smallest F_d may not settle: docs/design.md, \"The force branch's gain "
                  "schedule\").", "",
                  "| F_d [N] | " + " | ".join(f"{label}, k = {k:.0e}"
                                             for label, k in forces) + " |",
                  "|---|" + "---|" * len(forces)]
        for i, fd in enumerate(desired_forces):
            cells = [f"{100 * r[1]:.1f} %, {100 * r[2]:.1f} %, {r[3]}, {r[5]}, {r[4]}"
                     for r in (data[i] for data in forces.values())]
            lines.append(f"| {fd:g} | " + " | ".join(cells) + " |")
        lines += ["", "Each cell: worst error over the last second, overshoot, contact losses, "
                  "reading drops, verdict.", "", "![force range](figures/ur10_force_range.png)", ""]
        Path(doc).write_text("\n".join(lines))
        print(f"wrote {doc}", file=sys.stderr)
    return rows, forces

"""The hybrid controller's two gain schedules, "paper" and "estimate",
compared (docs/controller.md; the derivation: docs/design.md, "The force
branch's gain schedule").

(a) Linearises (Drake's Linearize) a one-axis point-mass contact loop, the
plant's exact in-contact step with the force branch, at its equilibrium, and
plots the largest discrete eigenvalue magnitude against the environment
stiffness k for both schedules; (b) sweeps the point mass of paper_sim1 (its
approach, all three axes set to one surface) over k from 1e2 to 1e6 N/m
(log-spaced) and b in {0, 25, 50} N s/m with both schedules, and reports per
axis whether the force settled within 2 % of F_d, its overshoot, the contact
losses after detection (the true force falling to zero: the probe left the
surface) and the reading's drops under the sensor's threshold with the probe
still in the surface, marking where the impact bound beta + k v T already
exceeds F_d; (c) runs paper_sim1 and its stiff variant with both schedules
and the guarded approach.
"""

import multiprocessing
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from pydrake.symbolic import Variable
from pydrake.systems.primitives import Linearize, SymbolicVectorSystem

from campaigns.provenance import page_header
from diagrams.run import SimulationError, run, simulate
from diagrams.scenario import SafetyConfig, load_scenario
from systems import gain_schedule as gs
from systems.hybrid_controller import force_control
from systems.point_mass_plant import exact_step

AXES = "xyz"
DAMPINGS = (0.0, 25.0, 50.0)
SETTLED = 0.02  # |F - F_d| / F_d over the last SETTLE_WINDOW seconds
SETTLE_WINDOW = 0.1
STIFF = "{environment: {stiffness: [2.0e5, 2.0e5, 2.0e5]}}"
SOFT = ("{simulation_duration: 3.0, environment: {stiffness: [1.0e3, 1.0e3, 1.0e3], "
        "damping: [25.0, 25.0, 25.0]}}")


# -- (a) linearisation -------------------------------------------------------

def contact_loop_matrix(k: float, b: float, mass: float, period: float, kp2: float,
                        b_sem: float, fd: float = 10.0, pe: float = 0.0,
                        tolerance: float = 1e-6) -> np.ndarray:
    """The discrete A matrix of Drake's Linearize of the one-axis contact
    loop: the point-mass plant's exact in-contact step under the hybrid
    controller's force branch, on a Kelvin-Voigt surface F = k x + b x', at
    its equilibrium x = F_d / k; the state [p, p'] one `period` later, the
    force branch's command held over it."""
    p, v = Variable("p"), Variable("v")
    fc = force_control(fd, k * (p - pe) + b * v, kp2, b_sem, v)
    d1, v1 = exact_step(p - pe, v, fc, k, b, mass, period)
    loop = SymbolicVectorSystem(state=[p, v], dynamics=[pe + d1, v1], time_period=period)
    context = loop.CreateDefaultContext()
    context.SetDiscreteState([pe + fd / k, 0.0])
    return Linearize(loop, context, equilibrium_check_tolerance=tolerance).A()


def linearized_radius(k, b, mass, period, kp2, b_sem, fd=10.0, pe=0.0):
    """The largest |eigenvalue| of Drake's Linearize of the one-axis loop
    (contact_loop_matrix)."""
    A = contact_loop_matrix(k, b, mass, period, kp2, b_sem, fd, pe)
    return float(np.max(np.abs(np.linalg.eigvals(A))))


def eigenvalue_figure(scenario, path):
    """|z|max against k: the paper's gains of each axis (b_sem = b_f: at the
    equilibrium p = p_fd, b_v = 0), the schedule with the estimate exact, and
    the schedule's gains before an estimate (k_max) on that surface."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    c, T, b = scenario.controller, scenario.station.time_step, 10.0
    w = c.target_bandwidth or gs.default_bandwidth(T, c.damping_ratio)
    ks = np.geomspace(1e2, 1e6, 41)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for i in range(3):
        ax.semilogx(ks, [linearized_radius(k, b, c.mass, T, c.kp2[i], c.bf[i]) for k in ks],
                    label=f"paper, {AXES[i]} gains (k_p2 = {c.kp2[i]:g}, b_sem = b_f)")
    args = (c.max_expected_stiffness, c.mass, T, c.damping_ratio, w)
    ax.semilogx(ks, [linearized_radius(k, b, c.mass, T, *gs.scheduled_gains(k, b, True, *args))
                     for k in ks], "k", lw=2, label="estimate, k and b exact")
    pre = gs.scheduled_gains(0.0, 0.0, False, *args)
    ax.semilogx(ks, [linearized_radius(k, b, c.mass, T, *pre) for k in ks], "k--",
                label=f"estimate, before an estimate (k_max = {c.max_expected_stiffness:g})")
    ax.axhline(1.0, color="r", lw=0.8)
    ax.set_ylim(0.0, 1.6)
    ax.set_xlabel("environment stiffness k [N/m] (b = 10 N s/m)")
    ax.set_ylabel("largest |eigenvalue| of the linearised loop")
    ax.set_title(f"sampled contact loop at T = {T:g} s, M = {c.mass:g} kg (Drake Linearize)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# -- (b) the sweep -----------------------------------------------------------

def axis_metrics(scenario, logs):
    """Per axis: settled, overshoot, contact losses (the true force to zero after
    detection), reading drops (a nonzero reading followed by zero), the first
    reading's force and the
    speed just before it, the peak force; and whether the run was stopped."""
    t, f = logs["time"], logs["true_force"]
    reading = np.nan_to_num(logs["measured_force"])
    fd = np.asarray(scenario.controller.desired_force, float)
    touching = np.linalg.norm(reading, axis=1) > 0
    complete = t[-1] >= scenario.simulation_duration - 1e-9
    out = []
    if not touching.any():
        return [dict(settled=False, overshoot=None, losses=0, drops=0, first=None, speed=None,
                     peak=None, stopped=not complete, detected=False)] * 3
    det = int(np.argmax(touching))
    last = t >= t[-1] - SETTLE_WINDOW
    for i in range(3):
        on = reading[det:, i] != 0.0
        out.append(dict(
            settled=bool(complete and np.all(np.abs(f[last, i] - fd[i]) <= SETTLED * fd[i])),
            overshoot=float(max(0.0, f[det:, i].max() - fd[i]) / fd[i]),
            losses=int(np.count_nonzero((f[det:-1, i] > 0.0) & (f[det + 1:, i] <= 0.0))),
            drops=int(np.count_nonzero(on[:-1] & ~on[1:])),
            first=float(f[det, i]), speed=float(logs["state"][max(det - 1, 0), 3 + i]),
            peak=float(f[det:, i].max()), stopped=not complete, detected=True))
    return out


def one_run(job):
    """Worker: one sweep point, (schedule, k, b) -> per-axis metrics."""
    schedule, k, b, duration = job
    text = (f"{{simulation_duration: {duration}, controller: {{gain_schedule: {schedule}}}, "
            f"environment: {{stiffness: [{k:.6g}, {k:.6g}, {k:.6g}], "
            f"damping: [{b:g}, {b:g}, {b:g}]}}}}")
    scenario = load_scenario("paper_sim1", text)
    try:
        _, logs, _ = simulate(scenario)
    except SimulationError as e:
        logs = e.logs
    return job, axis_metrics(scenario, logs)


def sweep(points, duration, jobs):
    ks = np.geomspace(1e2, 1e6, points)
    work = [(s, float(k), b, duration) for s in ("paper", "estimate") for k in ks
            for b in DAMPINGS]
    with ProcessPoolExecutor(jobs, mp_context=multiprocessing.get_context("spawn")) as ex:
        return list(ex.map(one_run, work)), ks


def sweep_figure(results, ks, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8), sharey=True)
    for i, ax in enumerate(axes):
        for schedule, style in (("paper", "C3"), ("estimate", "C0")):
            for b, marker in zip(DAMPINGS, "o^s"):
                rows = [(job[1], m[i]) for job, m in results
                        if job[0] == schedule and job[2] == b]
                ax.loglog([r[0] for r in rows],
                          [100 * max(r[1]["overshoot"] or 0.0, 1e-3) for r in rows],
                          color=style, marker=marker, ms=4, lw=1,
                          label=f"{schedule}, b = {b:g}")
                bad = [r for r in rows if not r[1]["settled"]]
                ax.plot([r[0] for r in bad], [100 * max(r[1]["overshoot"] or 0.0, 1e-3)
                                              for r in bad], "x", color="k", ms=8)
        ax.set_title(f"axis {AXES[i]}")
        ax.set_xlabel("k [N/m]")
    axes[0].set_ylabel("force overshoot [%] (x: not settled within 2 %)")
    axes[0].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# -- (c) named scenarios -----------------------------------------------------

def named_runs():
    """The summaries of the named runs: (name, schedule, scenario text, summary)."""
    cases = [
        ("paper_sim1", "paper", "{}"),
        ("paper_sim1", "estimate", "{controller: {gain_schedule: estimate}}"),
        ("paper_sim1, k = 2e5", "paper", STIFF),
        ("paper_sim1, k = 2e5", "estimate",
         STIFF[:-1] + ", controller: {gain_schedule: estimate}}"),
        ("paper_sim1, k = 2e5, 6 s", "estimate, guarded (k_max = 2e5)",
         STIFF[:-1] + ", simulation_duration: 6.0, controller: {gain_schedule: estimate, "
         "guarded_approach: true, max_expected_stiffness: 2.0e5}}"),
        ("paper_sim1, k = 1e3, b = 25", "estimate", SOFT[:-1] + ", controller: "
         "{gain_schedule: estimate}}"),
        ("paper_sim1, k = 1e3, b = 25", "estimate, contact_switch: hold", SOFT[:-1]
         + ", controller: {gain_schedule: estimate, contact_switch: hold}}"),
        ("paper_sim2", "paper", "{}"),
        ("paper_sim2", "estimate", "{controller: {gain_schedule: estimate}}"),
        ("paper_sim2", "estimate, contact_switch: hold",
         "{controller: {gain_schedule: estimate, contact_switch: hold}}"),
    ]
    out = []
    for name, schedule, text in cases:
        s = run(load_scenario(name.split(",")[0], text), name, progress=None)
        out.append((name, schedule, text, s))
    return out


# -- the page ----------------------------------------------------------------

FIGURES = ("gain_schedule_eigenvalues.png", "gain_schedule_sweep.png")


def fmt(values, scale=1.0, spec="{:.1f}"):
    return ", ".join("-" if v is None else spec.format(scale * v) for v in values)


def sweep_table(results, ks, scenario):
    c, T, beta = scenario.controller, scenario.station.time_step, scenario.sensor.threshold
    lines = ["| k [N/m] | b | axis | impact bound beta + k v T [N] (F_d) | paper: settled, "
             "overshoot, contact losses, reading drops | estimate: settled, overshoot, "
             "contact losses, reading drops |",
             "|---|---|---|---|---|---|"]
    by = {(job[0], job[1], job[2]): m for job, m in results}
    for k in ks:
        for b in DAMPINGS:
            for i in range(3):
                cells = []
                for schedule in ("paper", "estimate"):
                    m = by[(schedule, float(k), b)][i]
                    if not m["detected"]:
                        cells.append("no contact")
                        continue
                    cells.append(f"{'yes' if m['settled'] else 'no'}, "
                                 f"{100 * m['overshoot']:.1f} %, {m['losses']}, {m['drops']}"
                                 + (" (protective stop)" if m["stopped"] else ""))
                v = by[("paper", float(k), b)][i]["speed"] or 0.0
                bound = gs.impact_force_bound(beta, k, v, T)
                mark = " **> F_d**" if bound > c.desired_force[i] else ""
                lines.append(f"| {k:.3g} | {b:g} | {AXES[i]} | {bound:.1f} "
                             f"({c.desired_force[i]:g}){mark} | {cells[0]} | {cells[1]} |")
    return "\n".join(lines)


def bound_check(results, scenario):
    """The first reading's force against beta + k v T, and (estimate
    schedule) the peak against the larger of F_d and the bound with the
    braking term, over the sweep."""
    c, T, beta = scenario.controller, scenario.station.time_step, scenario.sensor.threshold
    w = c.target_bandwidth or gs.default_bandwidth(T, c.damping_ratio)
    braking = gs.braking_time(gs.pre_estimate_bandwidth(w, c.max_expected_stiffness, c.mass),
                              c.damping_ratio)
    first, peak = [], []
    for job, metrics in results:
        for m in metrics:
            if m["detected"] and m["speed"] and m["speed"] > 0:
                first.append(m["first"] / gs.impact_force_bound(beta, job[1], m["speed"], T))
                if job[0] == "estimate":
                    fd = c.desired_force[metrics.index(m)]
                    peak.append(m["peak"] / max(fd, gs.impact_force_bound(
                        beta, job[1], m["speed"], T, 0.0, braking)))
    return max(first), max(peak), braking


def named_table(named):
    """The named runs' summaries as a Markdown table."""
    rows = ["| run | schedule | verdict | force overshoot (x, y, z) | reading drops "
            "after detection | settled at [s] | converged at [s] | k estimate [N/m] | "
            "b estimate [N s/m] |",
            "|---|---|---|---|---|---|---|---|---|"]
    for name, schedule, text, s in named:
        stop = " (protective stop)" if s.get("verdict") == "protective_stop" else ""
        rows.append(
            f"| {name} | {schedule} | {s['verdict']} | {fmt(s['force_overshoot'], 100)} %{stop} | "
            f"{fmt(s['reading_drops'], 1, '{:.0f}')} | "
            f"{fmt(s['force_settling_time_s'], 1, '{:.4f}')} | "
            f"{fmt(s['convergence_time_s'], 1, '{:.4f}')} | "
            f"{fmt(s['estimate']['k'], 1, '{:.6g}')} | {fmt(s['estimate']['b'], 1, '{:.4g}')} |")
    return "\n".join(rows)


def page(command, points, duration, wall, results, ks, named, scenario):
    """docs/controller.md: the figures and tables; the derivation is docs/design.md's."""
    first_ratio, peak_ratio, braking = bound_check(results, scenario)
    header = "\n".join(page_header("The force branch's gain schedule", command, wall))
    return f"""{header}

`controller.gain_schedule: paper` (the default) keeps eqs. (4)-(6) with the scenario's fixed
gains; `estimate` computes the force branch's `k_p2` and `b_sem` every sample from the
estimator's `stiffness` and `damping` outputs (`systems/gain_schedule.py`). The derivation, the
sampled-data stability conditions, the impact bound, the guarded approach and what these
measurements show: docs/design.md, "The force branch's gain schedule".

![eigenvalues](figures/{FIGURES[0]})

The one-axis loop linearised (Drake `Linearize`): the plant's exact in-contact step under the
force branch, at its equilibrium, T = {scenario.station.time_step:g} s,
M = {scenario.controller.mass:g} kg.

## The impact bound, measured

Over the sweep below: the first reading's force reached at most {100 * first_ratio:.2f} % of
`beta + k v T`, and the peak with the `estimate` schedule at most {100 * peak_ratio:.1f} % of the
larger of `F_d` and the bound with the braking time `t_b` ({1e3 * braking:.3f} ms here).

## Results

### Named runs (`diagrams.run.run`, full summaries)

{named_table(named)}

### Sweep: paper_sim1's approach, all three axes on one surface

`--points {points}` stiffnesses from 1e2 to 1e6 N/m (log-spaced), b in {{0, 25, 50}}
N s/m, `simulation_duration` {duration:g} s (contact at about 1 s; settled: within 2 % of `F_d`
over the last {SETTLE_WINDOW:g} s), safety limits at their defaults (the protective stop's
`max_penetration`, {SafetyConfig().max_penetration:g} m, trips where `F_d / k` is deeper).
Approach speeds at contact: x 0.1, y and z 0.02 m/s.

![sweep](figures/{FIGURES[1]})

{sweep_table(results, ks, scenario)}
"""


def study(points=9, duration=6.0, jobs=2, doc="docs/controller.md", figures="docs/figures",
          command="scripts/gain_schedule_study.py", progress=print):
    """Draw the figures into `figures`, run the sweep and the named runs,
    write the page `doc`; `progress` gets a line per step. Returns the
    named runs."""
    started = time.perf_counter()
    scenario = load_scenario("paper_sim1")
    fig_dir = Path(figures)
    fig_dir.mkdir(parents=True, exist_ok=True)
    paths = [fig_dir / name for name in FIGURES]
    eigenvalue_figure(scenario, paths[0])
    progress(f"figure: {paths[0]}")
    results, ks = sweep(points, duration, jobs)
    sweep_figure(results, ks, paths[1])
    progress(f"figure: {paths[1]}")
    named = named_runs()
    for name, schedule, _, s in named:
        progress(f"{name} [{schedule}]: overshoot {fmt(s['force_overshoot'], 100)} %, "
                 f"losses {s['reading_drops']}, "
                 f"converged {s['convergence_time_s']}")
    wall = time.perf_counter() - started
    Path(doc).parent.mkdir(parents=True, exist_ok=True)
    Path(doc).write_text(page(command, points, duration, wall, results, ks, named, scenario))
    progress(f"page: {doc} ({wall:.0f} s)")
    return named

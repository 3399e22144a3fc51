#!/usr/bin/env python3
"""The hybrid controller's two gain schedules, "paper" and "estimate", compared.

  python scripts/gain_schedule_study.py [--points 9] [--duration 6] [--jobs 2]
                                        [--doc docs/controller.md] [--figures docs/figures]

(a) Linearises (Drake's Linearize) a one-axis point-mass contact loop, the
plant's exact in-contact step with the force branch, at its equilibrium and
plots the largest discrete eigenvalue magnitude against the environment
stiffness k for both schedules; (b) sweeps the point mass of paper_sim1 (its
approach, all three axes set to one surface) over k from 1e2 to 1e6 N/m
(log-spaced, --points values) and b in {0, 25, 50} N s/m with both schedules,
and reports per axis whether the force settled within 2 % of F_d, its
overshoot, the contact losses after detection (the true force falling to
zero: the probe left the surface) and the reading's drops under the
sensor's threshold with the probe still in the surface, marking where the impact
bound beta + k v T already exceeds F_d; (c) runs paper_sim1 and its stiff
variant with both schedules and the guarded approach. Writes the figures and
the page --doc (the derivation, the bound stated and measured, the tables,
the command, commit and date). About 6 minutes on 2 cores at the defaults.
"""

import argparse
import multiprocessing
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

import numpy as np  # noqa: E402

from diagrams.provenance import page_header  # noqa: E402
from diagrams.scenario import SafetyConfig  # noqa: E402
from systems import gain_schedule as gs  # noqa: E402

AXES = "xyz"
DAMPINGS = (0.0, 25.0, 50.0)
SETTLED = 0.02  # |F - F_d| / F_d over the last SETTLE_WINDOW seconds
SETTLE_WINDOW = 0.1
STIFF = "{environment: {stiffness: [2.0e5, 2.0e5, 2.0e5]}}"
SOFT = ("{simulation_duration: 3.0, environment: {stiffness: [1.0e3, 1.0e3, 1.0e3], "
        "damping: [25.0, 25.0, 25.0]}}")


# -- (a) linearisation -------------------------------------------------------

def linearized_radius(k, b, mass, period, kp2, b_sem, fd=10.0, pe=0.0):
    """The largest |eigenvalue| of Drake's Linearize of the one-axis loop
    (diagrams.contact_linearization)."""
    from diagrams.contact_linearization import contact_loop_matrix
    A = contact_loop_matrix(k, b, mass, period, kp2, b_sem, fd, pe)
    return float(np.max(np.abs(np.linalg.eigvals(A))))


def eigenvalue_figure(scenario, path):
    """|z|max against k: the paper's gains of each axis (b_sem = b_f: at the
    equilibrium p = p_fd, b_v = 0), the schedule with the estimate exact, and
    the schedule's gains before an estimate (k_max) on that surface."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    c, T, b = scenario.controller, scenario.plant.time_step, 10.0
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
    from diagrams.run import SimulationError, simulate
    from diagrams.scenario import load_scenario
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
    from diagrams.run import run
    from diagrams.scenario import load_scenario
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

def fmt(values, scale=1.0, spec="{:.1f}"):
    return ", ".join("-" if v is None else spec.format(scale * v) for v in values)


def sweep_table(results, ks, scenario):
    c, T, beta = scenario.controller, scenario.plant.time_step, scenario.sensor.threshold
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
    c, T, beta = scenario.controller, scenario.plant.time_step, scenario.sensor.threshold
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


def write_page(path, argv, points, duration, wall, results, ks, named, scenario, figures):
    c, T = scenario.controller, scenario.plant.time_step
    w = c.target_bandwidth or gs.default_bandwidth(T, c.damping_ratio)
    first_ratio, peak_ratio, braking = bound_check(results, scenario)
    named_rows = ["| run | schedule | verdict | force overshoot (x, y, z) | reading drops "
                  "after detection | settled at [s] | converged at [s] | k estimate [N/m] | "
                  "b estimate [N s/m] |",
                  "|---|---|---|---|---|---|---|---|---|"]
    for name, schedule, text, s in named:
        stop = " (protective stop)" if s.get("verdict") == "protective_stop" else ""
        named_rows.append(
            f"| {name} | {schedule} | {s['verdict']} | {fmt(s['force_overshoot'], 100)} %{stop} | "
            f"{fmt(s['contact_losses_after_detection'], 1, '{:.0f}')} | "
            f"{fmt(s['force_settling_time_s'], 1, '{:.4f}')} | "
            f"{fmt(s['convergence_time_s'], 1, '{:.4f}')} | "
            f"{fmt(s['estimate']['k'], 1, '{:.6g}')} | {fmt(s['estimate']['b'], 1, '{:.4g}')} |")
    command = " ".join(["scripts/gain_schedule_study.py", *argv])
    header = "\n".join(page_header("The force branch's gain schedule", command, wall))
    page = f"""{header}

`controller.gain_schedule: paper` (the default) keeps eqs. (4)-(6) with the scenario's fixed
`kp2`, `bf`, `virtual_damping_gain`, `max_virtual_damping`. `estimate` computes the force
branch's `k_p2` and `b_sem` (which replaces `b_f + b_v`) every sample from the estimator's
`stiffness` and `damping` outputs (`systems/gain_schedule.py`, used by `HybridController`).

## The loop and its gains

In contact, the force branch `F_c = F_d + k_p2 (F_d - F) - b_sem p'` acting on `M x'' = F_c - F`,
`F = k x + b x'` (x the penetration), is

    M x'' = (1 + k_p2) (F_d - k x - b x') - b_sem x'

with stiffness `(1 + k_p2) k` and damping `(1 + k_p2) b + b_sem`. Matching them to `M w^2` and
`2 zeta w M`:

    1 + k_p2 = M w^2 / k,        b_sem = max(0, 2 zeta w M - (1 + k_p2) b).

The `F_d` feed-forward keeps the equilibrium `x = F_d / k` exact for any `1 + k_p2 > 0`, so on a
surface stiffer than `M w^2`, `k_p2` lies in (-1, 0): the controller softens the loop.

* **The force's zero.** `F = k x + b x'` has a zero at `s = -k / b`; the critically damped loop's
  force step response is `1 - e^(-w t) (1 + w t (1 - w b / k))`, which overshoots iff `w > k / b`.
  The schedule uses `w = min(w_target, k / b)`.
* **Before an estimate** (an axis's `has_estimate` is 0: the estimators raise it at their first
  accepted fit, never for their prior) the gains
  assume the stiffest environment allowed, `controller.max_expected_stiffness` (default 1e6 N/m),
  with `b = 0`, at `w_0 = min(w, sqrt(k_max / M))`: `1 + k_p2 <= 1` (the unknown damping, which
  enters as `(1 + k_p2) b`, is not amplified) and `b_sem = 2 zeta w_0 M`. An estimate above
  `k_max` is taken as `k_max`.
* **Default bandwidth**: half the largest stable one at the sampling period (below), e.g.
  `w = 0.5 / T` = {w:.0f} rad/s at the point mass's `T` = {T:g} s with `zeta` = {c.damping_ratio:g};
  0.35 of it in the speed mode, whose command passes through the robot's own servo (speedl
  and the joint control), which the discrete model leaves out: on the UR10 at 0.01 s, 70 rad/s.
  At half (100 rad/s) the switch to the first accepted estimate's gains overshot the plate's
  150 N by 30 % at 1e4 N/m (2.8 % at 0.35); at a quarter the loop before the first fit crept
  too slowly to settle a 6e3 N/m plate within the run (docs/stiffness_range.md sweeps the
  stiffness).

## Sampled-data stability conditions

Normalised terms: stiffness `a = T^2 (1 + k_p2) k / M`, explicit damping
`c_x = T ((1 + k_p2) b + b_sem) / M` (the speed mode's implicit `b_sem` instead in
`c_i = T b_sem / M`). Characteristic polynomials (exact for the speed mode; for the force mode
the small-step reading of the exact zero-order hold, the whole loop force sampled and held,
`[T^2 / 2M, T / M]`):

| loop | polynomial | conditions (Jury) | w_max T (b = 0) |
|---|---|---|---|
| force (period 0: the plant samples the command every step) | `z^2 - (2 - a/2 - c_x) z + (1 + a/2 - c_x)` | `c_x < 2` (damping), `a < 2 c_x` (stiffness) | `min(1/zeta, 4 zeta)` |
| force, one period of latency | `z^3 - 2 z^2 + (1 + c_x + a/2) z + (a/2 - c_x)` | Jury's cubic test | bisection |
| speed mode, explicit | `z^2 - (2 - c_x - a) z + (1 - c_x)` | `c_x < 2`, `a + 2 c_x < 4` | `min(1/zeta, 2 (sqrt(zeta^2+1) - zeta))` |
| speed mode, implicit `b_sem` | `(1 + c_i) z^2 - (2 + c_i - c_x - a) z + (1 - c_x)` | `c_x < 2 + c_i`, `a + 2 c_x < 4 + 2 c_i` | `2 (zeta + sqrt(zeta^2+1))` |
| speed mode, implicit, one period of latency (the UR10: the command executes over the next period) | `(1 + c_i) z^3 - (2 + c_i) z^2 + (1 + c_x + a) z - c_x` | with `c_x = 0`: `a < c_i` | `2 zeta` |

`limit_gains` keeps the designed gains inside these with a margin: `c_x <= 0.8 x 2`, and
`1 + k_p2` reduced until the conditions hold for a surface 1 / 0.8 = 1.25 times stiffer than
designed for. Where no `1 + k_p2 > 0` holds at that `b_sem` (the environment's own damping
`(1 + k_p2) b` already past the bound, or `b_sem` past the bound of one period of latency),
`b_sem` follows `1 + k_p2` instead: the whole damping term at 0.8 times the latency's damping
bound `D` (what the conditions leave of it as `a -> 0`: `c_x < 2` without latency, `c_x < 1`
with one period, each `+ c_i` in the speed mode), `b_sem = 0.8 D M / T - (1 + k_p2) b`, and
`1 + k_p2` the largest that holds there. At the default bandwidth the force loop tolerates
a true `k` up to `4 zeta / (w T)` = {4 * c.damping_ratio / (w * T):.0f} times the estimate. `closed_loop_eigenvalues`
gives the exact discrete eigenvalues (the force mode from the plant's exact zero-order-hold
matrices); the tests check the conditions against them (stable at 0.9 `w_max`, unstable at 1.2
`w_max`, for `k` from 1e2 to 1e6 N/m). `controller.target_bandwidth` is refused above
0.8 `w_max`.

![eigenvalues](figures/{figures[0].name})

The figure linearises (Drake `Linearize`) the one-axis loop, the plant's exact in-contact step
under the force branch, at its equilibrium. The paper's sim 1 gains (`b_sem = b_f` there: at
`p = p_fd`, `b_v = 0`) leave the loop lightly damped (|z| near 1) and unstable on stiff
surfaces; the schedule with the estimate exact stays at the designed poles; before an estimate
(`k_max` gains) the loop is stable on every surface up to `k_max`, and slow on soft ones.

## The impact bound and the guarded approach

The first reading above `beta` comes at most one sampling period (plus the command's latency)
after the force crossed `beta`, so at that reading

    F <= beta + k v (T + latency)

and while the loop before an estimate brakes, the probe travels at most `v t_b` further
(`t_b = braking_time(w_0, zeta)`, for `zeta = 1` `1 / (e w_0)`, here {1e3 * braking:.3f} ms), so the peak is
at most `beta + k v (T + latency + t_b)` (neglecting the environment's damping, which helps, and
the feed-forward push). Measured over the sweep: the first reading's force reached at most
{100 * first_ratio:.2f} % of `beta + k v T`, and the peak with the `estimate` schedule at most
{100 * peak_ratio:.1f} % of the larger of `F_d` and the bound with `t_b`. Where `beta + k v T > F_d` (marked in the table)
no controller can avoid an overshoot at that approach speed.

`controller.guarded_approach: true` limits the approach speed so that the peak bound on
`max_expected_stiffness` is at most `(1 - guarded_approach_margin) F_d` (margin default 0.1):

    v_max = ((1 - margin) F_d - beta) / (k_max (T + latency + t_b))

(`T` the slower of the sensor's and the loop's sampling periods, `latency` one controller
period when `period > 0`, `t_b` as above with `gain_schedule: estimate`, 0 with `paper`). On the
point mass the motion branch's speed is limited: eq. (4) is `F_c = M p''_d - k_d (p' - v_ref)`,
`v_ref = p'_d + (k_p1 / k_d)(p_d - p)`; while `|v_ref| > v_max` the branch tracks
`sign(v_ref) v_max` instead (without the feed-forward), so it needs `k_d > 0`. On the UR10 the
approach (the speedl command in free motion) runs at the smaller of `ur10.approach_speed` and
`v_max`. An axis whose `(1 - margin) F_d <= beta` has no such speed: refused.
The guard slows the whole free motion (the surface's position is unknown), so a surface far
away takes long to reach.

## Results

### Named runs (`diagrams.run.run`, full summaries)

{chr(10).join(named_rows)}

### Sweep: paper_sim1's approach, all three axes on one surface

`--points {points}` stiffnesses from 1e2 to 1e6 N/m (log-spaced), b in {{0, 25, 50}}
N s/m, `simulation_duration` {duration:g} s (contact at about 1 s; settled: within 2 % of `F_d`
over the last {SETTLE_WINDOW:g} s), safety limits at their defaults (the protective stop's
`max_penetration`, {SafetyConfig().max_penetration:g} m, trips where `F_d / k` is deeper).
Approach speeds at contact: x 0.1, y and z 0.02 m/s.

![sweep](figures/{figures[1].name})

{sweep_table(results, ks, scenario)}

What the sweep shows (read the table for the numbers at these points). With the `paper` gains
the force settles only in a band around the paper's surfaces and with environment damping, with
overshoot; without damping, and on stiff surfaces, it overshoots by far more than F_d and bounces
until the protective stop ends the run; on z (`k_p2` = 200) `b` = 50 N s/m makes `(1 + k_p2) b`
too much damping for the 0.2 ms step and it chatters. With `estimate` the force settles without
overshoot on every stiff surface, except on x where the impact bound already exceeds `F_d`
(`v` = 0.1 m/s: the overshoot is the impact, before any estimate; the guarded approach removes
it, named runs above). Where it does not settle within the run, the surface is so soft that
`F_d / k` lies decimetres deep and the contact speed limit below makes the press take seconds.

**Contact losses and reading drops.** A contact loss is the probe leaving the surface (the true
force falls to zero after detection). A reading drop is the thresholded sensor falling back to
zero with the probe still inside: at detection the force is about `beta`, and on a damped
surface part of it is `b v`, which vanishes as the loop brakes. Braking with time constant
`M / b_sem`, the force changes at about `F' = v (k - b b_sem / M)`, negative on every surface
softer than `b b_sem / M` (5e4 N/m for b = 25 N s/m under the 1e6 N/m prior's 2000 N s/m), so no
braking that is safe for the stiffest surface keeps a soft, damped one's reading above `beta`.
With the paper's switch (`controller.contact_switch: flag`, the default) each drop returns the
controller to motion control, which presses again: the reading chatters a few times at first
touch while the probe stays in the surface (the verdict reports it as first-touch chatter, not
as a bounce), and that motion is what lets the estimator separate `k` from `b` early.
`contact_switch: hold` (systems/contact_latch.py) keeps force control after a detection while
the probe stays at or past the detection point (the surface lies at or before it): one drop
instead of a dozen, but the loop then creeps into the surface before the first fit, with
`p' = alpha - gamma p` (first order, `b_sem` much larger than the surface's own damping), on
which `F = k p + b p' + c` fits any `(k, b)` with `k - b gamma` fixed. The estimators then fit `k`
alone with `b` held at its prior (`b_std` reported as unknown) until the motion identifies both:
`k` is off by `(b - b_0) gamma`, which is `b (1 + k_p2) / b_sem` relative, small while the
creep is slow; the named runs above compare the two switches.

**Contact speed.** Without damping the force's zero does not limit the bandwidth, and a loop
set for stiff surfaces (here 2500 rad/s) would move a soft one's probe metres per second to
close `F_d / k`: a step `dF` moves the probe `dF / k`, at a peak speed `(dF / k) w^2 t_b(w,
zeta)` (`dF w / (e k)` at `zeta` = 1). With an estimate the schedule limits `w` so that a step of
`F_d` peaks at `controller.max_contact_speed` (default 0.25 m/s;
`gain_schedule.speed_limited_bandwidth`).
"""
    Path(path).write_text(page)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=9)
    parser.add_argument("--duration", type=float, default=6.0)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--doc", default="docs/controller.md")
    parser.add_argument("--figures", default="docs/figures")
    args = parser.parse_args()
    if not 2 <= args.points <= 40:
        parser.error("--points: must be in [2, 40]")
    if not 1.05 <= args.duration <= 10.0:
        parser.error("--duration: must be in [1.05, 10] s (contact comes at about 1 s)")
    if not 1 <= args.jobs <= 64:
        parser.error("--jobs: must be in [1, 64]")
    from diagrams.scenario import load_scenario
    started = time.perf_counter()
    scenario = load_scenario("paper_sim1")
    figures = Path(args.figures)
    figures.mkdir(parents=True, exist_ok=True)
    paths = [figures / "gain_schedule_eigenvalues.png", figures / "gain_schedule_sweep.png"]
    eigenvalue_figure(scenario, paths[0])
    print(f"figure: {paths[0]}", flush=True)
    results, ks = sweep(args.points, args.duration, args.jobs)
    sweep_figure(results, ks, paths[1])
    print(f"figure: {paths[1]}", flush=True)
    named = named_runs()
    for name, schedule, _, s in named:
        print(f"{name} [{schedule}]: overshoot {fmt(s['force_overshoot'], 100)} %, "
              f"losses {s['contact_losses_after_detection']}, "
              f"converged {s['convergence_time_s']}", flush=True)
    wall = time.perf_counter() - started
    Path(args.doc).parent.mkdir(parents=True, exist_ok=True)
    write_page(args.doc, sys.argv[1:], args.points, args.duration, wall, results, ks, named,
               scenario, paths)
    print(f"page: {args.doc} ({wall:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

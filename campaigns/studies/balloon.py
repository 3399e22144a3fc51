"""The balloon of experiment 2 (ur10_balloon: a compliant hydroelastic sphere
under a 0.25 m face): its force-depth law measured by pressing, and the run
measured with the scenario's own noisy sensor over sensor seeds: how far past
the true surface detection happens, where the estimated surface lies, whether
the force settles at F_d without contact loss; beside the linear box balloon
(ur10_balloon_linear) and the sphere under Hunt-Crossley contact (lagged).
The page is docs/balloon.md; the law and its truth are derived in
docs/design.md, "Contact ground truth"."""

import time
from pathlib import Path

import numpy as np

from campaigns.provenance import page_header
from campaigns.studies.calibration import calibrate
from diagrams.estimators import NAMES
from diagrams.results import summarize
from diagrams.run import simulate
from diagrams.scenario import load_scenario

SCENARIO = "ur10_balloon"
PRESS_FORCES = [0.5, 1.0, 2.0, 5.0, 10.0]  # N, the calibration's presses
PRESS_SPEEDS = [0.01, 0.03, 0.05]  # m/s
# Runs beside the sphere's seeds (the scenario's own seed, 1): label -> (scenario, text).
COMPARED = {"box (ur10_balloon_linear)": ("ur10_balloon_linear", ""),
            "sphere, lagged (Hunt-Crossley)": (SCENARIO,
                                               "{station: {contact_approximation: lagged}}")}


def measure(name, text=""):
    """The summary and the logs of one run, and what the page reports of it
    (depths in m past the true surface, along the task z, down)."""
    scenario = load_scenario(name, text or None)
    station, logs, wall = simulate(scenario)
    s = summarize(scenario, name, logs, wall, station.axes, station.truth)
    surface = s["truth"]["p_e"][0]
    t, f, measured = logs["time"], logs["true_force"][:, 2], logs["measured_force"][:, 2]
    det = s["detection_time_s"][0]
    after = t >= det
    touching = measured[after] != 0.0
    lost = np.flatnonzero(touching[:-1] & ~touching[1:]) + 1
    return s, logs, {
        "detection_depth": s["detection_position"][0] - surface,
        "detection_force": float(np.interp(det, t, f)),
        "detection_speed": float(np.interp(det, t, logs["state"][:, 5])),
        "estimated_surface": s["estimate"]["p_e"][0] - surface,
        "has_estimate": bool(s["estimate"]["has_estimate"][0]),
        "losses": s["reading_drops"][0],
        "loss_force": float(f[after][lost].max()) if len(lost) else None,
        "last_loss": float(t[after][lost].max() - det) if len(lost) else None,
        "depth_final": float(logs["state"][-1, 2] - surface),
    }


def span(values, fmt):
    """"a" for one value (or equal ones), else "min to max", formatted."""
    lo, hi = format(min(values), fmt), format(max(values), fmt)
    return lo if lo == hi else f"{lo} to {hi}"


def run_row(label, s, m):
    e = s["estimate"]
    estimate = (f"k {e['k'][0]:.4g}, b {e['b'][0]:.3g}" if m["has_estimate"]
                else f"none (the prior k {e['k'][0]:.3g})")
    loss = (f"{m['losses']} (true F at most {m['loss_force']:.2f} N, within "
            f"{m['last_loss']:.2f} s)" if m["losses"] else "0")
    return (f"| {label} | {1e3 * m['detection_depth']:.1f} mm, {m['detection_force']:.2f} N "
            f"| {1e3 * m['estimated_surface']:+.1f} mm | {estimate} | "
            f"{s['force_final'][0]:.2f} N | {1e3 * m['depth_final']:.1f} mm | "
            f"{100 * s['force_overshoot'][0]:.1f} % | {loss} | {s['verdict']} |")


def draw_figures(fig_dir, law, truth, cal, runs, logs):
    """The force-depth law with the runs' detections and estimated surfaces
    on it, and the first touch's true and measured force over depth."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig_dir.mkdir(parents=True, exist_ok=True)
    x_F, F_d = truth["law"]["press_depth"], truth["k"][0] * truth["law"]["press_depth"]
    tangent, x_t = truth["law"]["tangent"], truth["law"]["tangent_surface_depth"]
    x = np.linspace(0.0, 1.25 * x_F, 300)
    surface = truth["p_e"][0]
    depth = logs["state"][:, 2] - surface
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, (x_max, f_max) in zip(axes, ((1e3 * 1.25 * x_F, 14.0), (16.0, 1.2))):
        ax.plot(1e3 * x, [law.force(xi) for xi in x], "k-", lw=1.5,
                label=r"law $\pi E x^2 (1 - 2x / 3R)$")
        ax.plot(1e3 * np.array(cal["static"]["depth"]), cal["static"]["force"], "ks", mfc="none",
                label="pressed (calibration, sap)")
        ax.plot(1e3 * depth, logs["true_force"][:, 2], color="tab:blue", lw=0.8, alpha=0.8,
                label="run, seed 1: true force")
        ax.plot(1e3 * x, tangent * (x - x_t), "--", color="tab:orange", lw=1,
                label=f"tangent at F_d ({tangent:.0f} N/m)")
        ax.plot(1e3 * x, truth["k"][0] * x, ":", color="tab:green", lw=1.2,
                label=f"secant at F_d ({truth['k'][0]:.0f} N/m, the truth k)")
        ax.axhline(0.5, color="tab:red", lw=0.8, label=r"$\beta$ = 0.5 N")
        dets = np.array([(m["detection_depth"], m["detection_force"]) for _, m in runs])
        ax.plot(1e3 * dets[:, 0], dets[:, 1], "v", color="tab:red", ms=7,
                label="detections (seeds)")
        est = np.array([m["estimated_surface"] for _, m in runs])
        ax.plot(1e3 * est, np.zeros_like(est), "o", color="tab:purple", ms=6,
                label="estimated surfaces (seeds)")
        ax.axvline(0.0, color="k", lw=0.6)
        ax.plot([1e3 * x_F], [F_d], "k*", ms=10)
        ax.set_xlim(min(-12.0, 1e3 * est.min() - 2), x_max)
        ax.set_ylim(-0.3 if f_max > 2 else -0.05, f_max)
        ax.set_xlabel("depth past the true surface x [mm]")
        ax.set_ylabel("force [N]")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, loc="upper left")
    axes[0].set_title("ur10_balloon: the force-depth law")
    axes[1].set_title("first touch")
    fig.tight_layout()
    fig.savefig(fig_dir / "balloon_force_depth.png", dpi=120)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(6.5, 3.6))
    first = (depth > -0.005) & (depth < 0.02)
    ax.plot(1e3 * depth[first], logs["measured_force"][first, 2], ".", ms=3, color="tab:gray",
            label="measured (noisy sensor, 0 below beta)")
    ax.plot(1e3 * depth[first], logs["true_force"][first, 2], color="tab:blue",
            label="true force")
    xs = np.linspace(0.0, 0.02, 100)
    ax.plot(1e3 * xs, [law.force(xi) for xi in xs], "k--", lw=1, label="law")
    ax.axhline(0.5, color="tab:red", lw=0.8, label=r"$\beta$")
    ax.set_xlabel("depth past the true surface [mm]")
    ax.set_ylabel("force [N]")
    ax.set_title("ur10_balloon, seed 1: the first touch")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(fig_dir / "balloon_first_touch.png", dpi=120)
    plt.close(fig)
    return ["balloon_force_depth.png", "balloon_first_touch.png"]


def calibration_table(cal, cal_lagged):
    """The law measured under sap and lagged: Markdown rows."""
    rows = ["| contact | law error | k = F / x at 10 N (secant) | F'(x) at 10 N (tangent) "
            "| b at 10 N |", "|---|---|---|---|---|"]
    for label, c in (("sap", cal), ("lagged", cal_lagged)):
        t = c["truth"]
        rows.append(f"| {label} | {100 * c['law_error']:.1f} % | {c['k']:.1f} (law "
                    f"{t['k']:.1f}) N/m | {c['tangent']:.1f} (law {t['tangent']:.1f}) N/m | "
                    f"{c['b']:.2f} (law {t['b']:.2f}) N s/m |")
    return rows


def findings(runs, seeds, cal, law, scenario, truth):
    """What the runs measured, as Markdown bullets with their numbers."""
    det = np.array([m["detection_depth"] for _, m in runs])
    est = np.array([m["estimated_surface"] for _, m in runs])
    forces = np.array([s["force_final"][0] for s, _ in runs])
    losses = [m["losses"] for _, m in runs]
    det_force = np.array([m["detection_force"] for _, m in runs])
    tau = cal["dissipation"]  # sap: the damping tau F'(x), measured
    excess = np.array([m["detection_force"] - law.force(m["detection_depth"]) for _, m in runs])
    damping = np.array([tau * law.stiffness(m["detection_depth"]) * m["detection_speed"]
                        for _, m in runs])
    drawn = [i for i, (_, m) in enumerate(runs) if m["has_estimate"]]
    prior = [i for i in range(len(runs)) if i not in drawn]
    beta, k0 = scenario.sensor.threshold, scenario.estimator.z0[0]
    return [
        f"* **Detection** happens {1e3 * det.min():.1f} to {1e3 * det.max():.1f} mm past the "
        f"true surface (median {1e3 * np.median(det):.1f} mm) over sensor seeds 0-"
        f"{seeds - 1}, where the true force is {det_force.min():.2f} to "
        f"{det_force.max():.2f} N (the law's 0.5 N is {1e3 * law.depth_at(0.5):.1f} mm deep)"
        + (": each first reading above beta is the sensor's noise (0.15 N standard "
           "deviation) on a force still below beta." if det_force.max() < beta else ".")
        + f" The true force there is {span(excess, '.3f')} N above the static law's; the "
        f"damping tau F'(x) v at the tip's speed then is {span(damping, '.3f')} N (tau = "
        f"{tau:.3f} s as calibrated). After detection the controller presses faster, and "
        "the run's force lies above the static law (figures).",
        "* **The estimated surface.** "
        + (f"{len(prior)} of {seeds} runs hold the prior (the estimator keeps it "
           "while its standard error of k is above `max_stiffness_error`, "
           f"{100 * scenario.estimator.max_stiffness_error:g} %), whose surface is eq. 6's "
           f"starting point, the detection less F / k0 with k0 = {k0:g} N/m: "
           f"{span([1e3 * est[i] for i in prior], '+.1f')} mm from the true surface, "
           f"{span([1e3 * (det[i] - est[i]) for i in prior], '.1f')} mm before the detection "
           f"(beta / k0 = {1e3 * beta / k0:.0f} mm)." if prior else
           f"No run holds the prior (its surface, eq. 6's starting point, would lie beta / "
           f"k0 = {1e3 * beta / k0:.0f} mm before the detection).")
        + (f" {len(drawn)} drew an estimate from the data: k "
           f"{span([runs[i][0]['estimate']['k'][0] for i in drawn], '.4g')} N/m, the surface "
           f"{span([1e3 * est[i] for i in drawn], '+.1f')} mm from the true one, "
           + ("past" if all(est[i] > det[i] for i in drawn) else "about")
           + " the detection." if drawn else ""),
        f"* **The force** ends at {forces.min():.2f} to {forces.max():.2f} N (F_d = 10 N) at "
        f"a depth of {1e3 * min(m['depth_final'] for _, m in runs):.1f} to "
        f"{1e3 * max(m['depth_final'] for _, m in runs):.1f} mm (the law's "
        f"{1e3 * truth['law']['press_depth']:.1f} mm). Contact losses after detection: "
        f"{min(losses)} to {max(losses)} per run" + (
            f", all while the true force is below "
            f"{max((m['loss_force'] or 0.0) for _, m in runs):.2f} N, within "
            f"{max((m['last_loss'] or 0.0) for _, m in runs):.2f} s of detection: the "
            "reading falls back under beta after a detection on a force still near it: "
            "first-touch chatter, before the reading first exceeds twice beta, which the "
            "verdict reports and does not count as a bounce (docs/design.md)."
            if max(losses) else "."),
        "* **A Kelvin-Voigt fit near F_d** finds the tangent, and a Kelvin-Voigt law with "
        f"the tangent {truth['law']['tangent']:.1f} N/m through the press puts the surface "
        f"{1e3 * truth['law']['tangent_surface_depth']:.1f} mm past the true one: with a law "
        "that stiffens, an estimate drawn from the press lies past the detection, not "
        "before it.",
    ]


def study(seeds=6, doc=None, figures=None, command="scripts/balloon_study.py",
          progress=print):
    """Calibrate the sphere's law, run the scenario over sensor seeds 0..seeds-1
    and the compared runs; with `figures` draw the figures there, with `doc`
    write the page. Returns the printed report's lines (the tables and the
    findings); `progress` gets a line per step."""
    started = time.perf_counter()
    cal = calibrate("balloon", PRESS_FORCES, PRESS_SPEEDS, "sap", face_side=0.25)
    cal_lagged = calibrate("balloon", PRESS_FORCES, PRESS_SPEEDS, "lagged", face_side=0.25)
    progress("calibrated")
    law = cal["truth"]["law"]
    runs, seed_logs = [], None
    for seed in range(seeds):
        s, logs, m = measure(SCENARIO, f"{{sensor: {{seed: {seed}}}}}")
        runs.append((s, m))
        if seed == 1 or seed_logs is None:
            seed_logs, truth = logs, s["truth"]
        progress(f"ran seed {seed}")
    compared = {label: measure(*case) for label, case in COMPARED.items()}
    cal_rows = calibration_table(cal, cal_lagged)
    points = ", ".join(f"{f:.1f} N at {1e3 * x:.2f} mm (law {law.force(x):.3f} N)"
                       for f, x in zip(cal["static"]["force"], cal["static"]["depth"]))
    head = ("| run | detection: depth past the surface, true force | estimated surface "
            "(p_e past the true one) | estimate | final force | final depth | overshoot | "
            "contact losses after detection | verdict |")
    table = [head, "|---|---|---|---|---|---|---|---|---|"]
    table += [run_row(f"sphere, seed {i}{' (the scenario)' if i == 1 else ''}", s, m)
              for i, (s, m) in enumerate(runs)]
    table += [run_row(label, s, m) for label, (s, _, m) in compared.items()]
    scenario = load_scenario(SCENARIO)
    found = findings(runs, seeds, cal, law, scenario, truth)
    report = cal_rows + ["", points, ""] + table + [""] + found
    figs = draw_figures(Path(figures), law, truth, cal, runs, seed_logs) if figures else []
    if doc:
        t = truth["law"]
        lines = page_header("The balloon: a compliant sphere, its law and its first touch",
                            command, time.perf_counter() - started) + [
            "Experiment 2 of the paper presses a balloon with F_d = 10 N and beta = 0.5 N and "
            "reports detection about a centimetre past its surface with the estimated surface "
            "before the detection. `ur10_balloon` models the balloon as a compliant "
            f"hydroelastic sphere (`models/balloon.sdf`: R = {1e3 * t['R']:.0f} mm, E = "
            f"{t['E']:.4g} Pa) pressed at its top with a flat face of side "
            f"{1e3 * t['side']:.0f} mm (`ur10.probe_face_side`). Its law, its truth in "
            "`summary.json` and what the measurements below mean: docs/design.md, \"Contact "
            "ground truth\" (the balloon).", "",
            "## The law, measured", "",
            "`campaigns/studies/calibration.py` presses the tool on a vertical guide with known "
            "forces (the settled depths against F(x): the law error is the largest "
            "|F(x_i) / f_i - 1|), at 10 N -+ 5 % for the tangent, and drives it at known speeds "
            "for the damping (`scripts/calibrate_contact.py` prints the same for every model). "
            f"Presses: {points}.", ""] + cal_rows + [
            "", f"The truth's secant k = F_d / x_F = {truth['k'][0]:.1f} N/m, its damping "
            f"tau F'(x_F) = {truth['b'][0]:.2f} N s/m, the tangent F'(x_F) = "
            f"{t['tangent']:.1f} N/m, and a Kelvin-Voigt law with that slope through the press "
            f"puts the surface {1e3 * t['tangent_surface_depth']:.1f} mm past the true one.", "",
            "## The first touch, measured", "",
            f"Runs of `{SCENARIO}` with the scenario's own sensor (0.15 N white noise, bias "
            "walk, 50 Hz low-pass, 0.01 N counts) over sensor seeds, the scenario's "
            f"estimator (BFGS {NAMES[type(scenario.estimator)][1]}, Kelvin-Voigt, z0 = "
            f"{scenario.estimator.z0}) and controller; depths "
            "past the true surface along the task z (down).", ""] + table + [""] + found + [""]
        lines += [f"![{f}](figures/{f})" for f in figs] + [""]
        Path(doc).write_text("\n".join(lines))
        progress(f"wrote {doc}")
    return report

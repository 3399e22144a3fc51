"""The paper's two experiments, simulated on the UR10 station: truth beside
estimate, detection, force, verdict; the lateral force (and the plate's over
time); a frame of the replay (docs/experiments.md). The balloon's own study:
campaigns/studies/balloon.py."""

import shutil
import tempfile
import time
from pathlib import Path

import numpy as np

from campaigns.provenance import page_header
from campaigns.studies.replay_image import chromium, screenshot
from diagrams.run import run
from diagrams.scenario import load_scenario

SCENARIOS = ("ur10_aluminium_plate", "ur10_balloon", "ur10_balloon_linear",
             "ur10_aluminium_plate_lagged")
LATERAL_WINDOW = 2.0  # s: the lateral force's standard deviation over the run's last


def row(name, s, lateral):
    t, e = s["truth"], s["estimate"]
    det = s["detection_time_s"][0]
    past = 1e3 * (s["detection_position"][0] - t["p_e"][0])
    return (f"| {name} | k {t['k'][0]:.4g}, b {t['b'][0]:.4g}, p_e {1e3 * t['p_e'][0]:.1f} mm "
            f"| k {e['k'][0]:.4g} ({100 * (e['k'][0] / t['k'][0] - 1):+.1f} %), b "
            f"{e['b'][0]:.4g}, p_e {1e3 * e['p_e'][0]:.1f} mm | t = {det:.2f} s, "
            f"{past:.1f} mm past the surface | {s['force_final'][0]:.2f} N | "
            f"{100 * s['force_overshoot'][0]:.1f} % | "
            f"{s['reading_drops'][0]} | {lateral:.2f} N | {s['verdict']} |")


def lateral_std(out):
    """The true task x, y force's largest standard deviation over the last 2 s."""
    with np.load(Path(out) / "log.npz") as log:
        last = log["time"] >= log["time"][-1] - LATERAL_WINDOW
        return float(log["true_force"][last][:, :2].std(axis=0).max())


def lateral_figure(out, path):
    """The plate run's true task x, y force over time, its last 2 s marked."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    with np.load(Path(out) / "log.npz") as log:
        t, f = log["time"], log["true_force"]
    fig, ax = plt.subplots(figsize=(7, 3))
    for i, name in enumerate("xy"):
        ax.plot(t, f[:, i], lw=0.8, label=f"task {name}")
    ax.axvspan(t[-1] - LATERAL_WINDOW, t[-1], color="0.9", label="std window")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("true lateral force [N]")
    ax.set_title("ur10_aluminium_plate: the probe's face alone touches")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def study(doc=None, figures=None, command="scripts/experiments_table.py", progress=print):
    """Run the experiments' scenarios; with `figures` write the plate's figures,
    its lateral force and a frame of its replay (needs headless Chromium)
    there, with `doc` the page. Returns the table's lines and the note below
    it; `progress` gets a line per step."""
    started = time.perf_counter()
    tmp = Path(tempfile.mkdtemp())
    summaries, lateral = {}, {}
    for name in SCENARIOS:
        summaries[name] = run(load_scenario(name), name, tmp / name, progress=None)
        lateral[name] = lateral_std(tmp / name)
        progress(f"ran {name}")
    table = ["| scenario | truth | estimate | detection | final force | overshoot | "
             "contact losses | lateral force std | verdict |",
             "|---|---|---|---|---|---|---|---|---|"]
    table += [row(name, summaries[name], lateral[name]) for name in SCENARIOS]
    spread = ("`ur10_balloon` is a compliant sphere under a 0.25 m face, its truth k the "
              "secant at F_d (its law, detection and estimated surface over sensor seeds: "
              "docs/balloon.md); `ur10_balloon_linear` the linear box balloon.")
    shown = []
    if figures:
        fig_dir = Path(figures)
        fig_dir.mkdir(parents=True, exist_ok=True)
        plate = tmp / "ur10_aluminium_plate"
        for f in summaries["ur10_aluminium_plate"]["figures"]:
            shutil.copy(plate / f, fig_dir / f"ur10_plate_{f}")
            shown.append(f"ur10_plate_{f}")
        lateral_figure(plate, fig_dir / "ur10_plate_lateral_force.png")
        shown.append("ur10_plate_lateral_force.png")
        if chromium():
            screenshot(plate / "replay.html", fig_dir / "ur10_replay.png", size=(800, 500))
            shown.insert(0, "ur10_replay.png")
        else:
            progress("no headless Chromium: the replay frame is not made")
    if doc:
        lines = page_header("The paper's experiments, simulated on a UR10", command,
                            time.perf_counter() - started) + [
            "Experiment 1 (`ur10_aluminium_plate`: an effective aluminium plate, F_d = 50 N) and "
            "experiment 2 (`ur10_balloon`: F_d = 10 N, beta = 0.5 N; `ur10_balloon_linear` "
            "on the linear box balloon), and the plate under "
            "Drake's Hunt-Crossley contact (`ur10_aluminium_plate_lagged`, a model-mismatch "
            "case), each a UR10 in a `MultibodyPlant` with hydroelastic contact, 1-D along the "
            "task z axis (world down: -420 mm is the surface 0.42 m above the floor), 0.01 s "
            "speed-control loop, the realistic sensor on (docs/design.md). Lateral force: the "
            "true task x, y force's standard deviation over the last 2 s.", ""] + table + [
            "", spread, "",
            "Where the speed loop settles, against the plate's stiffness: "
            "`scripts/stiffness_range.py` (figure `figures/ur10_stiffness_range.png`). The "
            "deviations from the paper (the effective plate, the "
            "sensor's filter) are in docs/design.md.", ""]
        lines += [f"![{f}](figures/{f})" for f in shown] + [""]
        Path(doc).write_text("\n".join(lines))
        progress(f"wrote {doc}")
    shutil.rmtree(tmp)
    return table + ["", spread]

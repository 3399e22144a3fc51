"""The paper's reported values beside fresh measurements: paper_sim1 and
paper_sim2 in three estimator modes, as Markdown tables and the page
docs/paper_simulations.md (the modes are derived in docs/design.md)."""

import os
import shutil
import tempfile
import time

from campaigns.provenance import page_header
from diagrams.run import run
from diagrams.scenario import load_scenario

# The estimator modes compared (the scenarios' default first) and their
# overrides: the windowed and literal modes at 1 ms, each window 20 ms long.
MODES = {"cumulative": "{}",
         "windowed": "{estimator: !BfgsWindowed {period: 1.0e-3}}",
         "paper_literal": "{estimator: !BfgsPaperLiteral {period: 1.0e-3}}"}

# What the paper reports (its Section 4), as text.
PAPER = {
    "paper_sim1": {
        "k": "10000, 20000, 50000 (converge)", "b": "10, 10, 20 (converge)",
        "p_e": "50, 10, 20 mm at about t = 1.005 s", "p_fd": "51, 11, 21 mm",
        "detection": "after t = 1 s, past the surface", "force": "tracks 10, 20, 50 N",
    },
    "paper_sim2": {
        "k": "500, 200, 100 (k_z <= 100.04)", "b": "10, 10, 20 (converge)",
        "p_e": "= detection position (the surface)", "p_fd": "60, 15, 40 mm",
        "detection": "at the surface", "force": "tracks 5, 1, 2 N",
    },
}


def _v(values, scale=1.0, fmt="{:.5g}"):
    return ", ".join("-" if v is None else fmt.format(scale * v) for v in values)


def rows(name, s):
    det = s["detection_time_s"][0]
    conv = [None if c is None or det is None else 1e3 * (c - det)
            for c in s["convergence_time_s"]]
    depth = [1e3 * (d - t) for d, t in zip(s["detection_position"], s["truth"]["p_e"])]
    return [
        ("k [N/m]", _v(s["estimate"]["k"]) + f" (max {_v(s['max_stiffness_estimate'])})"),
        ("b [N s/m]", _v(s["estimate"]["b"])),
        ("p_e [mm]", _v(s["estimate"]["p_e"], 1e3, "{:.4f}")),
        ("p_fd [mm]", _v(s["estimate"]["p_fd"], 1e3, "{:.4f}")),
        ("detection", f"t = {det:.4f} s, {_v(depth, 1, '{:.3f}')} mm past the surface"),
        ("converged (k 1 %, b 5 %, p_e 0.1 mm)", f"{_v(conv, 1, '{:.1f}')} ms after detection"),
        ("final force [N]", _v(s["force_final"], 1, "{:.4f}")),
        ("force overshoot", _v(s["force_overshoot"], 100, "{:.1f}") + " %"),
        ("verdict", s["verdict"]),
    ]


def tables(results):
    """The Markdown tables, one per simulation, of the paper beside the modes."""
    lines = []
    for name in ("paper_sim1", "paper_sim2"):
        lines += [f"**{name}** (x, y, z)", "",
                  "| quantity | paper | cumulative (default) | windowed | paper_literal |",
                  "|---|---|---|---|---|"]
        paper = PAPER[name]
        keys = ["k", "b", "p_e", "p_fd", "detection", None, "force", None, None]
        columns = [rows(name, results[name, mode]) for mode in MODES]
        for key, *cells in zip(keys, *columns):
            lines.append(f"| {cells[0][0]} | {paper.get(key, '') if key else ''} | "
                         + " | ".join(value for _, value in cells) + " |")
        lines.append("")
    return lines


def page(results, command, wall, figures):
    """docs/paper_simulations.md."""
    lines = page_header("The paper's simulations, reproduced", command, wall) + [
        "Both simulations of the paper (Section 4) on the point-mass loop, in three estimator "
        "modes: `cumulative` (the default: the paper's BFGS on the whole contact's cost, "
        "sampling every sensor reading), `windowed` (the "
        "same on the last 20 samples, every 1 ms) and `paper_literal` (Algorithm 1 as "
        "printed, every 1 ms); docs/design.md derives them. The paper's column is what it "
        "reports.", ""] + tables(results) + [
        "What the tables show, and why: docs/design.md, \"The paper's simulations, measured\".",
        ""]
    if figures:
        lines += [f"![sim 1 {f}](figures/paper_sim1_{f})" for f in figures] + [""]
    return "\n".join(lines)


def study(figures=None, doc=None, command="scripts/paper_table.py", progress=print):
    """Run both simulations in every mode; with `doc` write the page, with
    `figures` copy sim 1's figures (the default, cumulative mode) there.
    Returns the tables' lines; `progress` gets a line per run."""
    tmp = tempfile.mkdtemp()
    results = {}
    started = time.perf_counter()
    for name in ("paper_sim1", "paper_sim2"):
        for mode, text in MODES.items():
            scenario = load_scenario(name, text)
            out = os.path.join(tmp, f"{name}_{mode}")
            results[name, mode] = run(scenario, name, out, progress=None)
            progress(f"ran {name} ({mode})")
    if doc:
        shown = results["paper_sim1", "cumulative"]["figures"] if figures else []
        with open(doc, "w") as f:
            f.write(page(results, command, time.perf_counter() - started, shown))
        progress(f"wrote {doc}")
    if figures:
        os.makedirs(figures, exist_ok=True)
        src = os.path.join(tmp, "paper_sim1_cumulative")
        for f in results["paper_sim1", "cumulative"]["figures"]:
            shutil.copy(os.path.join(src, f), os.path.join(figures, f"paper_sim1_{f}"))
    shutil.rmtree(tmp)
    return tables(results)

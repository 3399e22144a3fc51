#!/usr/bin/env python3
"""The paper's reported values beside fresh measurements, as a Markdown table.

  python scripts/paper_table.py [--figures DIR]

Runs paper_sim1 and paper_sim2 in both estimator modes (about 20 s) and
prints the table the README carries; with --figures, also writes sim 1's
figures (windowed mode) to DIR.
"""

import argparse
import os
import shutil
import sys
import tempfile

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from diagrams.run import run  # noqa: E402
from diagrams.scenario import load_scenario  # noqa: E402

# What the paper reports (Section 4; REFERENCE.md section 1), as text.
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
    ]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--figures", help="write sim 1's figures here")
    args = parser.parse_args()
    tmp = tempfile.mkdtemp()
    results = {}
    for name in ("paper_sim1", "paper_sim2"):
        for mode in ("windowed", "paper_literal"):
            scenario = load_scenario(name, f"{{estimator: {{mode: {mode}}}}}")
            out = os.path.join(tmp, f"{name}_{mode}")
            results[name, mode] = run(scenario, name, out, progress=None)
            print(f"ran {name} ({mode})", file=sys.stderr)
    for name in ("paper_sim1", "paper_sim2"):
        print(f"\n**{name}** (x, y, z)\n")
        print("| quantity | paper | windowed (default) | paper_literal |")
        print("|---|---|---|---|")
        paper = PAPER[name]
        keys = ["k", "b", "p_e", "p_fd", "detection", None, "force", None]
        for key, (label, win), (_, lit) in zip(keys, rows(name, results[name, "windowed"]),
                                               rows(name, results[name, "paper_literal"])):
            print(f"| {label} | {paper.get(key, '') if key else ''} | {win} | {lit} |")
    if args.figures:
        os.makedirs(args.figures, exist_ok=True)
        src = os.path.join(tmp, "paper_sim1_windowed")
        for f in results["paper_sim1", "windowed"]["figures"]:
            shutil.copy(os.path.join(src, f), os.path.join(args.figures, f"paper_sim1_{f}"))
    shutil.rmtree(tmp)
    return 0


if __name__ == "__main__":
    sys.exit(main())

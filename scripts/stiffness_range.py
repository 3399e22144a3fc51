#!/usr/bin/env python3
"""Over which environment stiffness does the experiments' 0.01 s speed loop settle?

  python scripts/stiffness_range.py [--scenario ur10_aluminium_plate] [--points 8]
                                    [--out DIR]

Runs the scenario with the plate's stiffness (ur10.environment_stiffness,
k = E A / H) swept from about 6e3 to 1e5 N/m (the plate's 50 mm deep layer
carries k H, 314 N and more, far above F_d), and prints per stiffness the worst force error over
the last second and the contact losses after detection; writes
DIR/stiffness_range.png (default out/stiffness_range).
"""

import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

import numpy as np  # noqa: E402

from diagrams.run import simulate  # noqa: E402
from diagrams.scenario import ScenarioError, load_scenario  # noqa: E402

SETTLED = 0.05  # worst |F - F_d| / F_d over the last second


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="ur10_aluminium_plate")
    parser.add_argument("--points", type=int, default=8)
    parser.add_argument("--out", default="out/stiffness_range")
    args = parser.parse_args()
    if not 2 <= args.points <= 50:
        parser.error("--points: must be in [2, 50]")
    rows = []
    for stiffness in np.geomspace(6.2832e3, 1.0053e5, args.points):
        try:
            scenario = load_scenario(args.scenario,
                                     f"{{ur10: {{environment_stiffness: {stiffness:.6g}}}}}")
        except ScenarioError as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
        station, logs, wall = simulate(scenario)
        k = station.truth["k"][0]
        fd = scenario.controller.desired_force[2]
        t, f = logs["time"], logs["true_force"][:, 2]
        last = t >= t[-1] - 1.0
        worst = float(np.abs(f[last] - fd).max() / fd)
        touching = logs["measured_force"][:, 2] != 0.0
        first = np.argmax(touching) if touching.any() else len(touching)
        losses = int(np.count_nonzero(touching[first:-1] & ~touching[first + 1:]))
        settled = worst < SETTLED and losses == 0
        rows.append((k, worst, losses, settled))
        print(f"k = {k:9.0f} N/m  worst force error over the last second "
              f"{100 * worst:7.1f} %  contact losses {losses:4d}  "
              f"{'settles' if settled else 'does not settle'}", flush=True)
    ok = [r[0] for r in rows if r[3]]
    print(f"settles for k in [{min(ok):.0f}, {max(ok):.0f}] N/m" if ok else "settles nowhere")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    ks = np.array([r[0] for r in rows])
    worst = np.array([r[1] for r in rows])
    fig, ax = plt.subplots(figsize=(6.5, 4))
    ax.loglog(ks, 100 * np.maximum(worst, 1e-4), "o-")
    for r in rows:
        if not r[3]:
            ax.plot(r[0], 100 * max(r[1], 1e-4), "rx", ms=10)
    ax.axhline(100 * SETTLED, color="k", ls="--", lw=0.8, label="5 % (settled below)")
    ax.set_xlabel("environment stiffness k = E A / H [N/m]")
    ax.set_ylabel("worst |F - F_d| / F_d over the last second [%]")
    ax.set_title(f"{args.scenario}: where the 0.01 s speed loop settles (x: not)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "stiffness_range.png", dpi=110)
    print(f"figure: {out / 'stiffness_range.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

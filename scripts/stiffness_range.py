#!/usr/bin/env python3
"""Over which environment stiffness does the experiments' 0.01 s speed loop settle,
with the paper's fixed gains and with the gain schedule on the estimate?

  python scripts/stiffness_range.py [--scenario ur10_aluminium_plate] [--points 11]
                                    [--forces 10 30 50 100 150] [--out DIR] [--doc PAGE]

Sweeps the plate's stiffness from 3e3 to 1e6 N/m with three controllers, then
the desired force (--forces, N) on three plates (campaigns/studies/
stiffness_range.py says what each run measures); prints a line per run,
writes DIR/stiffness_range.png and DIR/force_range.png (default
out/stiffness_range) and with --doc a page.
"""

import argparse
import os
import sys

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from campaigns.studies.stiffness_range import study  # noqa: E402
from diagrams.scenario import ScenarioError  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="ur10_aluminium_plate")
    parser.add_argument("--points", type=int, default=11)
    parser.add_argument("--forces", type=float, nargs="+", default=[10, 30, 50, 100, 150])
    parser.add_argument("--out", default="out/stiffness_range")
    parser.add_argument("--doc", help="write the page here (e.g. docs/stiffness_range.md)")
    args = parser.parse_args()
    if not 2 <= args.points <= 50:
        parser.error("--points: must be in [2, 50]")
    if not all(0 < f <= 1e4 for f in args.forces):
        parser.error("--forces: each must be in (0, 1e4] N")
    try:
        study(args.scenario, args.points, args.forces, args.out, args.doc,
              " ".join(["scripts/stiffness_range.py", *sys.argv[1:]]))
    except ScenarioError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())

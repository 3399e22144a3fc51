#!/usr/bin/env python3
"""Press the probe into each environment model with known forces and drive it
at known speeds; print the measured law beside the hydroelastic law's truth
(diagrams/hydroelastic_law.py): the largest departure of the settled depths
from F(x), the secant k = F / x and the tangent F'(x) at the largest force,
and the damping b there (sap: tau F'(x); lagged, similar: d F).

  python scripts/calibrate_contact.py [--approximation sap|lagged|similar]
                                      [--models NAME ...]
"""

import argparse
import os
import sys

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from diagrams.calibration import calibrate  # noqa: E402

# model: (forces N, speeds m/s, the probe's face side m, as the scenario sets it)
CASES = {"aluminium_plate": ([10.0, 30.0, 50.0], [0.01, 0.03, 0.05], 0.0),
         "balloon_box": ([2.0, 5.0, 10.0], [0.01, 0.03, 0.05], 0.0),
         "balloon": ([0.5, 2.0, 5.0, 10.0], [0.01, 0.03, 0.05], 0.25)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--approximation", default="sap", choices=["sap", "lagged", "similar"])
    parser.add_argument("--models", nargs="+", default=list(CASES), choices=list(CASES),
                        help="the environment models to press (default: all)")
    args = parser.parse_args()
    print(f"{'environment':<16} {'law err':>8} {'k fitted':>9} {'k truth':>9} "
          f"{'tangent':>9} {'truth':>9} {'b fitted':>9} {'b truth':>8}   "
          "(forces N; speeds m/s; depths at the forces mm)")
    for name in args.models:
        forces, speeds, face = CASES[name]
        r = calibrate(name, forces, speeds, args.approximation, face_side=face)
        t = r["truth"]
        depths = ", ".join(f"{1e3 * x:.2f}" for x in r["static"]["depth"])
        print(f"{name:<16} {100 * r['law_error']:7.2f}% {r['k']:9.1f} {t['k']:9.1f} "
              f"{r['tangent']:9.1f} {t['tangent']:9.1f} {r['b']:9.2f} {t['b']:8.2f}   "
              f"({forces}; {speeds}; {depths})", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

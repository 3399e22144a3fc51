#!/usr/bin/env python3
"""Press the probe into each environment model with known forces and drive it
at known speeds; fit k and b and print them beside the hydroelastic law's
truth (k = E A / H, b = tau k with sap).

  python scripts/calibrate_contact.py [--approximation sap|lagged|similar]
"""

import argparse
import os
import sys

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from diagrams.calibration import calibrate  # noqa: E402

CASES = {"aluminium_plate": ([10.0, 30.0, 50.0], [0.01, 0.03, 0.05]),
         "balloon": ([2.0, 5.0, 10.0], [0.01, 0.03, 0.05])}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--approximation", default="sap", choices=["sap", "lagged", "similar"])
    args = parser.parse_args()
    print(f"{'environment':<16} {'k fitted':>10} {'k = EA/H':>10} {'b fitted':>9} "
          f"{'b truth':>8}   (forces N; speeds m/s)")
    for name, (forces, speeds) in CASES.items():
        r = calibrate(name, forces, speeds, args.approximation)
        t = r["truth"]
        print(f"{name:<16} {r['k']:10.1f} {t['k']:10.1f} {r['b']:9.2f} {t['b']:8.2f}   "
              f"({forces}; {speeds})", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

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

from campaigns.studies.calibration import CASES, TABLE_HEADER, calibration_rows  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--approximation", default="sap", choices=["sap", "lagged", "similar"])
    parser.add_argument("--models", nargs="+", default=list(CASES), choices=list(CASES),
                        help="the environment models to press (default: all)")
    args = parser.parse_args()
    print(TABLE_HEADER)
    for line in calibration_rows(args.models, args.approximation):
        print(line, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

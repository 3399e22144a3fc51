#!/usr/bin/env python3
"""How well does a raster scan map a stiffer patch in a compliant plane?

  python scripts/stiffness_map.py [--out DIR] [--doc PAGE] [--figures DIR]
                                  [--case LABEL ...]

Runs point_mass_stiffness_map over the patch's stiffness ratio (1.5x, 3x,
10x), the excitation and the estimator's tracking, the scan speed and the
sensor's noise (campaigns/studies/stiffness_map.py CASES), and
ur10_stiffness_map at 3x and 1.5x and with more noise (UR10_CASES); prints a line per
run, keeps each run's results in DIR/<case> (default out/stiffness_map),
with --doc writes the page (docs/stiffness_map.md) and with --figures
copies the 3x and 10x maps there (docs/figures).
"""

import argparse
import os
import sys

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from campaigns.studies.stiffness_map import ALL_CASES, study  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/stiffness_map")
    parser.add_argument("--doc", help="write the page here (e.g. docs/stiffness_map.md)")
    parser.add_argument("--figures", help="copy the maps here (e.g. docs/figures)")
    parser.add_argument("--case", action="append", choices=list(ALL_CASES),
                        help="run only this case (repeatable)")
    args = parser.parse_args()
    study(args.out, args.doc, args.figures,
          " ".join(["scripts/stiffness_map.py", *sys.argv[1:]]), args.case)
    return 0


if __name__ == "__main__":
    sys.exit(main())

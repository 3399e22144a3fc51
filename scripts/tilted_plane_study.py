#!/usr/bin/env python3
"""The tilted plane's task over its tilt, in the estimated frame and in the
paper's axis-aligned one.

  python scripts/tilted_plane_study.py [--tilts 0 5 10 15 20 25 30] [--seeds 10] [--doc PAGE]
                                       [--figures DIR]
  python scripts/tilted_plane_study.py --ur10 [--tilts 0 10 20 30] [--ur10-figure PNG]
  python scripts/tilted_plane_study.py --curved [--curved-figure PNG]
  python scripts/tilted_plane_study.py --ur10-honesty [--seeds 10] [--scenario NAME]

Runs `point_mass_tilted_plane` with the plane pitched by each tilt (deg):
with the controller in the estimated frame (systems/plane_impedance_estimator.py,
systems/plane_hybrid_controller.py), noise-free and with sensor noise, and
in the frame of world up, the
paper's assumption of a surface normal to the approach axis, sliding
downhill (+x) and uphill (-x), with the paper's per-axis estimator
(cumulative BFGS) beside it, and the paper's loop as it stands (press only).
Prints, and with --doc writes, per tilt: the
normal's error and standard error, k's error, the true normal force's worst
deviation from F_d over the slide and its mean, the contact losses, the
distance slid, and for the axis-aligned frame the per-axis estimator's k_z;
then the normal's standard error against its error over sensor-noise seeds.

With --ur10, runs `ur10_tilted_plate` instead (the UR10 against the
hydroelastic plate pitched by each tilt, sliding downhill, uphill and across
the slope) and prints its table (ur10_rows).

With --curved, runs `ur10_curved_surface` (the UR10's ball probe across a
compliant cylinder, the normal under it turning) with the estimator's
forgetting time at the scenario's and at other values, and prints its table
(curved_rows); --curved-figure also draws the scenario's run (curved_figure).
With --doc the page carries that section too.

With --ur10-honesty, runs `ur10_tilted_plate` (or --scenario) over the
sensor seeds 0 .. --seeds - 1 and prints, per seed and over them, the final
normal's error against its standard error and k's and b's errors
(ur10_honesty).
"""

import argparse
import math
import os
import sys
import time

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from campaigns.studies import tilted_plane as study  # noqa: E402
from campaigns.studies.tilted_plane import (CURVED_FORGETTING, CURVED_HEADER,  # noqa: E402
                                            UR10_HEADER, UR10_HEADINGS, UR10_SCENARIO,
                                            UR10_TILTS, CURVED_SCENARIO)


def _table(header, table):
    print(header)
    print("\n".join("| " + " | ".join(r) + " |" for r in table))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tilts", type=float, nargs="+",
                        default=[0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0])
    parser.add_argument("--seeds", type=int, default=10,
                        help="sensor-noise seeds for the standard error's honesty")
    parser.add_argument("--doc", help="write the results page here")
    parser.add_argument("--ur10", action="store_true",
                        help=f"only {UR10_SCENARIO} at each tilt (pitch) and slide heading "
                        f"{', '.join(f'{h:g}' for h in UR10_HEADINGS)} deg: print its table")
    parser.add_argument("--ur10-figure", metavar="PNG",
                        help="with --ur10, also draw the 15 and 30 deg runs (ur10_figure)")
    parser.add_argument("--curved", action="store_true",
                        help=f"only {CURVED_SCENARIO} at the forgetting times "
                        f"{', '.join(f'{f:g}' for f in CURVED_FORGETTING)} s: print its table")
    parser.add_argument("--curved-figure", metavar="PNG",
                        help="with --curved, also draw the scenario's run (curved_figure)")
    parser.add_argument("--ur10-honesty", action="store_true",
                        help="only the UR10's normal's error against its standard error, "
                        "and k's and b's errors, over --seeds sensor seeds: print them")
    parser.add_argument("--scenario", default=UR10_SCENARIO,
                        help=f"with --ur10-honesty, the UR10 plane scenario (default "
                        f"{UR10_SCENARIO})")
    parser.add_argument("--figures", default="docs/figures",
                        help="where the page's figures go (with --doc)")
    parser.add_argument("--ur10-tilts", type=float, nargs="*", default=list(UR10_TILTS),
                        help=f"with --doc, {UR10_SCENARIO}'s tilts on the page (none: no "
                        "UR10 section)")
    args = parser.parse_args(argv)
    started = time.perf_counter()
    if args.ur10_honesty:
        study.ur10_honesty(args.seeds, args.scenario)
        return 0
    if args.curved:
        _table(CURVED_HEADER, study.curved_rows())
        if args.curved_figure:
            study.curved_figure(args.curved_figure)
        return 0
    if args.ur10:
        _table(UR10_HEADER, study.ur10_rows(args.tilts))
        if args.ur10_figure:
            study.ur10_figure(args.ur10_figure)
        return 0
    table = study.rows(args.tilts)
    rms, std = study.honesty(args.seeds) if args.seeds > 0 else (math.nan, math.nan)
    if not args.doc:
        return 0
    ur10_table = study.ur10_rows(args.ur10_tilts) if args.ur10_tilts else []
    curved_table = study.curved_rows()
    study.write_figures(args.figures, ur10=bool(ur10_table), curved=True)
    command = " ".join(["scripts/tilted_plane_study.py",
                        *(sys.argv[1:] if argv is None else argv)])
    text = study.page(args.doc, args.figures, command, time.perf_counter() - started, table,
                      args.seeds, rms, std, ur10_table, curved_table)
    with open(args.doc, "w") as f:
        f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())

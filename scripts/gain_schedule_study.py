#!/usr/bin/env python3
"""The hybrid controller's two gain schedules, "paper" and "estimate", compared.

  python scripts/gain_schedule_study.py [--points 9] [--duration 6] [--jobs 2]
                                        [--doc docs/controller.md] [--figures docs/figures]

Linearises the one-axis contact loop for both schedules, sweeps paper_sim1's
approach over the environment's stiffness and damping, runs the named cases
(campaigns/studies/gain_schedule.py says what each measures), and writes the
figures and the page --doc (which states how long it took).
"""

import argparse
import os
import sys

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from campaigns.studies.gain_schedule import study  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=9)
    parser.add_argument("--duration", type=float, default=6.0)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--doc", default="docs/controller.md")
    parser.add_argument("--figures", default="docs/figures")
    args = parser.parse_args()
    if not 2 <= args.points <= 40:
        parser.error("--points: must be in [2, 40]")
    if not 1.05 <= args.duration <= 10.0:
        parser.error("--duration: must be in [1.05, 10] s (contact comes at about 1 s)")
    if not 1 <= args.jobs <= 64:
        parser.error("--jobs: must be in [1, 64]")
    study(args.points, args.duration, args.jobs, args.doc, args.figures,
          " ".join(["scripts/gain_schedule_study.py", *sys.argv[1:]]),
          lambda line: print(line, flush=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())

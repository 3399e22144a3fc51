#!/usr/bin/env python3
"""The relative k error against time after detection, per estimator, over
seeds of one scenario at one noise level, with the comparison's settings
(campaigns/comparison.py): the median over seeds and axes and its 10-90 %
band, as a figure.

  python scripts/estimator_convergence.py [--scenario paper_sim2]
      [--estimators bfgs_windowed bfgs_cumulative] [--noise sigma] [--seeds 5]
      [--workers 2] [--figure docs/figures/estimator_convergence_paper_sim2.png]
"""

import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from campaigns import comparison  # noqa: E402
from campaigns.studies.estimator_convergence import ONLINE, convergence_figure  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.exit(2, f"error: {message}\n")


def main(argv=None):
    parser = _Parser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="paper_sim2",
                        choices=comparison.SCENARIOS, metavar="SCENARIO")
    parser.add_argument("--estimators", nargs="+",
                        default=["bfgs_windowed", "bfgs_cumulative"])
    parser.add_argument("--noise", default="sigma", choices=list(comparison.NOISE_LEVELS))
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--figure", default=None)
    args = parser.parse_args(argv)
    for est in args.estimators:
        if est not in ONLINE:
            parser.error(f"--estimators: unknown value '{est}' (allowed: {', '.join(ONLINE)})")
    if not 1 <= args.seeds <= 1000:
        parser.error("--seeds: must be in [1, 1000]")
    if not args.workers >= 1:
        parser.error("--workers: must be >= 1")
    figure = Path(args.figure or ROOT / "docs" / "figures"
                  / f"estimator_convergence_{args.scenario}.png")
    path, failed = convergence_figure(args.scenario, args.estimators, args.noise, args.seeds,
                                      args.workers, figure, lambda line: print(line, flush=True))
    for line in failed:
        print(f"error: {line}", file=sys.stderr)
    print(f"wrote {path}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

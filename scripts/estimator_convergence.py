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
from campaigns.runner import one_line_error, run_jobs  # noqa: E402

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
    online = [e for e in comparison.ESTIMATORS if e != comparison.OFFLINE]
    for est in args.estimators:
        if est not in online:
            parser.error(f"--estimators: unknown value '{est}' (allowed: {', '.join(online)})")
    if not 1 <= args.seeds <= 1000:
        parser.error("--seeds: must be in [1, 1000]")
    if not args.workers >= 1:
        parser.error("--workers: must be >= 1")
    figure = Path(args.figure or ROOT / "docs" / "figures"
                  / f"estimator_convergence_{args.scenario}.png")
    seeds = comparison.seeds_of(args.noise, args.seeds)
    jobs = {(est, seed): (args.scenario, est, args.noise, seed)
            for est in args.estimators for seed in seeds}
    traces, failed = {est: [] for est in args.estimators}, []

    def finished(key, trace):
        traces[key[0]].append(trace)
        print(f"  {key[0]} seed {key[1]}: done ({sum(map(len, traces.values()))}/{len(jobs)})",
              flush=True)

    def crashed(key, e):
        failed.append(f"{key[0]} seed {key[1]}: {one_line_error(e)}")

    run_jobs(comparison.k_error_trace, jobs, finished, crashed, workers=args.workers)
    for line in failed:
        print(f"error: {line}", file=sys.stderr)
    path = comparison.plot_k_error_traces(traces, args.scenario, args.noise, figure)
    print(f"wrote {path}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

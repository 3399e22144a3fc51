#!/usr/bin/env python3
"""The estimators side by side: the paper's BFGS (both modes), RLS, the EKF,
Hunt-Crossley, the naive baseline and an offline L-BFGS-B reference, on the
same scenarios, noise levels and seeds (campaigns/comparison.py).

  python scripts/compare_estimators.py [--seeds N] [--scenarios S ...]
      [--seeds-for SCENARIO=N ...] [--estimators E ...] [--noise L ...]
      [--workers W] [--out DIR] [--doc PATH] [--small]

Writes each run's record to DIR/runs/ as it finishes (rerunning the same
command resumes an interrupted campaign; a record is reused only for the same
task and the same named scenario as loaded, not across code changes: after
changing systems/, diagrams/ or campaigns/, use a fresh --out), then the Markdown table at --doc
(default docs/estimator_comparison.md; with --small DIR/estimator_comparison.md)
and its figures in figures/ beside it (comparison_*.png).
--small is the CI-size configuration: paper_sim1 only, 1.1 s simulated,
noise 0 and sigma, 2 seeds.
"""

import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # one core per worker process

from campaigns import comparison  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, like every other input error here
        self.exit(2, f"error: {message}\n")


def _error(message):
    print(f"error: {message}", file=sys.stderr)
    return 2


def _check(option, values, allowed):
    for v in values:
        if v not in allowed:
            return f"{option}: unknown value '{v}' (allowed: {', '.join(allowed)})"
    return None


def main(argv=None):
    parser = _Parser(description="Compare the impedance estimators on the same runs.")
    parser.add_argument("--seeds", type=int, default=None,
                        help="seeds per noisy level (>= 1; default 20, --small 2)")
    parser.add_argument("--seeds-for", nargs="+", default=[], metavar="SCENARIO=N",
                        help="fewer (or more) seeds for some scenarios, e.g. paper_sim2=5")
    parser.add_argument("--scenarios", nargs="+", default=None,
                        help=f"default all: {' '.join(comparison.SCENARIOS)}")
    parser.add_argument("--estimators", nargs="+", default=None,
                        help=f"default all: {' '.join(comparison.ESTIMATORS)}")
    parser.add_argument("--noise", nargs="+", default=None,
                        help=f"levels, default all: {' '.join(comparison.NOISE_LEVELS)}")
    parser.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument("--out", default=None, help="campaign directory (the run records; "
                        "default out/estimator_comparison[_small])")
    parser.add_argument("--doc", default=None, help="the Markdown table to write (default "
                        "docs/estimator_comparison.md; with --small in --out)")
    parser.add_argument("--small", action="store_true", help="the CI-size configuration")
    parser.add_argument("--no-progress", action="store_true", help="no per-task lines")
    args = parser.parse_args(argv)

    small = comparison.SMALL if args.small else {}
    scenarios = args.scenarios or small.get("scenarios") or list(comparison.SCENARIOS)
    estimators = args.estimators or list(comparison.ESTIMATORS)
    noise = args.noise or small.get("noise") or list(comparison.NOISE_LEVELS)
    seeds = args.seeds if args.seeds is not None else small.get("seeds", 20)
    for problem in (_check("--scenarios", scenarios, comparison.SCENARIOS),
                    _check("--estimators", estimators, list(comparison.ESTIMATORS)),
                    _check("--noise", noise, list(comparison.NOISE_LEVELS))):
        if problem:
            return _error(problem)
    if seeds < 1:
        return _error(f"--seeds: must be an integer >= 1 (got {seeds})")
    per_scenario = {}
    for item in args.seeds_for:
        name, _, n = item.partition("=")
        problem = _check("--seeds-for", [name], comparison.SCENARIOS)
        if problem:
            return _error(problem)
        try:
            per_scenario[name] = int(n)
        except ValueError:
            per_scenario[name] = 0
        if per_scenario[name] < 1:
            return _error(f"--seeds-for: {item}: must be SCENARIO=N with an integer N >= 1")
    if per_scenario:
        seeds = {"default": seeds, **per_scenario}
    if args.workers < 1:
        return _error(f"--workers: must be an integer >= 1 (got {args.workers})")
    out = Path(args.out or ROOT / "out" / ("estimator_comparison_small" if args.small
                                           else "estimator_comparison"))
    doc = Path(args.doc) if args.doc else (out / "estimator_comparison.md" if args.small
                                           else ROOT / "docs" / "estimator_comparison.md")
    command = "scripts/compare_estimators.py " + " ".join(
        a for a in (argv if argv is not None else sys.argv[1:]))
    try:
        records, info = comparison.compare(
            out, doc, command.strip(), scenarios, estimators, noise, seeds, args.workers,
            small.get("scenario_text"), progress=None if args.no_progress else sys.stderr)
    except KeyboardInterrupt:
        print(f"\ninterrupted: the finished runs are kept in {out}/runs; rerun the same "
              "command to resume", file=sys.stderr)
        return 130
    except OSError as e:
        written = Path(e.filename or out).resolve()
        is_doc = not written.is_relative_to(out.resolve()) \
            or written in (doc.resolve(), doc.with_name(f".{doc.name}.tmp").resolve()) \
            or written.is_relative_to((doc.parent / "figures").resolve())
        flag, where = ("--doc", doc) if is_doc else ("--out", out)
        return _error(f"{flag}: cannot write to {where}: {e.strerror or e}")
    crashes = [r for r in records if r["status"] == "crash"]
    print(f"{len(records)} tasks ({info['ran']} run now, {info['resumed']} resumed), "
          f"{info['campaign_wall_time_s']:.0f} s wall; {len(crashes)} crashed")
    for r in crashes[:5]:
        t = r["task"]
        print(f"  crash: {t['scenario']} {t['estimator']} {t['noise']} seed {t['seed']}: "
              f"{r.get('error')}")
    print(f"  table: {doc}; records: {out / 'runs'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

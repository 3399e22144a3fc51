#!/usr/bin/env python3
"""Monte Carlo robustness campaigns: the point-mass loop, or the UR10 under sensor faults.

  python scripts/sweep.py --trials N --seed S --out DIR [--workers W] [--scheduler ADDRESS]
                          [--base SCENARIO] [--campaign point_mass|ur10_faults]
                          [--duration SECONDS] [--doc PAGE]
  python scripts/sweep.py --rerun SEED [--out DIR] [--base SCENARIO] [--campaign NAME]

--campaign point_mass (the default): random environments, noise and beta on
the point-mass loop (campaigns/point_mass.py says what is drawn and judged,
and why); ur10_faults: ur10_aluminium_plate with a random plate, noise, bias
and one sensor fault (campaigns/ur10_faults.py). --duration SECONDS replaces
the base's simulated time (a quick campaign).

Each finished trial is written to DIR/trials/NNNNN.json at once (atomically);
rerunning the same command skips those, so an interrupted campaign resumes
(a directory holding another campaign, seed or base is refused).
DIR/summary.json holds the campaign, the counts, error percentiles,
tolerances, the seeds of failed and crashed trials, the base scenario and
the wall time; --doc PAGE also writes them as a Markdown results page
stating the command, the commit and the date. --rerun SEED runs one trial by
its seed and prints its result (with --out, with that directory's campaign
and base, and whether it reproduces the recorded one).

Trials run in local processes (--workers, default the number of CPUs), or on a
Dask distributed cluster with --scheduler ADDRESS (needs dask[distributed]).
"""

import argparse
import json
import os
import sys

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # one core per worker process

from campaigns import runner  # noqa: E402


def _error(message):
    print(f"error: {message}", file=sys.stderr)
    return 2


def _rerun(args):
    try:
        result = runner.rerun(args.rerun, args.out, args.campaign, args.base, args.duration)
    except runner.SweepError as e:
        return _error(str(e))
    record, recorded = result.record, result.recorded
    print(json.dumps({key: value for key, value in record.items() if key != "traceback"},
                     indent=1))
    if record["status"] == "crash" and "traceback" in record:
        print(record["traceback"], file=sys.stderr)
    if recorded is not None:
        print(f"recorded result in {args.out}: trial {recorded['index']:05d}; "
              f"{'reproduced' if result.reproduced else 'NOT reproduced'}", file=sys.stderr)
        return 0 if result.reproduced else 1
    return 0 if record["status"] == "ok" else 1


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, like every other input error here
        self.exit(2, f"error: {message}\n")


def main(argv=None):
    parser = _Parser(description="Monte Carlo robustness campaigns (the point-mass loop, "
                                 "or the UR10 under sensor faults).")
    parser.add_argument("--trials", type=int, help="number of trials (>= 1)")
    parser.add_argument("--seed", type=int, default=None,
                        help="the campaign's seed (>= 0); trial seeds derive from it")
    parser.add_argument("--out", default=None, help="campaign directory (results, summary)")
    parser.add_argument("--workers", type=int, default=None,
                        help="local worker processes (default: the number of CPUs)")
    parser.add_argument("--scheduler", default=None,
                        help="a Dask scheduler address, e.g. tcp://host:8786 (replaces "
                             "the local processes)")
    parser.add_argument("--base", default=None,
                        help="the base scenario (default: the campaign's, "
                             f"{runner.get_campaign(runner.DEFAULT_CAMPAIGN).base} for "
                             "point_mass); the campaign's base text and the trial's draws "
                             "override it")
    parser.add_argument("--campaign", default=None,
                        help="which campaign: " + ", ".join(
                            f"{c.name} ({c.description})" for c in runner.campaigns())
                        + f" (default {runner.DEFAULT_CAMPAIGN})")
    parser.add_argument("--duration", type=float, default=None, metavar="SECONDS",
                        help="replace the base's simulated time (a quick campaign)")
    parser.add_argument("--rerun", type=int, default=None, metavar="SEED",
                        help="run one trial by its seed (from failure_seeds) and print it")
    parser.add_argument("--doc", default=None, metavar="PAGE",
                        help="also write the campaign's report as a Markdown page, e.g. "
                             "docs/campaigns.md (with the command, commit and date)")
    parser.add_argument("--no-progress", action="store_true", help="no per-trial lines")
    args = parser.parse_args(argv)
    if args.campaign is not None:
        try:
            runner.get_campaign(args.campaign)
        except runner.SweepError as e:
            return _error(str(e))
    if args.duration is not None and not 0 < args.duration <= 3600:
        return _error(f"--duration: must be in (0, 3600] s (got {args.duration:g})")
    if args.rerun is not None:
        if not 0 <= args.rerun < 2 ** 32:
            return _error(f"--rerun: must be a trial seed in [0, 2^32) (got {args.rerun})")
        return _rerun(args)
    if args.trials is None:
        return _error("--trials: required (or --rerun SEED)")
    if args.trials < 1:
        return _error(f"--trials: must be >= 1 (got {args.trials})")
    if args.seed is None:
        return _error("--seed: required")
    if args.seed < 0:
        return _error(f"--seed: must be >= 0 (got {args.seed})")
    if args.workers is not None and args.workers < 1:
        return _error(f"--workers: must be >= 1 (got {args.workers})")
    if args.out is None:
        return _error("--out: required (the campaign directory)")
    try:
        summary = runner.run_campaign(
            args.trials, args.seed, args.out, workers=args.workers, scheduler=args.scheduler,
            base=args.base, progress=None if args.no_progress else sys.stderr,
            campaign=args.campaign or runner.DEFAULT_CAMPAIGN, duration=args.duration)
    except runner.SweepError as e:
        return _error(str(e))
    except KeyboardInterrupt:
        done = len(os.listdir(os.path.join(args.out, "trials"))) \
            if os.path.isdir(os.path.join(args.out, "trials")) else 0
        print(f"\ninterrupted: {done} trial results kept in {args.out}/trials; rerun the "
              "same command to resume", file=sys.stderr)
        return 130
    except OSError as e:
        return _error(f"--out: cannot write to {args.out}: {e.strerror or e}")
    if args.doc:
        command = "scripts/sweep.py " + " ".join(argv if argv is not None else sys.argv[1:])
        try:
            runner.write_report_page(args.doc, summary, command)
        except OSError as e:
            return _error(f"--doc: cannot write to {args.doc}: {e.strerror or e}")
    print(runner.report(summary))
    print(f"  results: {os.path.join(args.out, 'summary.json')}, "
          f"{os.path.join(args.out, 'trials')}/" + (f"; page: {args.doc}" if args.doc else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Monte Carlo robustness campaigns: the point-mass loop, or the UR10 under sensor faults.

  python scripts/sweep.py --trials N --seed S --out DIR [--workers W]
                          [--scheduler ADDRESS] [--base SCENARIO]
                          [--campaign point_mass|ur10_faults] [--duration SECONDS]
  python scripts/sweep.py --rerun SEED [--out DIR] [--base SCENARIO] [--campaign NAME]

--campaign point_mass (the default). Trial i of a campaign seeded with S has
its own seed (numpy SeedSequence([S, i])) and draws, on every axis
independently, the stiffness k (log-uniform, 1e2-1e5 N/m), the damping b
(uniform, 0-50 N s/m), the surface position (the base's plus up to +-2 cm)
and the sensor's noise_std (uniform, 0-0.2 N), and once the threshold beta
(uniform, 1-5 N, at least 10 noise sigmas); the sensor's seed is the trial's
seed. The scenario is the base (paper_sim1 with the sweep's gains,
diagrams/sweep.py BASE_TEXT) with those fields overridden, loaded and
validated by load_scenario. A trial succeeds when, on every axis, the final
|k - k_true| <= 5 % k_true, |p_e - p_e_true| <= 0.5 mm + 3 noise_std /
k_true, the true force at the end is within 5 % of F_d + 3 noise_std, no
logged signal is NaN and nothing raised. b is reported, not judged
(diagrams/sweep.py explains why).

--campaign ur10_faults: ur10_aluminium_plate with, per trial, the plate's
modulus (log-uniform, k = 6.3e3-1.4e4 N/m, where the loop settles), the
sensor's noise (0.5-3 x the scenario's), a constant bias (+-0.5 N per axis),
a bias walk (0-0.3 N/sqrt(s)) and one fault out of none, stale or NaN
dropouts (1-5 %), spikes (1-3 %, 1.5-2 N, with the estimator's
outlier_threshold at 1 N) and saturation (75-200 N); no sensor delay (one
sample of it makes the loop bounce). Success: k within 10 %, p_e within
1 mm, the true force at the end within 5 % of 50 N, no contact loss after
detection, no NaN but the NaN readings asked for, no exception
(diagrams/sweep.py UR10_RANGES and UR10_TOLERANCES say why).

--duration SECONDS replaces the base's simulated time (a quick campaign).

Each finished trial is written to DIR/trials/NNNNN.json at once (atomically);
rerunning the same command skips those, so an interrupted campaign resumes
(a directory holding another campaign, seed or base is refused).
DIR/summary.json holds the campaign, the counts, error percentiles,
tolerances, the seeds of failed and crashed trials, the base scenario and
the wall time. --rerun SEED runs one trial by its seed and prints its result
(with --out, with that directory's campaign and base, and whether it
reproduces the recorded one).

Trials run in local processes (--workers, default the number of CPUs), or on
a Dask distributed cluster with --scheduler ADDRESS (needs dask[distributed]).
"""

import argparse
import json
import os
import sys

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # one core per worker process

from diagrams import sweep  # noqa: E402
from diagrams.scenario import ScenarioError  # noqa: E402


def _error(message):
    print(f"error: {message}", file=sys.stderr)
    return 2


def _rerun(args):
    """One trial by its seed; with --out, with that campaign's base (its
    sweep.json) and compared with its recorded result."""
    campaign = args.campaign or sweep.DEFAULT_CAMPAIGN
    base, base_text, recorded = args.base, None, None
    if args.out:
        manifest = sweep.read_manifest(args.out)
        if manifest is not None:
            have = sweep.manifest_campaign(manifest)
            if args.campaign is not None and args.campaign != have:
                return _error(f"--campaign: {args.out} holds a {have} campaign, not "
                              f"{args.campaign}")
            campaign = have
            if not args.base_given:
                base, base_text = manifest["base"], manifest["base_text"]
        trials_dir = os.path.join(args.out, "trials")
        for name in sorted(os.listdir(trials_dir)) if os.path.isdir(trials_dir) else []:
            try:
                with open(os.path.join(trials_dir, name)) as f:
                    r = json.load(f)
            except (OSError, ValueError):
                continue
            if r.get("seed") == args.rerun:
                recorded = r
                break
    base, base_text = sweep.resolve_base(campaign, base, base_text)
    if args.duration is not None:
        base_text = sweep.with_duration(base_text, args.duration)
    try:
        sweep.trial_scenario(args.rerun, base, base_text, campaign)
    except ScenarioError as e:
        return _error(f"--base: {e}")
    record = sweep.run_trial(args.rerun, base, base_text,
                             index=recorded["index"] if recorded else None, campaign=campaign)
    print(json.dumps({key: value for key, value in record.items() if key != "traceback"},
                     indent=1))
    if record["status"] == "crash" and "traceback" in record:
        print(record["traceback"], file=sys.stderr)
    if recorded is not None:
        same = sweep.records_match(record, recorded)
        print(f"recorded result in {args.out}: trial {recorded['index']:05d}; "
              f"{'reproduced' if same else 'NOT reproduced'}", file=sys.stderr)
        return 0 if same else 1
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
                             f"{sweep.BASE_SCENARIO} for point_mass); the campaign's base "
                             "text and the trial's draws override it")
    parser.add_argument("--campaign", default=None,
                        help="which campaign: " + ", ".join(
                            f"{c.name} ({c.description})" for c in sweep.CAMPAIGNS.values())
                        + f" (default {sweep.DEFAULT_CAMPAIGN})")
    parser.add_argument("--duration", type=float, default=None, metavar="SECONDS",
                        help="replace the base's simulated time (a quick campaign)")
    parser.add_argument("--rerun", type=int, default=None, metavar="SEED",
                        help="run one trial by its seed (from failure_seeds) and print it")
    parser.add_argument("--no-progress", action="store_true", help="no per-trial lines")
    args = parser.parse_args(argv)
    if args.campaign is not None:
        try:
            sweep.get_campaign(args.campaign)
        except sweep.SweepError as e:
            return _error(str(e))
    if args.duration is not None and not 0 < args.duration <= 3600:
        return _error(f"--duration: must be in (0, 3600] s (got {args.duration:g})")
    campaign = args.campaign or sweep.DEFAULT_CAMPAIGN
    args.base_given = args.base is not None
    args.base = args.base or sweep.get_campaign(campaign).base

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
    if args.scheduler is not None:
        try:
            import dask.distributed  # noqa: F401
        except ImportError:
            return _error("--scheduler: dask.distributed is not installed "
                          "(pip install 'dask[distributed]')")
    base_text = sweep.get_campaign(campaign).base_text
    if args.duration is not None:
        base_text = sweep.with_duration(base_text, args.duration)
    try:
        sweep.trial_scenario(sweep.trial_seed(args.seed, 0), args.base, base_text, campaign)
    except ScenarioError as e:
        return _error(f"--base: {e}")
    try:
        summary = sweep.run_sweep(args.trials, args.seed, args.out, workers=args.workers,
                                  scheduler=args.scheduler, base=args.base,
                                  base_text=base_text,
                                  progress=None if args.no_progress else sys.stderr,
                                  campaign=campaign)
    except sweep.SweepError as e:
        return _error(str(e))
    except KeyboardInterrupt:
        done = len(os.listdir(os.path.join(args.out, "trials"))) \
            if os.path.isdir(os.path.join(args.out, "trials")) else 0
        print(f"\ninterrupted: {done} trial results kept in {args.out}/trials; rerun the "
              "same command to resume", file=sys.stderr)
        return 130
    except OSError as e:
        return _error(f"--out: cannot write to {args.out}: {e.strerror or e}")
    print(sweep.report(summary))
    print(f"  results: {os.path.join(args.out, 'summary.json')}, "
          f"{os.path.join(args.out, 'trials')}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Speed figures: real-time factor of each scenario (median of 5 runs), the
estimator's microseconds per update, and where a run's time goes.

  python scripts/benchmark.py [SCENARIO ...] [--repeats N] [--json FILE] [--doc PAGE]

With --doc, also writes the figures as a page (docs/speed.md). The machines
are shared and noisy: compare medians and ratios measured in one run.
"""

import argparse
import json
import os
import sys
import time

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from campaigns.studies.speed import measure, page, scenarios_of  # noqa: E402
from diagrams.scenario import ScenarioError  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="*", help="default: every named scenario")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", help="also write the figures to this file")
    parser.add_argument("--doc", help="also write them as a page (e.g. docs/speed.md)")
    args = parser.parse_args()
    if args.repeats < 1:
        parser.error("--repeats: must be >= 1")
    try:
        scenarios = scenarios_of(args.scenarios)
    except ScenarioError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    started = time.perf_counter()
    results = measure(scenarios, args.repeats)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
    if args.doc:
        command = " ".join(["scripts/benchmark.py", *sys.argv[1:]])
        with open(args.doc, "w") as f:
            f.write(page(results, scenarios, command, time.perf_counter() - started))
        print(f"wrote {args.doc}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

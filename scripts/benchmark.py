#!/usr/bin/env python3
"""Speed figures: real-time factor of each scenario (median of 5 runs), the
estimator's microseconds per update, and where a run's time goes.

  python scripts/benchmark.py [SCENARIO ...] [--repeats N] [--json FILE]
"""

import argparse
import json
import os
import statistics
import sys

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from diagrams.benchmarks import (estimator_update_cost, numpy_reference_loop,  # noqa: E402
                                 python_loop_floor, realtime_factor, time_by_file)
from diagrams.scenario import ScenarioError, load_scenario, scenario_names  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="*", help="default: every named scenario")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", help="also write the figures to this file")
    args = parser.parse_args()
    if args.repeats < 1:
        parser.error("--repeats: must be >= 1")
    try:
        scenarios = {n: load_scenario(n) for n in args.scenarios or scenario_names()}
    except ScenarioError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    results = {}
    print(f"{'scenario':<16} {'sim s':>6} {'wall s (median)':>16} {'x real time':>12} "
          f"{'estimator us/update (median, p90)':>34}")
    for name, scenario in scenarios.items():
        rtf = realtime_factor(scenario, args.repeats)
        cost = estimator_update_cost(scenario)
        results[name] = {**rtf, "estimator_update": cost}
        print(f"{name:<16} {scenario.simulation_duration:6.1f} "
              f"{rtf['median_wall_time_s']:16.3f} {rtf['realtime_factor']:12.2f} "
              f"{cost['median_us']:22.1f}, {cost['p90_us']:8.1f}", flush=True)
    points = [n for n, s in scenarios.items() if s.station == "point_mass"]
    if points:
        name = points[0]
        walls = [numpy_reference_loop(scenarios[name]) for _ in range(args.repeats)]
        reference = statistics.median(walls)
        ratio = reference / results[name]["median_wall_time_s"]
        results["numpy_reference"] = {"scenario": name, "median_wall_time_s": reference,
                                      "diagram_speed_over_numpy": ratio}
        print(f"\nplain numpy loop of {name} (no estimator), same run: median "
              f"{reference:.3f} s, {scenarios[name].simulation_duration / reference:.2f}x "
              f"real time; the Drake diagram runs {ratio:.2f} times as fast")
        pm = scenarios[name].plant
        floor = python_loop_floor(pm.time_step, scenarios[name].simulation_duration,
                                  args.repeats)
        results["python_loop_floor"] = {"scenario": name, **floor}
        print(f"the same loop with a do-nothing Python controller (the C++ plant and sensor, "
              f"the logger), same run: {floor['realtime_factor']:.2f}x "
              f"real time, {floor['us_per_step']:.1f} us per {pm.time_step * 1e3:g} ms step; "
              f"{name} runs at {results[name]['realtime_factor'] / floor['realtime_factor']:.2f}"
              " of that ceiling")
    results["time_by_file"] = {}
    for name in list(scenarios)[:1] + [n for n in scenarios if n.startswith("ur10")][:1]:
        shares = time_by_file(scenarios[name])
        results["time_by_file"][name] = shares
        print(f"\nwhere the time goes in {name} (profiled run, own time):")
        for key, share in shares.items():
            print(f"  {100 * share:5.1f} %  {key}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())

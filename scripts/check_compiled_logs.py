#!/usr/bin/env python3
"""Every point-mass and UR10 named scenario (or the scenarios named) run
twice, with the compiled systems the loop and the UR10 station run by
default and with the Python reference systems they mirror
(diagrams.implementations), and the two runs' log.npz compared bit for bit;
where they differ (on a point-mass plane task, once the geometric normal is
accepted: the plane fit's pseudo-inverse is the same to rounding only) also
from which time and by how much, relative to each signal's size.

  python scripts/check_compiled_logs.py [SCENARIO ...] [--scenario_text YAML] [--out DIR]

Writes each run's results to DIR/SCENARIO/compiled and DIR/SCENARIO/python
(default a temporary directory, removed afterwards). Prints one line per
scenario, identical or where the logs differ, with both runs' wall times.
Exit codes: 0 every log identical, 1 a log differs, 2 bad input.
"""

import argparse
import os
import sys
import tempfile
from pathlib import Path

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

import numpy as np  # noqa: E402

from diagrams.implementations import (log_agreement, log_differences,  # noqa: E402
                                      python_references)
from diagrams.run import SimulationError, run  # noqa: E402
from diagrams.scenario import (PointMass, ScenarioError, Ur10, load_scenario,  # noqa: E402
                               scenario_names)


def point_mass_names():
    """The named scenarios on the point-mass station."""
    return [n for n in scenario_names() if isinstance(load_scenario(n).station, PointMass)]


def ur10_names():
    """The named scenarios on the UR10 station."""
    return [n for n in scenario_names() if isinstance(load_scenario(n).station, Ur10)]


def run_both(name, scenario, out):
    """Run the scenario with the compiled and the Python systems, results in
    out/compiled and out/python; returns ({which: log.npz as a dict},
    {which: wall time in s})."""
    logs, walls = {}, {}
    for which in ("compiled", "python"):
        directory = Path(out) / which
        try:
            if which == "python":
                with python_references():
                    summary = run(scenario, name, directory, progress=None)
            else:
                summary = run(scenario, name, directory, progress=None)
        except SimulationError as e:  # what ran is written: compare it too
            summary = e.summary
        walls[which] = summary["wall_time_s"]
        with np.load(directory / "log.npz") as log:
            logs[which] = dict(log)
    return logs, walls


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="*",
                        help="default: every point-mass and UR10 named scenario")
    parser.add_argument("--scenario_text", default=None, help="YAML overriding fields")
    parser.add_argument("--out", default=None, help="keep the runs' results here")
    args = parser.parse_args(argv)
    try:
        names = args.scenarios or point_mass_names() + ur10_names()
        scenarios = {n: load_scenario(n, args.scenario_text) for n in names}
    except ScenarioError as e:
        print(f"check_compiled_logs.py: {e}", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as scratch:
        root = Path(args.out or scratch)
        differing = 0
        for name, scenario in scenarios.items():
            logs, walls = run_both(name, scenario, root / Path(name).stem)
            lines = log_differences(logs["compiled"], logs["python"])
            differing += bool(lines)
            print(f"{name}: {'differs' if lines else 'identical'} "
                  f"({len(logs['python'])} arrays; compiled {walls['compiled']:.2f} s, "
                  f"Python {walls['python']:.2f} s)", flush=True)
            for line in lines:
                print(f"  {line}")
            if lines:
                row, relative = log_agreement(logs["compiled"], logs["python"])
                largest = sorted(relative.items(), key=lambda item: -item[1])
                print(f"  identical until t = {logs['python']['time'][row]:.4f} s; then the "
                      f"largest differences relative to the signals' sizes: "
                      + ", ".join(f"{name} {value:.2g}" for name, value in largest[:4])
                      + "; " + ", ".join(f"{name} {relative[name]:.2g}" for name in
                                         ("state", "stiffness", "damping", "surface_normal")
                                         if name in relative))
    return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main())

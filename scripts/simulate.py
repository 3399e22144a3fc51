#!/usr/bin/env python3
"""Run one scenario and report.

  python scripts/simulate.py SCENARIO [--scenario_text YAML] [--out DIR]
  python scripts/simulate.py SCENARIO [--scenario_text YAML] --graphviz FILE

SCENARIO is a name from diagrams/scenarios.yaml or a path to a YAML file.
With --out, writes DIR/summary.json, DIR/log.npz, PNG figures and
DIR/scenario.yaml, the resolved scenario: `simulate.py DIR/scenario.yaml`
reruns the run bit for bit (and reports the original scenario's name).
With --graphviz, writes the closed loop's diagram (GetGraphvizString) to
FILE and does not simulate.

The last line printed is the run's verdict. Exit codes: 0 settled; 4 the run
completed but did not do what was asked (not_settled, overshoot, bounced,
no_contact, no_map); 3 protective stop; 1 diverged or solver failure (what ran
is kept in --out); 2 bad input, found before the simulation starts; 130
(SIGINT) or 143 (SIGTERM) interrupted: the simulation ends at its next chunk
and what ran is kept in --out (verdict interrupted).
"""

import time

STARTED = time.perf_counter()  # the process's time is counted from here

import argparse, os, sys, tempfile  # noqa: E401,E402

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from diagrams.results import VERDICTS, report_lines, start_lines  # noqa: E402
from diagrams.run import (OutDirError, SimulationError, build_station,  # noqa: E402
                          catch_interrupts, check_out_dir, run, scenario_name, start_meshcat)
from diagrams.ur10_station import ModelFileError, ReachError  # noqa: E402
from diagrams.scenario import ScenarioError, Ur10, load_scenario, scenario_names  # noqa: E402
from diagrams.schema import tag  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    try:
        return _main(argv)
    except KeyboardInterrupt:  # before the simulation, or a second Ctrl-C
        print("\ninterrupted", file=sys.stderr)
        return 130


def _main(argv):
    parser = argparse.ArgumentParser(
        description="Simulate a contact scenario (named scenarios: "
                    + ", ".join(scenario_names()) + ").")
    parser.add_argument("scenario", help="a scenario name or a YAML file")
    parser.add_argument("--scenario_text", default=None,
                        help="YAML overriding fields, e.g. '{sensor: {threshold: 2.0}}'")
    parser.add_argument("--out", default=None, help="directory for results and figures")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--meshcat", action="store_true",
                        help="show the run live in Meshcat (a 3-D station) and record it "
                             "(replay.html in --out, or without --out in a temporary "
                             "folder whose path is printed); then, on a terminal, keep "
                             "serving until Enter or end of input (without a terminal on "
                             "stdin it does not wait)")
    parser.add_argument("--graphviz", metavar="FILE", default=None,
                        help="write the closed loop's diagram as Graphviz (dot) text to FILE "
                             "and exit without simulating")
    parser.add_argument("--meshcat_host", default="localhost",
                        help="the interface Meshcat listens on (default localhost)")
    args = parser.parse_args(argv)
    try:
        scenario = load_scenario(args.scenario, args.scenario_text)
    except ScenarioError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    name = scenario_name(args.scenario)
    if args.out is not None and args.graphviz is None:
        try:
            check_out_dir(args.out)
        except OutDirError as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
    if args.graphviz is not None:
        try:
            dot = build_station(scenario).diagram.GetGraphvizString()
        except (ReachError, ModelFileError) as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
        try:
            with open(args.graphviz, "w") as f:
                f.write(dot)
        except OSError as e:
            print(f"error: --graphviz: cannot write {args.graphviz}: {e.strerror}",
                  file=sys.stderr)
            return 2
        print(f"{name}: the diagram is in {args.graphviz}")
        return 0
    meshcat = None
    if args.meshcat:
        if not isinstance(scenario.station, Ur10):
            print("error: --meshcat: this scenario has no 3-D model (station "
                  f"{tag(scenario.station)}); use a !Ur10 scenario", file=sys.stderr)
            return 2
        if args.out is None:  # keep the recording: results go to a temporary folder
            try:
                safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in name)
                args.out = tempfile.mkdtemp(prefix=f"simulate_{safe}_")
                print(f"Meshcat: no --out; the results and replay.html go to {args.out}",
                      flush=True)
            except OSError as e:
                print(f"Meshcat: no --out and no temporary folder ({e.strerror}): the run "
                      "is shown live but not recorded", file=sys.stderr)
        meshcat = start_meshcat(args.meshcat_host)
        print(f"Meshcat: {meshcat.web_url()}", flush=True)
    for line in start_lines(scenario, name):
        print(line, flush=True)
    try:
        with catch_interrupts() as interrupts:
            summary = run(scenario, name=name, out_dir=args.out,
                          progress=None if args.no_progress else sys.stderr, meshcat=meshcat,
                          source=args.scenario, scenario_text=args.scenario_text,
                          interrupts=interrupts, process_started=STARTED)
    except OSError as e:
        print(f"error: cannot write results to {args.out}: {e.strerror}", file=sys.stderr)
        return 1
    except SimulationError as e:
        kept = f"; what ran is in {args.out}" if args.out else ""
        print(f"{'' if e.signum else 'error: '}{str(e).rstrip('.')}{kept}", file=sys.stderr)
        print(f"verdict: {e.verdict}")
        return e.exit_code
    except (ReachError, ModelFileError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print("\n".join(report_lines(summary, name, args.out)))
    if meshcat is not None:
        _wait_for_enter(meshcat)
    print(f"verdict: {summary['verdict']}: {summary['verdict_reason']}")
    return VERDICTS[summary["verdict"]]


def _wait_for_enter(meshcat) -> None:
    """Keep Meshcat serving until Enter, end of input or Ctrl-C on a terminal."""
    if not (sys.stdin is not None and sys.stdin.isatty()):
        print("Meshcat: stdin is not a terminal; not waiting", file=sys.stderr)
        return
    try:
        input(f"Meshcat is still serving {meshcat.web_url()}; press Enter to quit. ")
    except (EOFError, KeyboardInterrupt):
        print()


if __name__ == "__main__":
    sys.exit(main())

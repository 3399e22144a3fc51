"""Speed figures (docs/speed.md): the real-time factor of each scenario
(median of repeats), the estimator's microseconds per update, the
point-mass loops with the compiled systems against the Python ones, two
references for the machine's speed at that moment, and where a run's time
goes. The measurements are campaigns/studies/benchmarks.py's."""

import statistics

from campaigns.provenance import page_header
from campaigns.studies.benchmarks import (compiled_against_python, estimator_update_cost,
                                          loop_bounds, numpy_reference_loop,
                                          python_loop_floor, realtime_factor, time_by_file)
from diagrams.scenario import PointMass, load_scenario, scenario_names

# The noisy point-mass loop the Monte Carlo campaign runs: paper_sim1 with
# sensor noise (benchmarked as "paper_sim1 noisy").
NOISY = "{sensor: {noise_std: [0.1, 0.1, 0.1], seed: 1}}"
# The figures the loop is held to (docs/speed.md): real-time factor over the
# numpy loop's, per scenario, and the UR10 plate run's Python share.
TARGETS = {"paper_sim1": 1.2, "paper_sim1 noisy": 1.0, "paper_sim2": 0.08}
PYTHON_SHARE_TARGET = 0.05
# The loops measured with the compiled systems against the Python ones: the
# point-mass loops and the UR10 plates (whose station's own systems are
# compiled).
COMPILED_LOOPS = (*TARGETS, "ur10_aluminium_plate", "ur10_tilted_plate")
PROFILED = ("paper_sim1", "paper_sim1 noisy", "ur10_aluminium_plate")
NATIVE = "drake C++, pybind and the rest"


def python_share(shares):
    """The share of a profiled run's own time in the project's Python files."""
    return sum(v for k, v in shares.items() if k != NATIVE)


def page(results, scenarios, command, wall):
    """docs/speed.md from the benchmark's results."""
    lines = page_header("Speed", command, wall) + [
        "Real-time factor of each named scenario (median of the repeats), the estimator's "
        "microseconds per 3-axis update (the loop's own estimator, on the plane tasks the plane "
        "estimator, its ports fixed sample by sample from a run's log), "
        "two references for the machine's speed at that moment, and where a run's time goes "
        "(profiled own time per file). All from one run of the command: on a shared machine "
        "medians move by tens of percent within an hour, so compare ratios within one page.",
        "", "| scenario | simulated [s] | wall [s] (median) | x real time | "
        "estimator us/update (median, p90) |", "|---|---|---|---|---|"]
    for name, scenario in scenarios.items():
        r = results[name]
        cost = r["estimator_update"]
        lines.append(f"| {name} | {scenario.simulation_duration:g} | "
                     f"{r['median_wall_time_s']:.3f} | {r['realtime_factor']:.2f} | "
                     f"{cost['median_us']:.1f}, {cost['p90_us']:.1f} |")
    lines.append("")
    if results.get("compiled_against_python"):
        lines += [
            "The point-mass loops with the compiled systems, which they run by default "
            "(systems.compiled: the plant, the sensor, the controller, the protective stop's "
            "monitor and the cumulative estimator, C++ LeafSystems), and with the Python "
            "reference systems they mirror (diagrams.implementations.python_references: the "
            "symbolic plant, sensor and controller, the Python monitor and estimator); the "
            "UR10 plates with the station's own systems compiled (the tool frame's state, the "
            "tared wrist force, speedl's sampler, the gravity compensation, the contact "
            "force) and the loop's cumulative estimator, and with their Python references; "
            "runs "
            "interleaved, median of the repeats; the two write the same logs to the bit "
            "(scripts/check_compiled_logs.py). Microseconds per plant step (wall time over "
            "the steps of the run) and the estimator's microseconds per update (median, as "
            "above):", "",
            "| loop | steps | compiled us/step | compiled x real time | Python us/step | "
            "Python x real time | compiled speed-up | estimator us/update compiled, Python |",
            "|---|---|---|---|---|---|---|---|"]
        for loop, r in results["compiled_against_python"].items():
            c, p = r["compiled"], r["python"]
            speedup = p["median_wall_time_s"] / c["median_wall_time_s"]
            lines.append(
                f"| {loop} | {c['steps']} | {c['us_per_step']:.1f} | "
                f"{c['realtime_factor']:.2f} | {p['us_per_step']:.1f} | "
                f"{p['realtime_factor']:.2f} | {speedup:.2f}x | "
                f"{c['estimator_update']['median_us']:.1f}, "
                f"{p['estimator_update']['median_us']:.1f} |")
        lines.append("")
    if "numpy_reference" in results:
        ref, floor = results["numpy_reference"], results["python_loop_floor"]
        name = ref["scenario"]
        lines += [
            f"The reference, same run: a tight numpy loop of {name} (plant, sensor and "
            "controller on 3-vectors, one vectorised contact force per step, the desired "
            "trajectory evaluated inline, no estimator; campaigns/studies/benchmarks.py "
            f"numpy_reference_loop) ran at {ref['realtime_factor']:.2f}x real time "
            f"(median {ref['median_wall_time_s']:.3f} s). Each loop's real-time factor over "
            "it:", "", "| loop | x the numpy loop | target |", "|---|---|---|"]
        for loop, ratio in ref["ratios"].items():
            lines.append(f"| {loop} | {ratio:.2f} | {TARGETS[loop]:g} |")
        lines += [
            "", "What bounds each loop, same run (campaigns/studies/benchmarks.py "
            "loop_bounds): the "
            "same loop with the protective stop's check sampled once a second, and with the "
            "estimator's update sampled once a second too, which leaves the plant, the "
            "sensor, the controller, the stop's alert, the loggers and the Simulator. Those "
            "loops do less than the real one (no stop; no estimate): bounds on what taking "
            "each part out of the per-step path can give, over the numpy loop.", "",
            "| loop | as is | without the stop's check | without the check and the estimator |",
            "|---|---|---|---|"]
        for loop, bounds in results.get("loop_bounds", {}).items():
            lines.append(f"| {loop} | {ref['ratios'][loop]:.2f} | " + " | ".join(
                f"{rtf / ref['realtime_factor']:.2f}" for rtf in bounds.values()) + " |")
        lines += [
            "", "The same point-mass loop with a do-nothing Python controller (the C++ plant "
            f"and noise-free sensor, a logger) ran at {floor['realtime_factor']:.2f}x real "
            f"time ({floor['us_per_step']:.1f} us per step).", ""]
    for name, shares in results["time_by_file"].items():
        lines += [f"Where the time goes in {name} (own time; the project's Python files "
                  f"{100 * python_share(shares):.1f} %"
                  + (f", target at most {100 * PYTHON_SHARE_TARGET:.0f} %"
                     if name == "ur10_aluminium_plate" else "") + "):", "",
                  "| share | where |", "|---|---|"]
        lines += [f"| {100 * share:.1f} % | {key} |" for key, share in shares.items()]
        lines.append("")
    return "\n".join(lines)


def scenarios_of(names=()):
    """The benchmarked scenarios by name (default every named one), with
    "paper_sim1 noisy" beside paper_sim1. Raises ScenarioError."""
    scenarios = {n: load_scenario(n) for n in names or scenario_names()}
    if "paper_sim1" in scenarios:
        scenarios["paper_sim1 noisy"] = load_scenario("paper_sim1", NOISY)
    return scenarios


def measure(scenarios, repeats=5):
    """Every figure of the page, printed as it is measured; returns them as
    a dict (what --json writes)."""
    results = {}
    print(f"{'scenario':<16} {'sim s':>6} {'wall s (median)':>16} {'x real time':>12} "
          f"{'estimator us/update (median, p90)':>34}")
    for name, scenario in scenarios.items():
        rtf = realtime_factor(scenario, repeats)
        cost = estimator_update_cost(scenario)
        results[name] = {**rtf, "estimator_update": cost}
        print(f"{name:<16} {scenario.simulation_duration:6.1f} "
              f"{rtf['median_wall_time_s']:16.3f} {rtf['realtime_factor']:12.2f} "
              f"{cost['median_us']:22.1f}, {cost['p90_us']:8.1f}", flush=True)
    results["compiled_against_python"] = {}
    for loop in [n for n in COMPILED_LOOPS if n in scenarios]:
        pair = compiled_against_python(scenarios[loop], repeats)
        results["compiled_against_python"][loop] = pair
        c, p = pair["compiled"], pair["python"]
        print(f"{loop:<20} compiled {c['us_per_step']:.1f} us/step "
              f"({c['realtime_factor']:.2f}x real time), Python {p['us_per_step']:.1f} us/step "
              f"({p['realtime_factor']:.2f}x); estimator "
              f"{c['estimator_update']['median_us']:.1f} against "
              f"{p['estimator_update']['median_us']:.1f} us/update", flush=True)
    points = [n for n, s in scenarios.items() if isinstance(s.station, PointMass)]
    if points:
        name = points[0]
        walls = [numpy_reference_loop(scenarios[name]) for _ in range(repeats)]
        reference = statistics.median(walls)
        rtf = scenarios[name].simulation_duration / reference
        ratios = {loop: results[loop]["realtime_factor"] / rtf for loop in TARGETS
                  if loop in results}
        results["numpy_reference"] = {"scenario": name, "median_wall_time_s": reference,
                                      "realtime_factor": rtf, "ratios": ratios}
        print(f"\ntight numpy loop of {name} (no estimator), same run: median "
              f"{reference:.3f} s, {rtf:.2f}x real time; real-time factor over it:")
        for loop, ratio in ratios.items():
            print(f"  {loop:<20} {ratio:6.2f}  (target {TARGETS[loop]:g})")
        results["loop_bounds"] = {}
        for loop in ratios:
            bounds = loop_bounds(scenarios[loop], repeats)
            results["loop_bounds"][loop] = bounds
            print(f"  {loop:<20} bounds over the numpy loop: " + ", ".join(
                f"{key} {value / rtf:.2f}" for key, value in bounds.items()), flush=True)
        pm = scenarios[name].station
        floor = python_loop_floor(pm.time_step, scenarios[name].simulation_duration,
                                  repeats)
        results["python_loop_floor"] = {"scenario": name, **floor}
        print(f"the same loop with a do-nothing Python controller (the C++ plant and sensor, "
              f"the logger), same run: {floor['realtime_factor']:.2f}x "
              f"real time, {floor['us_per_step']:.1f} us per {pm.time_step * 1e3:g} ms step")
    results["time_by_file"] = {}
    for name in [n for n in PROFILED if n in scenarios] or list(scenarios)[:1]:
        shares = time_by_file(scenarios[name])
        results["time_by_file"][name] = shares
        print(f"\nwhere the time goes in {name} (profiled run, own time; project Python "
              f"{100 * python_share(shares):.1f} %):")
        for key, share in shares.items():
            print(f"  {100 * share:5.1f} %  {key}")
    return results

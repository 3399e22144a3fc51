"""How well does a raster scan map a stiffer patch in a compliant plane,
over the patch's stiffness ratio, the excitation that separates k from the
surface's position, the estimator's tracking of k, the scan speed and the
sensor's noise? (docs/stiffness_map.md)

Runs `point_mass_stiffness_map` with one change per case (CASES), each long
enough for its raster and held press (diagrams.scenario.raster_duration),
and reports per run its summary's `stiffness_map` section (the located
patch's boundary and centre against the truth, k against the local truth
and its standard errors' coverage, the true normal force along the lines)
beside the run's verdict, overshoot and contact losses.
"""

import shutil
import sys
import time
from pathlib import Path

from campaigns.provenance import page_header
from diagrams.run import SimulationError, run
from diagrams.scenario import load_scenario, raster_duration

SCENARIO = "point_mass_stiffness_map"
# The cases: label -> the overrides of the named scenario.
MODULATION = ("{task: {flat_surface: false, force_amplitude: 2.0, force_frequency: 10.0}, "
              "estimator: {forgetting_time: 0.1, change_test: false}}")
CASES = {
    "3x (the scenario)": "",
    "1.5x": "{environment: {patch_ratio: 1.5}}",
    "10x": "{environment: {patch_ratio: 10.0}}",
    "3x, forgetting alone (20 ms)": "{estimator: {change_test: false, forgetting_time: 0.02}}",
    "3x, forgetting alone (50 ms)": "{estimator: {change_test: false}}",
    "3x, forgetting alone (200 ms)": "{estimator: {change_test: false, forgetting_time: 0.2}}",
    "3x, change test alone": "{estimator: {forgetting_time: 0.0}}",
    "3x, modulation alone (2 N at 10 Hz, 100 ms forgetting)": MODULATION,
    "3x, held plane and modulation (2 N at 10 Hz)":
        "{task: {force_amplitude: 2.0, force_frequency: 10.0}}",
    "3x at 20 mm/s": "{task: {slide_speed: 0.02}}",
    "3x, sensor noise 0.2 N": "{sensor: {noise_std: [0.2, 0.2, 0.2]}, "
                              "estimator: {force_noise_std: 0.35}}",
    "1.5x, sensor noise 0.2 N": "{environment: {patch_ratio: 1.5}, "
                                "sensor: {noise_std: [0.2, 0.2, 0.2]}, "
                                "estimator: {force_noise_std: 0.35}}",
    "3x, b_f 1 (the paper's)": "{controller: {bf: [1.0, 1.0, 1.0]}}",
    "10x, b_f 300": "{environment: {patch_ratio: 10.0}, controller: {bf: [300.0, 300.0, 300.0]}}",
}
# The UR10's: `ur10_stiffness_map` (a plate of compliant tiles) with one
# change per case, labels prefixed "UR10".
UR10_SCENARIO = "ur10_stiffness_map"
UR10_CASES = {
    "UR10 3x (the scenario)": "",
    "UR10 1.5x": "{environment: {patch_ratio: 1.5}}",
    "UR10 3x, sensor noise 3x": "{sensor: {noise_std: [0.1, 0.1, 0.45]}, "
                                "estimator: {force_noise_std: 0.45}}",
    "UR10 1.5x, sensor noise 3x": "{environment: {patch_ratio: 1.5}, "
                                  "sensor: {noise_std: [0.1, 0.1, 0.45]}, "
                                  "estimator: {force_noise_std: 0.45}}",
    "UR10 3x, friction 0.3": "{environment: {friction: 0.3}}",
    "UR10 3x at 10 mm/s": "{task: {slide_speed: 0.01}}",
}
ALL_CASES = {**CASES, **UR10_CASES}
# A run is long enough for its raster and this much more.
MARGIN_S = 0.5


def case_scenario(overrides, name=SCENARIO):
    """The named scenario with `overrides` (YAML text), its duration its
    raster's and held press's plus MARGIN_S."""
    scenario = load_scenario(name, overrides or None)
    duration = raster_duration(scenario) + MARGIN_S
    text = (overrides[:-1] + ", " if overrides else "{") + \
        f"simulation_duration: {duration:.6g}}}"
    return load_scenario(name, text)


def run_case(label, overrides, out):
    """One case's summary (run to out/<its name>), or the failure's."""
    name = "".join(c if c.isalnum() else "_" for c in label).strip("_")
    scenario = case_scenario(overrides, UR10_SCENARIO if label in UR10_CASES else SCENARIO)
    try:
        summary = run(scenario, name=name, out_dir=Path(out) / name, progress=None)
    except SimulationError as e:
        summary = e.summary
    print(f"{label}: {summary['verdict']}; " + row_text(summary), flush=True)
    return name, summary


def _mm(x):
    return "-" if x is None else f"{1e3 * x:.2g}"


def _pct(x):
    return "-" if x is None else f"{100 * x:.3g} %"


def row_text(summary) -> str:
    """One case's measures, as the page's table row reads them."""
    m = summary.get("stiffness_map") or {}
    force = m.get("force") or {}
    located = m.get("located")
    area = (f"{m['area_m2'] / m['true_area_m2']:.2f}" if m.get("area_m2") is not None
            and m.get("true_area_m2") else "-")
    extremes = force.get("extremes_n")
    band = force.get("band_n")
    return " | ".join([
        f"{m.get('k_ratio', float('nan')):.3g}" if m.get("k_ratio") else "-",
        "yes" if located else "no",
        _mm(m.get("patch_boundary_error_max_m")), _mm(m.get("patch_centre_error_m")), area,
        _pct(m.get("k_within_tolerance")), _pct(m.get("k_error_median")),
        _pct(m.get("std_coverage")), _pct(force.get("mean_error")),
        (f"{extremes[0]:.3g}-{extremes[1]:.3g} N in {band[0]:.3g}-{band[1]:.3g}"
         if extremes else "-"),
        _mm(force.get("outside_band_within_m")),
        f"{1e3 * m['scan_speed_m_s']:.3g}" if m.get("scan_speed_m_s") else "-",
        _pct(summary["force_overshoot"][0]), str(summary["contact_losses"][0]),
        summary["verdict"]])


def study(out="out/stiffness_map", doc=None, figures=None, command="scripts/stiffness_map.py",
          cases=None):
    """Every case of CASES (or `cases`, a subset of its labels), a line
    printed per run; with `doc` the page, with `figures` (a folder) the
    scenario's and the 10x case's stiffness_map.png copied there. Returns
    {label: summary}."""
    started = time.perf_counter()
    chosen = {label: ALL_CASES[label] for label in (cases or ALL_CASES)}
    names, results = {}, {}
    for label, overrides in chosen.items():
        names[label], results[label] = run_case(label, overrides, out)
    shown = []
    if figures:
        Path(figures).mkdir(parents=True, exist_ok=True)
        for label, target in (("3x (the scenario)", "point_mass_stiffness_map.png"),
                              ("10x", "point_mass_stiffness_map_10x.png"),
                              ("UR10 3x (the scenario)", "ur10_stiffness_map.png")):
            source = Path(out) / names.get(label, "") / "stiffness_map.png"
            if label in names and source.is_file():
                shutil.copy(source, Path(figures) / target)
                shown.append((label, target))
    if doc:
        base = load_scenario(SCENARIO)
        t, e = base.environment, base.task
        lines = page_header("Stiffness maps: a stiffer patch in a compliant plane", command,
                            time.perf_counter() - started) + [
            f"`{SCENARIO}` (docs/design.md, \"A stiffness map\"): a plane pitched "
            f"{t.pitch:g} deg, k = {t.stiffness:g} N/m, b = {t.damping:g} N s/m, mu "
            f"{t.friction:g}, with a patch of {1e3 * t.patch_size[0]:g} x "
            f"{1e3 * t.patch_size[1]:g} mm centred at ({1e3 * t.patch_centre[0]:g}, "
            f"{1e3 * t.patch_centre[1]:g}) mm in the plane's coordinates, k and b both "
            "`patch_ratio` times the base's. The point mass presses "
            f"{base.controller.desired_force[2]:g} N along the estimated normal and scans "
            f"{e.lines} lines of {1e3 * e.slide_distance:g} mm, {1e3 * e.line_spacing:g} mm "
            f"apart, at {1e3 * e.slide_speed:g} mm/s, then holds the press "
            f"{e.hold_time:g} s. One change per row from the scenario; each run lasts its "
            f"raster and held press plus {MARGIN_S:g} s.", "",
            "Columns (summary.json's `stiffness_map`, diagrams/results.py "
            "`stiffness_map_measures`): the ratio of the map's two levels (two-means on the "
            "line samples' k); whether every true crossing of the patch's outline along a "
            "line has an estimated crossing of the level halfway between them; the largest "
            "distance between the two along the lines (`patch_boundary_error_max_m`); the "
            "located patch's centre against the truth (`patch_centre_error_m`: the lines' "
            "intervals above the level, each a strip one spacing wide, so across the lines "
            "its edges are known to half a spacing); its area over the truth's; the share of "
            "the line samples more than 2 mm from the outline (probe and estimate) whose k "
            "is within 10 % of the truth at the estimate's position, and their median "
            "error; the share whose truth is within 3 standard errors; the true normal "
            "force along the lines more than 5 mm from the outline and 2 mm from the lines' "
            "ends: its mean against F_d and its extremes against F_d +- the modulation's "
            "amplitude + 5 %, and the largest distance from the outline at which it leaves "
            "that band (anywhere along the lines but the turns); the scan speed (median, in "
            "the plane); the first and held "
            "presses' overshoot; contact losses; the verdict.", "",
            "| case | levels' ratio | located | boundary max [mm] | centre [mm] | area / "
            "truth | k within 10 % | k error (median) | truth within 3 sigma | force mean "
            "error | force extremes | force off the band within [mm] | speed [mm/s] | "
            "overshoot | losses | verdict |",
            "|---|" + "---|" * 15]
        for label, summary in results.items():
            if label not in UR10_CASES:
                lines.append(f"| {label} | {row_text(summary)} |")
        lines.append("")
        ur10 = {label: summary for label, summary in results.items() if label in UR10_CASES}
        if ur10:
            lines += ur10_section(ur10)
        for label, target in shown:
            lines += [f"![{label}](figures/{target})", ""]
        Path(doc).write_text("\n".join(lines))
        print(f"wrote {doc}", file=sys.stderr)
    return results


def ur10_section(results) -> list[str]:
    """The page's UR10 section: the scenario's plate and raster, and a row
    per UR10 case (the columns of the point mass's table, k judged more than
    the face's half-width from the outline)."""
    base = load_scenario(UR10_SCENARIO)
    m, e = base.environment, base.task
    return [
        "## The UR10", "",
        f"`{UR10_SCENARIO}` (docs/design.md, \"A stiffness map\"): the aluminium plate's top a "
        f"{1e3 * m.layer_thickness:g} mm layer of compliant tiles (diagrams/tiled_plate.py), "
        f"k = {m.stiffness:g} N/m against the tool's face, with a patch of "
        f"{1e3 * m.patch_size[0]:g} x {1e3 * m.patch_size[1]:g} mm centred at "
        f"({1e3 * m.patch_centre[0]:g}, {1e3 * m.patch_centre[1]:g}) mm in the plate's "
        "coordinates, its modulus `patch_ratio` times the base's. The truth under the face "
        "is the tiles' law under its footprint (systems/tiled_plate_field.py: the area blend "
        "less the groove within the press depth of a seam). The arm presses "
        f"{base.controller.desired_force[2]:g} N along the estimated normal with the "
        f"estimate-scheduled gains and scans {e.lines} lines of {1e3 * e.slide_distance:g} mm, "
        f"{1e3 * e.line_spacing:g} mm apart, at {1e3 * e.slide_speed:g} mm/s, then holds the "
        f"press {e.hold_time:g} s.", "",
        "| case | levels' ratio | located | boundary max [mm] | centre [mm] | area / "
        "truth | k within 10 % | k error (median) | truth within 3 sigma | force mean "
        "error | force extremes | force off the band within [mm] | speed [mm/s] | "
        "overshoot | losses | verdict |",
        "|---|" + "---|" * 15,
        *[f"| {label} | {row_text(summary)} |" for label, summary in results.items()], ""]

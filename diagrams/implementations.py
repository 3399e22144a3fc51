"""Which implementation of the loop's per-step systems a scenario's loop
builds, and the check that the two give the same logs.

On a point-mass station (`!PointMass`) the loop runs the C++ LeafSystems of
systems.compiled: the plant (the axis-aligned one; the tilted plane's stays
systems/tilted_plane_plant.py's), the thresholded force sensor, the hybrid
controller or the plane task's controller, the protective stop's monitor
and the cumulative estimator or the plane estimator. The UR10 station
(`!Ur10`) runs its own per-step systems compiled
(`compiled_station_systems`): the tool frame's state, the tared wrist
force, speedl's sampler, the gravity compensation and, beside it for the
logs, the contact force on the probe; its loop runs the symbolic sensor and
controller evaluated in C++, the compiled cumulative estimator
(`compiled_estimators`) and the Python plane estimator. The systems they
mirror are their references: the Python LeafSystems, and the symbolic
sensor and controller. `python_references()` makes every loop built while
it lasts run those instead; tests/test_compiled_loop.py and
scripts/check_compiled_logs.py compare the two loops' logs bit for bit
(`log_differences`; on a plane task until the geometric normal is
accepted, and from then on to rounding, `log_agreement`:
tests/test_compiled_plane_estimator.py)."""

import contextlib

import numpy as np

from diagrams.scenario import PointMass, Ur10

_compiled = True


def compiled_systems(scenario) -> bool:
    """Whether the loop of `scenario` runs the compiled systems."""
    return _compiled and isinstance(scenario.station, PointMass)


def compiled_estimators(scenario) -> bool:
    """Whether the loop of `scenario` runs the compiled per-axis estimators
    (on every station: their ports are the station's measured signals, and
    their logs are the Python ones' to the bit on the UR10 too). The plane
    estimator is compiled where compiled_systems says (the point mass): on
    the UR10 its rounding-level difference after the normal's acceptance
    grows in the closed loop to 0.3 % of b on ur10_tilted_plate."""
    del scenario
    return _compiled


def compiled_station_systems(scenario) -> bool:
    """Whether the UR10 station of `scenario` runs its own compiled systems."""
    return _compiled and isinstance(scenario.station, Ur10)


@contextlib.contextmanager
def python_references():
    """Loops built inside the block run the Python (and symbolic) reference
    systems on every station."""
    global _compiled
    saved, _compiled = _compiled, False
    try:
        yield
    finally:
        _compiled = saved


def log_differences(a, b) -> list[str]:
    """Where two runs' logs ({name: array}, e.g. two log.npz files) differ:
    one line per signal missing from either or not the same array to the bit
    (shape, dtype and every byte: NaN payloads and signed zeros included);
    empty when they are identical."""
    lines = [f"{name}: only in the {side}" for side, names in
             (("first", sorted(set(a) - set(b))), ("second", sorted(set(b) - set(a))))
             for name in names]
    for name in sorted(set(a) & set(b)):
        x, y = np.asarray(a[name]), np.asarray(b[name])
        if x.shape != y.shape or x.dtype != y.dtype:
            lines.append(f"{name}: shape {x.shape} {x.dtype} against {y.shape} {y.dtype}")
        elif x.tobytes() != y.tobytes():
            flat = (x.reshape(-1).view(np.uint8).reshape(x.size, -1)
                    != y.reshape(-1).view(np.uint8).reshape(y.size, -1)).any(axis=1)
            first = int(np.argmax(flat))
            lines.append(f"{name}: {int(flat.sum())} of {x.size} entries differ, the first "
                         f"at flat index {first} ({x.reshape(-1)[first]!r} against "
                         f"{y.reshape(-1)[first]!r})")
    return lines


def log_agreement(a, b) -> tuple[int | None, dict[str, float]]:
    """How far two runs' logs (the same signals and shapes) agree where
    they differ: the first sample (row) at which any signal differs (None:
    identical), and per differing signal its largest difference relative
    to the second log's largest finite magnitude of that signal (inf where
    a NaN or an infinity is not matched)."""
    first, relative = None, {}
    for name in sorted(set(a) & set(b)):
        x, y = np.asarray(a[name], float), np.asarray(b[name], float)
        if x.shape != y.shape or x.tobytes() == y.tobytes():
            continue
        rows = x.reshape(len(x), -1) if x.ndim else x.reshape(1, -1)
        other = y.reshape(rows.shape)
        same = (rows == other) | (np.isnan(rows) & np.isnan(other))
        row = int(np.argmax(~same.all(axis=1)))
        first = row if first is None else min(first, row)
        finite = np.isfinite(other)
        if not np.array_equal(same | finite, np.ones_like(same)) or not np.array_equal(
                np.isfinite(rows), finite):
            relative[name] = float("inf")
            continue
        scale = np.max(np.abs(other[finite])) if finite.any() else 0.0
        error = np.max(np.abs(rows[finite] - other[finite])) if finite.any() else 0.0
        relative[name] = float(error / scale) if scale > 0 else float(error > 0) * float("inf")
    return first, relative

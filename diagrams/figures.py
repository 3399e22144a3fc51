"""A run's figures, in its task's frame (diagrams/tasks.py): the estimates,
the surface position, the tracking, and on a plane task the normal's error
and the slide's progress; drawn from the logs' frame signals and the
summary (diagrams/results.py)."""

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from diagrams.results import raster_legs
from systems.stiffness_field import StiffnessField
from systems.tiled_plate_field import TiledPlateField

# Figure sizes: inches per task-axis column and per row of panels.
FIGURE_COLUMN_WIDTH = 4.6
FIGURE_ROW_HEIGHT = 2.4


def _fit_title(fig, text: str) -> None:
    """The figure's title, wrapped onto as many lines as keep it inside the
    figure's width (measured on the renderer)."""
    import textwrap
    renderer = fig.canvas.get_renderer()
    title = fig.suptitle(text)
    width = len(text)
    while width > 12:
        extent = title.get_window_extent(renderer=renderer)
        if extent.width <= 0.96 * fig.bbox.width:
            return
        width = max(12, int(width * 0.96 * fig.bbox.width / extent.width) - 1)
        title.set_text(textwrap.fill(text, width))


def _finite(values, where=None):
    """The values with every non-finite one, and every one where `where` is
    false, as NaN (not drawn); and whether a value was non-finite."""
    values = np.asarray(values, float)
    bad = ~np.isfinite(values)
    shown = ~bad if where is None else ~bad & where
    return np.where(shown, values, np.nan), bool(bad.any())


# The most points a line of a figure draws: a panel is a few hundred pixels
# wide, so a long series is drawn as its envelope (envelope).
LINE_POINTS = 2000


def envelope(x, y, points: int | None = None):
    """(x, y) cut to about `points` samples (default LINE_POINTS) by
    keeping, of each run of consecutive samples, its smallest and its
    largest value in their order, and the first and last samples: a line
    through them covers every sample's value, peaks included (a run of NaN
    stays a gap). Series of at most `points` samples are returned as they
    are."""
    points = LINE_POINTS if points is None else points
    x, y = np.asarray(x), np.asarray(y, float)
    n = len(y)
    if n <= points:
        return x, y
    m = -(-2 * n // points)  # samples a run
    k = n // m
    runs = y[:k * m].reshape(k, m)
    missing = np.isnan(runs)
    lo = np.argmin(np.where(missing, np.inf, runs), axis=1)
    hi = np.argmax(np.where(missing, -np.inf, runs), axis=1)
    keep = np.unique(np.concatenate([[0, n - 1], np.arange(k) * m + lo,
                                     np.arange(k) * m + hi, np.arange(k * m, n)]))
    return x[keep], y[keep]


def figures(logs: dict, summary: dict, zoom_s: float = 0.06,
            world_down_axes: Sequence[str] = ()) -> dict[str, "matplotlib.figure.Figure"]:
    """{file name: matplotlib Figure} of write_figures, drawn but not saved."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    t = logs["time"]
    det = summary["detection_time_s"][0]
    names = summary["axes"]
    columns = range(len(names))
    n = len(names)
    has = logs["task_has_estimate"] > 0.5
    # p_fd = p_e + F_d / k means something once an estimate is accepted (has).
    if det is not None:
        t0 = max(float(t[0]), det - zoom_s / 6)
        zoom = (t >= t0) & (t <= t0 + zoom_s)
        window = (t0, min(t0 + zoom_s, float(t[-1])))
    else:
        zoom, window = None, None
    truth = summary["truth"]
    out, noted = {}, set()

    def down(ax_name):
        return ax_name in world_down_axes

    def position(ax_name, values):
        """mm, a world height on a world-down axis (pressing reads as down)."""
        return (-1e3 if down(ax_name) else 1e3) * np.asarray(values, float)

    def position_label(ax_name):
        if ax_name == "n":
            return "height along n [mm]"
        return (f"tip height, world {ax_name} [mm]" if down(ax_name)
                else f"{ax_name} [mm]")

    def force_label(ax_name):
        if ax_name == "n":
            return "F_n, into the surface [N]"
        return f"F_{ax_name}, pushing down [N]" if down(ax_name) else f"F_{ax_name} [N]"

    def plot(ax, x, y, *args, where=None, **kw):
        """y where `where` holds; a note on the axes when a sample is not finite."""
        y, clipped = _finite(y, where)
        ax.plot(*envelope(x, y), *args, **kw)
        if clipped and ax not in noted:
            ax.text(0.01, 0.02, "non-finite samples (NaN readings, divergence) not drawn",
                    transform=ax.transAxes, fontsize=7, color="r")
            noted.add(ax)

    def mark_window(ax):
        if window is not None:
            ax.axvspan(*window, color="0.85", lw=0, label="zoomed below")

    def no_contact(ax):
        ax.text(0.5, 0.5, "no contact: nothing to zoom on", transform=ax.transAxes,
                ha="center", va="center", fontsize=9)
        ax.set_axis_off()

    def legend(fig):
        """One legend for the figure, below its panels (the panels stay clear);
        at most 5 time ticks a panel (their labels do not run together)."""
        entries = {}
        for ax in fig.axes:
            ax.xaxis.set_major_locator(MaxNLocator(5))
            for handle, label in zip(*ax.get_legend_handles_labels()):
                entries.setdefault(label, handle)
        if entries:
            ncols = min(len(entries), 2 if n == 1 else 8)
            fig.legend(entries.values(), entries.keys(), loc="lower center", ncols=ncols,
                       fontsize=8, frameon=False)
            # Below the panels: the last row's axis label, then the legend's rows.
            rows = -(-len(entries) // ncols)
            fig.subplots_adjust(bottom=(0.62 + 0.19 * rows) / fig.get_figheight())

    def mark_stop(ax, zoomed=False):
        """The protective stop's time (in a zoomed panel, if within its window)."""
        stop = summary.get("protective_stop")
        if stop and not (zoomed and not window[0] <= stop["time_s"] <= window[1]):
            ax.axvline(stop["time_s"], color="m", ls="-.", lw=0.8,
                       label=f"protective stop ({stop['limit']})")

    def new(rows, title):
        # Fixed margins (inches) rather than a layout engine, whose text
        # measurements would double the cost of drawing: room for the
        # wrapped title above, each panel's title, tick and axis labels
        # between the panels, and the legend below.
        width = FIGURE_COLUMN_WIDTH * n + 0.6
        top, bottom, left, right, gap_h, gap_w = 0.65, 0.8, 0.85, 0.2, 0.7, 0.85
        height = FIGURE_ROW_HEIGHT * rows + 0.9 + (0.5 if n == 1 else 0.25)
        panel_h = (height - top - bottom - (rows - 1) * gap_h) / rows
        panel_w = (width - left - right - (n - 1) * gap_w) / n
        fig, axes = plt.subplots(rows, n, figsize=(width, height), squeeze=False)
        fig.subplots_adjust(left=left / width, right=1 - right / width, top=1 - top / height,
                            bottom=bottom / height, hspace=gap_h / panel_h,
                            wspace=gap_w / panel_w)
        _fit_title(fig, f"{summary['scenario']}: {title}")
        return fig, axes

    fig, axes = new(4, f"stiffness and damping estimates ({summary['estimator']}, "
                       f"{summary['estimator_mode']}): the whole run, and zoomed on the "
                       "first contact")
    for j, (ax_name, i) in enumerate(zip(names, columns)):
        for pair, (key, sym, unit) in enumerate((("stiffness", "k", "N/m"),
                                                 ("damping", "b", "N s/m"))):
            for row, part in ((2 * pair, None), (2 * pair + 1, zoom)):
                ax = axes[row, j]
                if row % 2 and part is None:
                    no_contact(ax)
                    continue
                sel = slice(None) if part is None else part
                if part is None:
                    mark_window(ax)
                plot(ax, t[sel], logs[f"task_{key}"][sel, i], label="estimated")
                ax.axhline(truth[sym][j], color="k", ls="--", lw=0.8, label="true")
                if det is not None:
                    ax.axvline(det, color="r", ls=":", lw=0.8, label="detection")
                mark_stop(ax, part is not None)
                ax.set_title(f"{sym}_{ax_name}: " + ("whole run" if part is None
                                                     else "first contact"), fontsize=9)
                ax.set_ylabel(f"{sym}_{ax_name} [{unit}]")
                ax.set_xlabel("t [s]")
    legend(fig)
    out["estimates.png"] = fig

    fig, axes = new(2, "surface position p_e and virtual desired position p_fd: the whole "
                       "run, and zoomed on the first contact")
    for j, (ax_name, i) in enumerate(zip(names, columns)):
        p = logs["task_position"][:, i]
        pe, pfd = logs["task_surface_position"][:, i], logs["task_virtual_desired_position"][:, i]
        pe_true = logs["task_true_surface_position"][:, i]
        for row, part in ((0, None), (1, zoom)):
            ax = axes[row, j]
            if row and part is None:
                no_contact(ax)
                continue
            sel = slice(None) if part is None else part
            if part is None:
                mark_window(ax)
            plot(ax, t[sel], position(ax_name, p[sel]), color="0.6", label="p, the tool")
            plot(ax, t[sel], position(ax_name, pe[sel]), where=has[sel, i],
                 label="p_e estimated")
            plot(ax, t[sel], position(ax_name, pfd[sel]), where=has[sel, i],
                 label="p_fd (once k is fitted)")
            plot(ax, t[sel], position(ax_name, pe_true[sel]), color="k", ls="--", lw=0.8,
                 label="true p_e")
            plot(ax, t[sel], position(ax_name, pe_true[sel] + truth["p_fd"][j]
                                      - truth["p_e"][j]), color="k", ls=":", lw=0.8,
                 label="true p_fd")
            if det is not None:
                ax.plot([det], [position(ax_name, summary["detection_position"][j])], "rx",
                        label="detection")
            mark_stop(ax, part is not None)
            ax.set_title(f"{ax_name}: " + ("whole run" if part is None
                                           else "first contact"), fontsize=9)
            ax.set_xlabel("t [s]")
            ax.set_ylabel(position_label(ax_name))
    legend(fig)
    out["surface_position.png"] = fig

    fig, axes = new(2, "position and force tracking")
    for j, (ax_name, i) in enumerate(zip(names, columns)):
        ax = axes[0, j]
        plot(ax, t, position(ax_name, logs["task_position"][:, i]), label="p, the tool")
        plot(ax, t, position(ax_name, logs["task_virtual_desired_position"][:, i]), "--",
             where=has[:, i], label="p_fd (once k is fitted)")
        plot(ax, t, position(ax_name, logs["task_true_surface_position"][:, i]), color="k",
             ls=":", lw=0.8, label="surface")
        ax.set_ylabel(position_label(ax_name))
        ax.set_xlabel("t [s]")
        mark_stop(ax)
        ax = axes[1, j]
        plot(ax, t, logs["task_force"][:, i], color="C2",
             label="F true" + (", along the true n" if ax_name == "n" else ""))
        plot(ax, t, logs["task_force_measured"][:, i], ":", color="0.25",
             label="F measured" + (", along the estimated n" if ax_name == "n"
                                   else ""))
        ax.axhline(summary["force_desired"][j], color="k", ls="--", lw=0.8, label="F_d")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(force_label(ax_name))
        mark_stop(ax)
    legend(fig)
    out["tracking.png"] = fig
    if "normal_error_deg" not in logs:
        return out

    fig, axes = new(2, "the estimated normal's error and the slide's progress")
    ax = axes[0, 0]
    plot(ax, t, logs["normal_error_deg"][:, 0], label="the estimated normal's error")
    std = np.degrees(logs["surface_normal_std"][:, 0])
    plot(ax, t, std, ":", color="0.4", where=logs["has_surface_normal"][:, 0] > 0.5,
         label="its standard error")
    ax.set_yscale("symlog", linthresh=1e-3)
    ax.set_ylabel("angle to the true normal [deg]")
    ax.set_xlabel("t [s]")
    ax = axes[1, 0]
    plot(ax, t, 1e3 * logs["slide_progress"][:, 0], color="C1",
         label="slid in the tangent plane")
    slide = (summary.get("tilted_plane") or {}).get("slide_time_s")
    if slide:
        ax.axvspan(*slide, color="0.9", lw=0, label="the slide")
    ax.set_ylabel("slide progress [mm]")
    ax.set_xlabel("t [s]")
    for ax in axes[:, 0]:
        if det is not None:
            ax.axvline(det, color="r", ls=":", lw=0.8, label="detection")
        mark_stop(ax)
    legend(fig)
    out["normal.png"] = fig
    if "stiffness_map" in summary and "estimate_position_2d" in logs and np.any(
            logs["path_progress"][:, 0] > 0.0):  # a raster that began
        out["stiffness_map.png"] = stiffness_map_figure(logs, summary)
    return out


def write_figures(logs: dict, summary: dict, out_dir: str | Path, zoom_s: float = 0.06,
                  world_down_axes: Sequence[str] = ()) -> list[Path]:
    """PNG figures showing what the paper's Figs. 3-5 and 6-8 (simulations)
    or 10-11 and 13-14 (experiments) show, on the summary's axes: the
    estimates and the surface position over the whole run and zoomed on
    [detection - zoom_s / 6, detection + zoom_s], the tracking over the whole
    run. p_fd is drawn once k is fitted. The axes named in world_down_axes
    point down in the world (the UR10's task z): their positions are plotted
    as world heights, so that pressing reads as down. Returns their paths."""
    import matplotlib.pyplot as plt
    paths = []
    for name, fig in figures(logs, summary, zoom_s, world_down_axes).items():
        paths.append(Path(out_dir) / name)
        fig.savefig(paths[-1], dpi=110)
        plt.close(fig)
    return paths


def stiffness_map_figure(logs: dict, summary: dict):
    """The stiffness map of a raster (summary["stiffness_map"],
    diagrams.results.stiffness_map_measures): the estimated map (each line
    sample's k at the estimate's position, each line drawn one line_spacing
    wide) beside the true one (the field, systems/stiffness_field.py), in
    the plane's coordinates, on one colour scale; the patch's true outline
    on both, the probe's path, and on the estimate the crossings of the
    level halfway between its two levels and the located patch's centre
    against the true one."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Rectangle

    section = summary["stiffness_map"]
    truth = {key: tuple(v) if isinstance(v, list) else v
             for key, v in section["truth"].items()}
    tiled = truth.pop("kind", None) == "tiled_plate"
    field = TiledPlateField(**truth) if tiled else StiffnessField(**truth)
    spacing = section["line_spacing_m"] or 0.01
    probe = 1e3 * logs["surface_position_2d"]
    where = 1e3 * logs["estimate_position_2d"]
    leg, _ = raster_legs(section["path"], logs["path_progress"][:, 0])
    on_line = (leg >= 0) & (leg % 2 == 0) & (logs["task_has_estimate"][:, 0] > 0.5)
    k = logs["task_stiffness"][:, 0]
    scanned = probe[logs["path_progress"][:, 0] > 0]
    lo = scanned.min(axis=0) - 1e3 * spacing / 2 - 2.0
    hi = scanned.max(axis=0) + 1e3 * spacing / 2 + 2.0
    # (The tiles' law integrates over the face at each point: a coarser grid.)
    columns, rows = (160, 120) if tiled else (400, 300)
    x, y = np.meshgrid(np.linspace(lo[0], hi[0], columns), np.linspace(lo[1], hi[1], rows))
    true_map = field.at(np.array([x, y]) * 1e-3)[0] * np.ones_like(x)
    estimated = np.full_like(x, np.nan)
    if on_line.any():
        # Each grid point takes the nearest line sample's k, within half a
        # spacing across its line and not beyond the line's ends.
        directions = {line["line"]: np.asarray(line["direction"])
                      for line in section.get("lines", [])}
        u = np.array([directions.get(j // 2, (1.0, 0.0)) for j in leg[on_line]])
        grid = np.column_stack([x.ravel(), y.ravel()])
        distance, nearest = cKDTree(where[on_line]).query(grid)
        along = np.abs(np.sum((grid - where[on_line][nearest]) * u[nearest], axis=1))
        shown = (distance <= 1e3 * spacing / 2) & (along <= 0.1 * 1e3 * spacing)
        estimated.ravel()[shown] = k[on_line][nearest[shown]]
    values = np.concatenate([true_map.ravel(), k[on_line]])
    vmin, vmax = float(np.nanmin(values)), float(np.nanmax(values))
    fig, axes = plt.subplots(1, 2, figsize=(2 * FIGURE_COLUMN_WIDTH + 1.0,
                                            FIGURE_COLUMN_WIDTH * (hi[1] - lo[1])
                                            / (hi[0] - lo[0]) + 1.4),
                             sharex=True, sharey=True, constrained_layout=True)
    for ax, image, title in ((axes[0], estimated, "estimated k (at the estimate's position)"),
                             (axes[1], true_map, "true k")):
        mesh = ax.pcolormesh(x, y, image, vmin=vmin, vmax=vmax, cmap="viridis",
                             shading="auto")
        ax.plot(*probe[logs["path_progress"][:, 0] > 0][::10].T, color="0.8", lw=0.6,
                label="the probe's path")
        if field.has_patch:
            (w, h), (cx, cy) = field.patch_size, field.patch_centre
            ax.add_patch(Rectangle((1e3 * (cx - w / 2), 1e3 * (cy - h / 2)), 1e3 * w, 1e3 * h,
                                   fill=False, ec="r", ls="--", lw=1.0,
                                   label="the patch's true outline"))
        if field.has_bump:
            ax.add_patch(Circle(tuple(1e3 * np.asarray(field.bump_centre)),
                                1e3 * field.bump_width, fill=False, ec="orange", ls=":",
                                lw=1.0, label="the bump, one width"))
        ax.set_title(title, fontsize=9)
        ax.set_aspect("equal")
        ax.set_xlabel("plane x [mm]")
    axes[0].set_ylabel("plane y [mm]")
    ax = axes[0]
    for line in section.get("lines", []):
        start, u = 1e3 * np.asarray(line["start_m"]), np.asarray(line["direction"])
        points = np.array([start + 1e3 * a * u for a in line.get("crossings_m", [])])
        points = points.reshape(-1, 2)
        ax.plot(points[:, 0], points[:, 1], "x", color="r", ms=6, mew=1.5)
    if "centre_m" in section:
        ax.plot(*(1e3 * np.asarray(section["centre_m"])), "+", color="r", ms=10, mew=1.5,
                label="the located patch's centre (x: its crossings)")
        ax.plot(*(1e3 * np.asarray(section["true_centre_m"])), "o", mfc="none", color="r",
                ms=8, label="the true centre")
    fig.colorbar(mesh, ax=axes, shrink=0.9, label="k [N/m]")
    handles = {}
    for a in axes:
        for handle, label in zip(*a.get_legend_handles_labels()):
            handles.setdefault(label, handle)
    fig.legend(handles.values(), handles.keys(), loc="lower center", ncol=3, fontsize=7,
               bbox_to_anchor=(0.5, -0.02))
    parts = [f"stiffness map, {summary['scenario']}"]
    if section.get("patch_centre_error_m") is not None:
        parts.append(f"centre {1e3 * section['patch_centre_error_m']:.2g} mm off")
    if section.get("patch_boundary_error_max_m") is not None:
        parts.append(f"boundary within {1e3 * section['patch_boundary_error_max_m']:.2g} mm "
                     "along the lines")
    fig.suptitle(", ".join(parts), fontsize=10)
    return fig

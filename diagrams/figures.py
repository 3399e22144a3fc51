"""A run's figures, in its task's frame (diagrams/tasks.py): the estimates,
the surface position, the tracking, and on a plane task the normal's error
and the slide's progress; drawn from the logs' frame signals and the
summary (diagrams/results.py)."""

from collections.abc import Sequence
from pathlib import Path

import numpy as np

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

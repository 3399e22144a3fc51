"""The replay page's summary panel (diagrams.meshcat_drawing.replay_html)
and the camera on the whole station, rendered in headless Chromium."""

import copy
from html.parser import HTMLParser

import numpy as np
import pytest

from campaigns.studies.replay_image import chromium
from campaigns.studies.replay_image import screenshot as render
from diagrams.meshcat_drawing import (SCAN_PIECE_TIME, SCAN_POINT_EVERY, draw_scan_map,
                                      frame_tool_and_surface, replay_html, replay_overlay,
                                      scan_colours, short_reason, start_meshcat, with_overlay)
from diagrams.results import map_colour_range, map_samples
from diagrams.scenario import load_scenario
from diagrams.ur10_station import Ur10Station

REASON = ("over the last 1 s the measured force along the estimated normal averaged "
          "within 2 % of F_d (worst n: 0.00381 N, 0.00761 %) and stayed within the band "
          "plus the sensor's noise, no contact loss; the true force averaged 0.113 N "
          "(0.226 %) off F_d along n")
SUMMARY = {
    "scenario": "ur10_tilted_plate", "verdict": "settled", "verdict_reason": REASON,
    "axes": ["n"],
    "estimate": {"k": [9353.06], "b": [21.157], "p_e": [-0.2276787],
                 "has_estimate": [True]},
    "truth": {"k": [9424.78], "b": [18.8496], "p_e": [-0.2276213]},
    "tilted_plane": {"normal_error_deg": 0.0981954, "normal_std_deg": 0.0950718,
                     "contact": True},
}


class _Tags(HTMLParser):
    """The tags and the text (outside styles) of an HTML fragment."""

    def __init__(self):
        super().__init__()
        self.tags, self.text = [], []

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)

    def handle_data(self, data):
        if self.lasttag != "style":
            self.text.append(data)


def parse(fragment):
    tags = _Tags()
    tags.feed(fragment)
    return tags.tags, " ".join(" ".join(tags.text).split())


class FakeMeshcat:
    """Meshcat's StaticHtml, a page of its own."""

    def StaticHtml(self):
        return "<html><body><div id=\"meshcat-pane\"></div></body></html>"


def test_overlay_carries_the_scenario_verdict_and_estimates():
    tags, text = parse(replay_overlay(SUMMARY))
    assert "ur10_tilted_plate settled" in text
    assert short_reason(REASON) in text and "(worst n" not in text
    assert "k 9353 9425 N/m" in text
    assert "b 21.16 18.85 N s/m" in text
    assert "-227.68 -227.62 mm" in text
    assert "normal 0.0982° from the truth (standard error 0.0951°)" in text
    assert "style" in tags and "script" not in tags


def test_overlay_per_axis_and_without_an_estimate():
    summary = copy.deepcopy(SUMMARY)
    del summary["tilted_plane"]
    summary.update(axes=["x", "z"], verdict="no_contact", verdict_reason="no force")
    summary["estimate"].update(k=[1.0, float("nan")], b=[2.0, 3.0], p_e=[0.1, 0.2],
                               has_estimate=[True, False])
    summary["truth"].update(k=[5.0, 6.0], b=[7.0, 8.0], p_e=[None, 0.3])
    _, text = parse(replay_overlay(summary))
    assert "k (x) 1 5 N/m" in text and "p e (x) 100.00 – mm" in text
    assert "k (z) – 6 N/m" in text and "b (z) – 8 N s/m" in text
    assert "no estimate along z" in text and "normal" not in text


def test_overlay_escapes_every_text():
    summary = copy.deepcopy(SUMMARY)
    summary.update(scenario="<script>alert(1)</script>", verdict="<b>settled</b>",
                   verdict_reason="a \"quoted\" <i>reason</i> & more", axes=["<n>"])
    overlay = replay_overlay(summary)
    tags, text = parse(overlay)
    assert "script" not in tags and "b" not in tags and "i" not in tags
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in overlay
    assert "<script>alert(1)</script>" in text and "<b>settled</b>" in text
    assert "along <n>" in text
    assert "title=\"a &quot;quoted&quot; &lt;i&gt;reason&lt;/i&gt; &amp; more\"" in overlay


def test_overlay_needs_no_network():
    overlay = replay_overlay(SUMMARY)
    for remote in ("http", "//", "src=", "url(", "@import", "@font-face"):
        assert remote not in overlay


def test_replay_html_puts_the_panel_in_the_page():
    page = replay_html(FakeMeshcat(), SUMMARY)
    assert page.startswith("<html><body><div id=\"meshcat-pane\"></div>")
    assert page.index("id=\"replay-summary\"") < page.index("</body>")
    assert page.endswith("</body></html>")
    with pytest.raises(ValueError, match="no </body>"):
        with_overlay("<html></html>", replay_overlay(SUMMARY))


def test_short_reason():
    assert short_reason("lost (2 times along z); more") == "lost (2 times along z)"
    assert short_reason(REASON) == (
        "over the last 1 s the measured force along the estimated normal averaged within "
        "2 % of F_d and stayed within the band plus the sensor's noise, no contact loss")
    cut = short_reason("word " * 100, limit=40)
    assert len(cut) <= 40 and cut.endswith("word\u2026")


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    """The tilted plate's station at its start in Meshcat, framed, as
    pages: shown, hidden, hidden with the panel."""
    out = tmp_path_factory.mktemp("replay_overlay")
    meshcat = start_meshcat()
    station = Ur10Station(load_scenario("ur10_tilted_plate"), meshcat)
    station.ForcedPublish(station.CreateDefaultContext())
    frame_tool_and_surface(meshcat, station)
    paths = {"shown": out / "shown.html", "hidden": out / "hidden.html",
             "panel": out / "panel.html"}
    paths["shown"].write_text(meshcat.StaticHtml())
    meshcat.SetProperty("/drake", "visible", False)
    paths["hidden"].write_text(meshcat.StaticHtml())
    paths["panel"].write_text(replay_html(meshcat, SUMMARY))
    return paths


def picture(html, size=(640, 480)):
    from matplotlib.image import imread
    return imread(render(html, html.with_suffix(".png"), size=size, budget_ms=2000))[..., :3]


@pytest.mark.skipif(chromium() is None, reason="needs Debian's chromium-headless-shell")
def test_rendered_frame_shows_the_whole_station_and_the_panel_beside_it(pages):
    shown, hidden, panel = (picture(pages[key]) for key in ("shown", "hidden", "panel"))
    station = np.abs(shown - hidden).max(axis=2) > 0.1
    covered = np.abs(panel - hidden).max(axis=2) > 0.1
    assert station.mean() > 0.15, f"the station covers only {station.mean():.1%}"
    # The whole station in view: none of it on the window's edges.
    edges = np.concatenate([station[:3].ravel(), station[-3:].ravel(),
                            station[:, :3].ravel(), station[:, -3:].ravel()])
    assert not edges.any(), f"{edges.sum()} station pixels on the edges"
    # The panel shows at the bottom left, beside the station.
    rows, cols = np.nonzero(covered)
    assert covered.mean() > 0.05 and rows.min() > 240 and cols.max() < 320
    assert (station & covered).sum() < 0.01 * station.sum()


def test_a_raster_overlay_carries_its_colour_scale():
    summary = copy.deepcopy(SUMMARY)
    summary["stiffness_map"] = {"colour_range_n_m": [1.0e4, 3.0e4]}
    overlay = replay_overlay(summary)
    _, text = parse(overlay)
    assert "path coloured by the estimated k: 1e+04 3e+04 N/m" in text
    # The scale runs over the colour map's ends, low to high.
    low, high = scan_colours([1.0e4, 3.0e4], [1.0e4, 3.0e4]).T
    assert "#{:02x}{:02x}{:02x}".format(*low) in overlay
    assert "#{:02x}{:02x}{:02x}".format(*high) in overlay
    assert "colour" not in " ".join(parse(replay_overlay(SUMMARY))[1])


def test_a_map_of_one_value_has_finite_colours():
    assert map_colour_range([0.0, 0.0]) == [0.0, 0.0]
    colours = scan_colours([0.0, 0.0], [0.0, 0.0])
    assert colours.shape == (3, 2) and (colours == colours[:, :1]).all()


def test_scan_colours_span_the_range_and_clip():
    colours = scan_colours([0.0, 1.0e4, 2.0e4, 3.0e4, 9.0e4], [1.0e4, 3.0e4])
    assert colours.shape == (3, 5) and colours.dtype == np.uint8
    assert (colours[:, 0] == colours[:, 1]).all() and (colours[:, 3] == colours[:, 4]).all()
    assert not (colours[:, 1] == colours[:, 2]).all()
    assert not (colours[:, 2] == colours[:, 3]).all()


class _SpyAnimation:
    """A recording that keeps what is set on it: (time, path, property,
    value)."""

    def __init__(self):
        self.properties = []

    def frame(self, time):
        return time

    def SetProperty(self, frame, path, name, value):
        self.properties.append((frame, path, name, value))


class _SpyMeshcat:
    """A Meshcat that keeps its objects (path -> (xyzs, rgbs, point_size))."""

    def __init__(self):
        self.objects, self.animation = {}, _SpyAnimation()

    def SetObject(self, path, cloud, point_size):
        self.objects[path] = (cloud.xyzs().copy(), cloud.rgbs().copy(), point_size)

    def get_mutable_recording(self):
        return self.animation


def _raster_log():
    """A two-line raster's log at 1 ms: 1 cm, a 5 mm step, 1 cm at 10 mm/s;
    k 1e4 N/m on the first line, 3e4 after; the estimate from 0.1 s."""
    path = [[0.0, 0.0], [0.01, 0.0], [0.01, 0.005], [0.0, 0.005]]
    n = 2500
    time = np.arange(n) * 1e-3
    progress = np.minimum(time * 0.01, 0.025 - 1e-9)
    k = np.where(progress < 0.005, 1.0e4, 3.0e4)
    state = np.zeros((n, 6))
    state[:, 0], state[:, 1], state[:, 2] = progress, 0.002, 0.1
    return path, {"time": time, "path_progress": progress[:, None],
                  "task_stiffness": k[:, None],
                  "task_has_estimate": (time > 0.1).astype(float)[:, None], "state": state}


def test_the_scanned_path_is_drawn_piece_by_piece_coloured_by_k():
    """The map's samples (on the lines, with an estimate; not the turn
    between them, not before the estimate), every SCAN_POINT_EVERY-th, at
    the tool's world positions, coloured by k over the map's colour range,
    in pieces of SCAN_PIECE_TIME, each hidden at the start and shown from
    its last sample's time."""
    path, logs = _raster_log()
    R_SW = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    meshcat = _SpyMeshcat()
    k_range = draw_scan_map(meshcat, logs, path, R_SW)
    samples = map_samples(path, logs)
    time, k = logs["time"], logs["task_stiffness"][:, 0]
    assert not samples[(time > 1.0) & (time < 1.5)].any() and not samples[time <= 0.1].any()
    assert k_range == map_colour_range(k[samples])
    drawn = np.flatnonzero(samples)[::SCAN_POINT_EVERY]
    pieces = np.floor((time[drawn] - time[drawn[0]]) / SCAN_PIECE_TIME).astype(int)
    assert len(meshcat.objects) == len(np.unique(pieces)) >= 4
    xyzs = np.hstack([meshcat.objects[name][0] for name in sorted(meshcat.objects)])
    rgbs = np.hstack([meshcat.objects[name][1] for name in sorted(meshcat.objects)])
    np.testing.assert_allclose(xyzs, R_SW.T @ logs["state"][drawn, :3].T, atol=1e-7)
    assert (rgbs == scan_colours(k[drawn], k_range)).all()
    for piece, name in zip(np.unique(pieces), sorted(meshcat.objects)):
        shown = [(t, v) for t, path_, prop, v in meshcat.animation.properties
                 if path_ == name and prop == "visible"]
        assert shown == [(0.0, False), (float(time[drawn[pieces == piece][-1]]), True)]
    logs["path_progress"] = np.zeros_like(logs["path_progress"])
    assert draw_scan_map(_SpyMeshcat(), logs, path, R_SW) is None


def test_the_map_draws_in_a_real_meshcat_recording():
    path, logs = _raster_log()
    meshcat = start_meshcat()
    meshcat.StartRecording()
    meshcat.StopRecording()
    draw_scan_map(meshcat, logs, path, np.eye(3))
    meshcat.PublishRecording()
    assert meshcat.HasPath("/drake/stiffness_map/piece_0000")

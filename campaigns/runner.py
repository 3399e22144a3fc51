"""The machinery every campaign shares: trials run in local processes or on
a Dask cluster, each trial's record written atomically as it finishes, an
interrupted campaign resumed, a manifest that keeps two campaigns from
mixing in one directory, the summary, the terminal report and the results
page.

A Monte Carlo campaign (`Campaign`) is what differs between campaigns: its
base scenario and base text (a YAML file beside its module), its draws, the
scenario overrides of a trial's draws, its evaluation and tolerances, and
what its summary adds. Each campaign module (campaigns/point_mass.py,
campaigns/ur10_faults.py) defines one as `CAMPAIGN`; `get_campaign` finds it
by name.

Every trial draws its parameters from its own seed (`trial_seed`: numpy's
SeedSequence([S, i]) for trial i of a campaign seeded with S) and runs the
whole diagram through `diagrams.run.simulate`; its scenario is the base
scenario overridden by the base text, overridden by the trial's draws, built
with `load_scenario` so it is validated like any user's.

The campaign (`run_campaign`) writes DIR/trials/NNNNN.json as each trial
finishes (atomically: a temporary file, then os.replace), skips trials whose
file exists (so rerunning an interrupted command resumes it), and writes
DIR/summary.json at the end (and, with complete = false, when interrupted).
DIR/sweep.json (the manifest) records the campaign, seed, base and ranges.
Trials run in local processes (concurrent.futures.ProcessPoolExecutor,
spawned) or, given a scheduler address, on a Dask distributed cluster
(imported only then; its workers need this project importable). `run_jobs`
is that execution alone, for other campaigns (campaigns/comparison.py).
"""

from __future__ import annotations

import collections
import dataclasses as dc
import importlib
import json
import math
import os
import re
import sys
import time
import traceback
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping, TextIO

import numpy as np
from pydrake.common.yaml import yaml_dump

from campaigns.provenance import code_version, describe_commit  # noqa: F401 (public here)
from diagrams.results import summarize as summarize_run
from diagrams.run import SimulationError, catch_interrupts, simulate
from diagrams.scenario import Scenario, ScenarioError, load_scenario
from diagrams.schema import SchemaError, parse

SWEEP_VERSION = 1
CAMPAIGN_NAMES = ("point_mass", "ur10_faults")  # modules of this package
DEFAULT_CAMPAIGN = "point_mass"
ERROR_KEYS = ("k_relative", "b_relative", "b_abs", "p_e_m", "force_relative")
ROOT = Path(__file__).resolve().parents[1]


# -- campaigns ------------------------------------------------------------------

@dc.dataclass(frozen=True)
class Campaign:
    """What differs between campaigns; the machinery here is shared.

    draw(seed) -> params; overrides(params, base_scenario, seed) -> nested
    dict over the base; evaluate(summary, logs, scenario, params) ->
    (errors, limits, nan_signals, reasons) (see `judge`);
    summary_extras(records) -> dict added to summary.json before the ranges;
    settings: constants of the campaign added after the base text."""
    name: str
    base: str
    base_text: str
    ranges: dict
    tolerances: dict
    tolerances_note: str
    draw: Callable[[int], dict]
    overrides: Callable[[dict, Any, int], dict]
    evaluate: Callable[[dict, dict, Any, dict], tuple]
    summary_extras: Callable[[list], dict]
    description: str
    settings: dict = dc.field(default_factory=dict)


class SweepError(ValueError):
    """A campaign that cannot start as asked (one line, names the option)."""


def get_campaign(campaign: str | Campaign) -> Campaign:
    """The Campaign named `campaign` (or `campaign` itself)."""
    if isinstance(campaign, Campaign):
        return campaign
    if campaign not in CAMPAIGN_NAMES:
        raise SweepError(f"--campaign: must be one of {', '.join(CAMPAIGN_NAMES)} "
                         f"(got {campaign!r})")
    return importlib.import_module(f"campaigns.{campaign}").CAMPAIGN


def campaigns() -> list[Campaign]:
    """Every campaign, the default first."""
    return [get_campaign(name) for name in CAMPAIGN_NAMES]


def read_base_text(module_file: str) -> str:
    """The base text of the campaign defined in `module_file`: the YAML file
    beside it with the module's name."""
    return Path(module_file).with_suffix(".yaml").read_text()


def resolve_base(campaign: str | Campaign, base: str | None = None,
                 base_text: str | None = None) -> tuple[str, str]:
    """(base, base_text) of a campaign: None means the campaign's own."""
    c = get_campaign(campaign)
    return (c.base if base is None else base,
            c.base_text if base_text is None else base_text)


def with_duration(base_text: str, duration: float) -> str:
    """The base text with its simulated time replaced by `duration` s."""
    line = f"simulation_duration: {float(duration)!r}"
    text, n = re.subn(r"(?m)^simulation_duration:.*$", line, base_text)
    return text if n else base_text.rstrip("\n") + "\n" + line + "\n"


# -- a trial's scenario -----------------------------------------------------------

def trial_seed(seed: int, index: int) -> int:
    """The seed of trial `index` of a campaign seeded with `seed`: a 32-bit
    integer (it is also the sensor's seed) from numpy's SeedSequence."""
    return int(np.random.SeedSequence([int(seed), int(index)]).generate_state(1)[0])


def _base_scenario(base, base_text):
    return load_scenario(base, base_text)


def _merge(base, over):
    out = dict(base)
    for key, value in over.items():
        out[key] = _merge(out[key], value) if isinstance(value, dict) and isinstance(
            out.get(key), dict) else value
    return out


def trial_scenario_text(seed: int, base: str | None = None, base_text: str | None = None,
                        campaign: str | Campaign = DEFAULT_CAMPAIGN) -> str:
    """The YAML overriding `base` for the trial with this seed: the base text
    with the trial's draws merged in (None: the campaign's base)."""
    c = get_campaign(campaign)
    base, base_text = resolve_base(c, base, base_text)
    base_scenario = _base_scenario(base, base_text)
    over = c.overrides(c.draw(seed), base_scenario, seed)
    merged = _merge(parse(base_text) if base_text else {}, over)
    return yaml_dump(merged)


def trial_scenario(seed: int, base: str | None = None, base_text: str | None = None,
                   campaign: str | Campaign = DEFAULT_CAMPAIGN) -> Scenario:
    """The validated Scenario of the trial with this seed."""
    base, base_text = resolve_base(campaign, base, base_text)
    return load_scenario(base, trial_scenario_text(seed, base, base_text, campaign))


# -- judging a run ------------------------------------------------------------------

def _finite(x):
    return None if x is None or not math.isfinite(x) else float(x)


def final_errors(summary: Mapping) -> dict[str, np.ndarray]:
    """Per-axis errors of a run's final values (numpy arrays; NaN where the
    estimate is not finite): k, b and the force relative to the truth (b to
    max(b, 1e-12), so b_abs in N s/m is the useful one near b = 0), p_e in m."""
    est, truth = summary["estimate"], summary["truth"]
    k, kt = np.asarray(est["k"], float), np.asarray(truth["k"], float)
    b, bt = np.asarray(est["b"], float), np.asarray(truth["b"], float)
    pe, pet = np.asarray(est["p_e"], float), np.asarray(truth["p_e"], float)
    f = np.asarray(summary["force_final"], float)
    fd = np.asarray(summary["force_desired"], float)
    with np.errstate(all="ignore"):
        return {
            "k_relative": np.abs(k - kt) / kt,
            "b_relative": np.abs(b - bt) / np.maximum(bt, 1e-12),
            "b_abs": np.abs(b - bt),
            "p_e_m": np.abs(pe - pet),
            "force_relative": np.abs(f - fd) / np.abs(fd),
        }


def non_finite_signals(logs: Mapping[str, np.ndarray], allowed: Iterable[str] = ()
                       ) -> list[str]:
    """The logged signals (except `allowed`) holding a NaN or infinity. The
    estimate's standard errors (*_std) are NaN where the estimator has none:
    never counted."""
    allowed = tuple(allowed)
    return sorted(key for key, value in logs.items()
                  if key not in allowed and not key.endswith("_std")
                  and not np.all(np.isfinite(value)))


def judge(errors: Mapping[str, np.ndarray], limits: Mapping[str, np.ndarray],
          nan_signals: list[str], axes: str = "xyz") -> tuple[dict, dict, list, list]:
    """(errors, limits, nan_signals, reasons) as JSON-able lists: a reason
    for every error above its limit (NaN fails) and for non-finite logs."""
    reasons = []
    for name, limit in limits.items():
        bad = ~(errors[name] <= limit)  # NaN fails
        for i in np.flatnonzero(bad):
            reasons.append(f"{name}[{axes[i]}] {errors[name][i]:.4g} > {limit[i]:.4g}")
    if nan_signals:
        reasons.insert(0, "non-finite values in " + ", ".join(nan_signals))
    return ({key: [_finite(v) for v in value] for key, value in errors.items()},
            {key: value.tolist() for key, value in limits.items()}, nan_signals, reasons)


# -- one trial, run ---------------------------------------------------------------

def run_trial(seed: int, base: str | None = None, base_text: str | None = None,
              index: int | None = None, campaign: str | Campaign = DEFAULT_CAMPAIGN) -> dict:
    """Simulate the trial with this seed; returns its result record (a
    JSON-able dict). Never raises: an exception (a bad campaign name too)
    is a crash record with its one-line error."""
    started = time.perf_counter()
    record = {"index": index, "seed": int(seed), "base": base,
              "params": None, "status": "crash"}
    if campaign != DEFAULT_CAMPAIGN:
        record["campaign"] = campaign if isinstance(campaign, str) else campaign.name
    try:
        c = get_campaign(campaign)
        base, base_text = resolve_base(c, base, base_text)
        record["base"] = base
        record["params"] = c.draw(seed)
        scenario = trial_scenario(seed, base, base_text, c)
        try:
            with catch_interrupts() as interrupts:
                station, logs, wall = simulate(scenario, progress=None, interrupts=interrupts)
        except SimulationError as e:  # the run's verdict, kept with the crash
            record["verdict"] = e.verdict
            if e.signum is None:
                raise
            # Ended by a signal: recorded as such, and run again on resume.
            record.update({"status": "interrupted", "success": False, "nan": False,
                           "error": one_line_error(e),
                           "wall_time_s": time.perf_counter() - started})
            return record
        summary = summarize_run(scenario, f"sweep_{seed}", logs, wall, station.axes, station.truth)
        errors, limits, nan_signals, reasons = c.evaluate(summary, logs, scenario,
                                                          record["params"])
        record.update({
            "status": "ok" if not reasons else "failed",
            "success": not reasons,
            "verdict": summary["verdict"],
            "nan": bool(nan_signals),
            "reasons": reasons,
            "errors": errors,
            "limits": limits,
            "truth": summary["truth"],
            "estimate": summary["estimate"],
            "force_final": summary["force_final"],
            "force_desired": summary["force_desired"],
            "detection_time_s": summary["detection_time_s"][0],
            "reading_drops": summary["reading_drops"],
            "force_overshoot": summary["force_overshoot"],
            "sim_wall_time_s": wall,
        })
    except Exception as e:  # noqa: BLE001 - a crash is a result
        record.update({"status": "crash", "success": False, "nan": False,
                       "error": one_line_error(e),
                       "traceback": traceback.format_exc(limit=8)})
    record["wall_time_s"] = time.perf_counter() - started
    return record


COMPARED_FIELDS = ("status", "params", "errors", "estimate", "force_final", "reasons", "error")


def _close(a, b, rtol):
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_close(a[k], b[k], rtol) for k in a)
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(_close(x, y, rtol) for x, y in zip(a, b))
    if isinstance(a, float) or isinstance(b, float):
        if a is None or b is None or isinstance(a, (bool, str)) or isinstance(b, (bool, str)):
            return False
        return (math.isnan(a) and math.isnan(b)) or math.isclose(a, b, rel_tol=rtol,
                                                                  abs_tol=1e-15)
    return a == b


def records_match(a: Mapping, b: Mapping, rtol: float = 1e-9) -> bool:
    """Whether two results of one trial agree (COMPARED_FIELDS, numbers to
    rtol: reruns agree to about 1e-15, not bit for bit, because BLAS
    reductions depend on memory alignment)."""
    return all(_close(a.get(k), b.get(k), rtol) for k in COMPARED_FIELDS)


def one_line_error(e: BaseException) -> str:
    """An exception as one line: its type and its message's words."""
    text = " ".join(str(e).split())
    return f"{type(e).__name__}: {text}" if text else type(e).__name__


@dc.dataclass
class Rerun:
    """One trial run again: its record, and the recorded one it was compared
    with (None without one)."""
    record: dict
    recorded: dict | None

    @property
    def reproduced(self) -> bool | None:
        return None if self.recorded is None else records_match(self.record, self.recorded)


def rerun(seed: int, out_dir: str | os.PathLike | None = None, campaign: str | None = None,
          base: str | None = None, duration: float | None = None) -> Rerun:
    """Run one trial by its seed. With out_dir: with that directory's
    campaign and base (its sweep.json) unless given, and with its recorded
    result of that seed to compare. Raises SweepError when the campaign
    given is not the directory's, or the trial's scenario does not load."""
    name = campaign or DEFAULT_CAMPAIGN
    base_text, recorded = None, None
    if out_dir:
        manifest = read_manifest(out_dir)
        if manifest is not None:
            have = manifest_campaign(manifest)
            if campaign is not None and campaign != have:
                raise SweepError(f"--campaign: {out_dir} holds a {have} campaign, not "
                                 f"{campaign}")
            name = have
            if base is None:
                base, base_text = manifest["base"], manifest["base_text"]
        recorded = _find_recorded(out_dir, seed)
    base, base_text = resolve_base(name, base, base_text)
    if duration is not None:
        base_text = with_duration(base_text, duration)
    try:
        trial_scenario(seed, base, base_text, name)
    except ScenarioError as e:
        raise SweepError(f"--base: {e}") from None
    record = run_trial(seed, base, base_text,
                       index=recorded["index"] if recorded else None, campaign=name)
    return Rerun(record, recorded)


def _find_recorded(out_dir, seed):
    trials_dir = Path(out_dir) / "trials"
    for path in sorted(trials_dir.iterdir()) if trials_dir.is_dir() else []:
        try:
            r = json.loads(path.read_text())
        except (OSError, ValueError):
            continue
        if r.get("seed") == seed:
            return r
    return None


# -- results on disk ----------------------------------------------------------------

def trial_path(out_dir: str | os.PathLike, index: int) -> Path:
    return Path(out_dir) / "trials" / f"{index:05d}.json"


def write_json_atomic(path: str | os.PathLike, data: Any) -> None:
    """Write JSON to path via a temporary file in the same directory and
    os.replace, so a reader (or an interrupted run) never sees half a file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1, allow_nan=True)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def write_text_atomic(path: str | os.PathLike, text: str) -> None:
    """Write text to path via a temporary file and os.replace."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def read_json(path: str | os.PathLike) -> Any:
    """The JSON in path, or None (missing or unreadable: a file cut short is
    treated as not written)."""
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def read_trial(out_dir: str | os.PathLike, index: int) -> dict | None:
    """The recorded result of trial `index`, or None."""
    return read_json(trial_path(out_dir, index))


def _manifest(seed, base, base_text, campaign=DEFAULT_CAMPAIGN):
    m = {"version": SWEEP_VERSION, "seed": int(seed), "base": base, "base_text": base_text}
    c = get_campaign(campaign)
    if c.name != DEFAULT_CAMPAIGN:  # point-mass manifests have no campaign or ranges
        m.update({"campaign": c.name, "ranges": c.ranges})
    return m


def manifest_campaign(manifest: Mapping) -> str:
    """The campaign a sweep.json describes (point_mass if it does not say)."""
    return manifest.get("campaign", DEFAULT_CAMPAIGN)


def _laws(ranges):
    """The ranges without their notes: what the draws depend on."""
    if not isinstance(ranges, dict):
        return ranges
    return {key: {k: v for k, v in value.items() if k != "note"}
            if isinstance(value, dict) else value for key, value in ranges.items()}


def _same_campaign(have, want):
    """Same campaign, version, seed, base, ranges (their notes aside) and
    base settings (comments and layout of the base text aside)."""
    try:
        return (manifest_campaign(have) == manifest_campaign(want)
                and have["version"] == want["version"] and have["seed"] == want["seed"]
                and have["base"] == want["base"]
                and _laws(have.get("ranges")) == _laws(want.get("ranges"))
                and parse(have["base_text"]) == parse(want["base_text"]))
    except (KeyError, TypeError, AttributeError, SchemaError):
        return False


def check_manifest(out_dir: str | os.PathLike, seed: int, base: str, base_text: str,
                   campaign: str | Campaign = DEFAULT_CAMPAIGN) -> None:
    """DIR/sweep.json records what a campaign directory holds; resuming it
    as another campaign, or with another seed, base or ranges, would mix
    two campaigns (SweepError). Writes it when there is none."""
    path = Path(out_dir) / "sweep.json"
    want = _manifest(seed, base, base_text, campaign)
    if path.exists():
        try:
            have = json.loads(path.read_text())
        except ValueError:
            have = None
        if isinstance(have, dict) and manifest_campaign(have) != manifest_campaign(want):
            raise SweepError(f"--campaign: {out_dir} holds a {manifest_campaign(have)} "
                             f"campaign, not {manifest_campaign(want)} ({path}); use another "
                             "--out or remove it")
        if not _same_campaign(have, want):
            if isinstance(have, dict) and have.get("seed") != want["seed"]:
                what = "seed"
            elif isinstance(have, dict) and _laws(have.get("ranges")) != _laws(
                    want.get("ranges")):
                what = "set of ranges"
            else:
                what = "base scenario"
            raise SweepError(f"--out: {out_dir} holds a campaign with another {what} "
                             f"({path}); use another --out or remove it")
    else:
        write_json_atomic(path, want)


def read_manifest(out_dir: str | os.PathLike) -> dict | None:
    """DIR/sweep.json, or None."""
    return read_json(Path(out_dir) / "sweep.json")


# -- running jobs: local processes or Dask ----------------------------------------

def run_jobs(fn: Callable[..., Any], jobs: Mapping[Any, tuple],
             finished: Callable[[Any, Any], None], crashed: Callable[[Any, BaseException], None],
             workers: int = 1, client: Any = None) -> None:
    """Run fn(*jobs[key]) for every key, in `workers` spawned local processes
    or, given a Dask client, on its cluster; calls finished(key, result) as
    each returns and crashed(key, exception) for each that raised, in the
    calling process. fn must pickle (a module-level function). A broken
    process pool or an interrupt cancels what has not started and
    re-raises."""
    if not jobs:
        return
    if client is not None:
        _run_dask(client, fn, jobs, finished, crashed)
    else:
        _run_local(min(workers, len(jobs)), fn, jobs, finished, crashed)


def _run_local(workers, fn, jobs, finished, crashed):
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool
    # spawn: a fresh interpreter per worker (pydrake is not fork-safe).
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as ex:
        futures = {ex.submit(fn, *args): key for key, args in jobs.items()}
        handled = set()
        try:
            for fut in as_completed(futures):
                key = futures[fut]
                handled.add(fut)
                try:
                    result = fut.result()
                except BrokenProcessPool:
                    raise
                except Exception as e:  # noqa: BLE001 - the job raised
                    crashed(key, e)
                    continue
                finished(key, result)
        except BaseException:
            for fut in futures:
                fut.cancel()
            # The jobs already running end at their next chunk (a terminal's
            # Ctrl-C reaches the workers too) and are kept as they return.
            for fut, key in futures.items():
                if fut in handled or fut.cancelled():
                    continue
                try:
                    result = fut.result()
                except Exception:  # noqa: BLE001 - a job lost with its worker
                    continue
                finished(key, result)
            raise


def _require_dask():
    try:
        import dask.distributed  # noqa: F401
    except ImportError:
        raise SweepError("--scheduler: dask.distributed is not installed "
                         "(pip install 'dask[distributed]')") from None


def connect(address: str) -> Any:
    """A Dask client on the scheduler at address (dask imported only here;
    SweepError when it is not installed or cannot reach the scheduler)."""
    _require_dask()
    from dask.distributed import Client
    try:
        return Client(address)
    except (OSError, ValueError, TypeError) as e:  # refused, timed out, malformed
        raise SweepError(f"--scheduler: cannot reach {address}: "
                         + " ".join(str(e).split())) from None


def _run_dask(client, fn, jobs, finished, crashed):
    from dask.distributed import as_completed
    futures = {}
    for key, args in jobs.items():
        futures[client.submit(fn, *args, pure=False)] = key
    try:
        for fut in as_completed(list(futures)):
            key = futures[fut]
            if fut.status == "error":
                crashed(key, fut.exception())
                continue
            try:
                result = fut.result()
            except Exception as e:  # noqa: BLE001 - the job raised
                crashed(key, e)
                continue
            finished(key, result)
    except BaseException:
        client.cancel(list(futures))
        raise


# -- a campaign ---------------------------------------------------------------------

def run_campaign(trials: int, seed: int, out_dir: str | os.PathLike, workers: int | None = None,
                 scheduler: str | None = None, base: str | None = None,
                 base_text: str | None = None, progress: TextIO | None = sys.stderr,
                 trial_fn: Callable[..., dict] | None = None,
                 campaign: str | Campaign = DEFAULT_CAMPAIGN,
                 duration: float | None = None) -> dict:
    """Run (or resume) a campaign of `trials` trials into out_dir; returns
    its summary (also written to out_dir/summary.json; an interrupted run
    writes one with complete = false before it re-raises).

    workers: local processes (default os.cpu_count()); scheduler: a Dask
    scheduler address, which replaces the local processes. trial_fn(seed,
    base, base_text, index) -> record is what runs (a module-level function,
    so that it pickles; by default the campaign's trial, `run_trial`).
    base and base_text: None for the campaign's; duration replaces the base
    text's simulated time. Raises SweepError, before anything is written,
    for a bad campaign, base or scheduler, and for a directory holding
    another campaign."""
    started = time.perf_counter()
    c = get_campaign(campaign)
    if scheduler:
        _require_dask()
    base, base_text = resolve_base(c, base, base_text)
    if duration is not None:
        base_text = with_duration(base_text, duration)
    if trial_fn is None:
        trial_fn = _CampaignTrial(c.name)
    try:
        _base_scenario(base, base_text)  # a bad base fails here, once
        trial_scenario(trial_seed(seed, 0), base, base_text, c)
    except ScenarioError as e:
        raise SweepError(f"--base: {e}") from None
    # An unreachable scheduler fails here, before anything is written.
    client = connect(scheduler) if scheduler else None
    try:
        return _sweep(trials, seed, Path(out_dir), workers, scheduler, client, base, base_text,
                      progress, trial_fn, started, c.name)
    finally:
        if client is not None:
            client.close()


@dc.dataclass(frozen=True)
class _CampaignTrial:
    """run_trial of one campaign with the pool's arguments (pickles)."""
    campaign: str

    def __call__(self, seed, base, base_text, index):
        return run_trial(seed, base, base_text, index, campaign=self.campaign)


def _sweep(trials, seed, out, workers, scheduler, client, base, base_text, progress,
           trial_fn, started, campaign):
    out.mkdir(parents=True, exist_ok=True)
    check_manifest(out, seed, base, base_text, campaign)
    previous = read_json(out / "summary.json")
    records, pending = {}, []
    for i in range(trials):
        r = read_trial(out, i)
        if r is not None and r.get("seed") == trial_seed(seed, i) and \
                r.get("status") != "interrupted":
            records[i] = r
        else:
            pending.append(i)
    counts = count_records(records.values())
    if progress is not None and records:
        progress.write(f"resuming: {len(records)} of {trials} trials already in "
                       f"{out / 'trials'}\n")
    workers = workers or os.cpu_count() or 1
    ran = 0

    def finished(i, record):
        nonlocal ran, counts
        record["index"] = i
        write_json_atomic(trial_path(out, i), record)
        records[i] = record
        ran += record["status"] != "interrupted"
        counts = count_records(records.values())
        _progress_line(len(records), trials, counts, record, progress)

    def crashed(i, e):
        rec = {"index": i, "seed": trial_seed(seed, i), "base": base, "params": None,
               "status": "crash", "success": False, "nan": False,
               "error": one_line_error(e), "wall_time_s": 0.0}
        if campaign != DEFAULT_CAMPAIGN:
            rec["campaign"] = campaign
        finished(i, rec)

    def summary():
        done = [records[i] for i in sorted(records)]
        result = summarize(done, seed, trials, base, base_text,
                           time.perf_counter() - started, ran,
                           None if scheduler else workers, scheduler, previous, campaign)
        write_json_atomic(out / "summary.json", result)
        return result

    try:
        run_jobs(trial_fn, {i: (trial_seed(seed, i), base, base_text, i) for i in pending},
                 finished, crashed, workers, client)
    except BaseException:
        summary()  # what finished, with complete = false
        raise
    return summary()


# -- the campaign's progress and summary -----------------------------------------------

def _progress_line(done, total, counts, record, stream):
    if stream is None:
        return
    status = record["status"]
    if status in ("crash", "interrupted"):
        detail = record.get("error", "")
    else:
        e = record["errors"]

        def worst(key):
            return max((v for v in e[key] if v is not None), default=float("nan"))
        detail = (f"k {100 * worst('k_relative'):.2f} %, p_e {1e3 * worst('p_e_m'):.3f} mm, "
                  f"F {100 * worst('force_relative'):.2f} %")
        if status == "failed":
            detail += " | " + "; ".join(record["reasons"][:2])
    stream.write(f"[{done}/{total}] trial {record['index']:05d} seed {record['seed']}: "
                 f"{status} ({detail}) {record['wall_time_s']:.1f} s | done {counts['done']}, "
                 f"succeeded {counts['succeeded']}, failed {counts['failed']}, "
                 f"crashed {counts['crashes']}\n")
    stream.flush()


def count_records(records: Iterable[Mapping]) -> dict[str, int]:
    """{done, succeeded, failed, crashes, interrupted} over trial records (an
    interrupted trial is not done: a resume runs it again)."""
    c = {"done": 0, "succeeded": 0, "failed": 0, "crashes": 0, "interrupted": 0}
    for r in records:
        if r["status"] == "interrupted":
            c["interrupted"] += 1
            continue
        c["done"] += 1
        if r["status"] == "crash":
            c["crashes"] += 1
        elif r.get("success"):
            c["succeeded"] += 1
        else:
            c["failed"] += 1
    return c


def _percentiles(values):
    v = np.asarray([x for x in values if x is not None and math.isfinite(x)], float)
    if v.size == 0:
        return {"median": None, "p90": None, "p99": None, "max": None, "n": 0}
    p = np.percentile(v, [50, 90, 99])
    return {"median": float(p[0]), "p90": float(p[1]), "p99": float(p[2]),
            "max": float(v.max()), "n": int(v.size)}


def count_verdicts(records: Iterable[Mapping]) -> dict[str, int]:
    """{verdict: trials} over the records, most frequent first; a record
    with no verdict (a crash before or outside the simulation) counts as
    "crash"."""
    counts = collections.Counter(r.get("verdict") or "crash" for r in records)
    return dict(counts.most_common())


def rerun_command(campaign: str | Campaign = DEFAULT_CAMPAIGN, out: bool = False) -> str:
    """The command that reruns one trial of this campaign (with out: against
    its directory's record)."""
    name = get_campaign(campaign).name
    return ("scripts/sweep.py --rerun SEED" + (" --out DIR" if out else "")
            + ("" if name == DEFAULT_CAMPAIGN else f" --campaign {name}"))


def summarize(records: list[dict], seed: int, trials: int, base: str, base_text: str,
              wall_time_s: float, ran: int, workers: int | None, scheduler: str | None,
              previous: Mapping | None = None,
              campaign: str | Campaign = DEFAULT_CAMPAIGN) -> dict:
    """The campaign's summary.json dictionary from its trial records.
    previous: the summary an earlier invocation of the same campaign wrote
    (its wall time is carried into campaign_wall_time_s)."""
    c = get_campaign(campaign)
    interrupted = [r for r in records if r["status"] == "interrupted"]
    records = [r for r in records if r["status"] != "interrupted"]  # to run again
    counts = count_records(records)
    errors = {}
    for key in ERROR_KEYS:
        errors[key] = _percentiles(v for r in records if r["status"] != "crash"
                                   for v in r["errors"][key])
    failed = [r for r in records if r["status"] != "ok"]
    before = 0.0
    if previous:
        before = previous.get("campaign_wall_time_s", previous.get("wall_time_s")) or 0.0
    return {
        "campaign": c.name,
        "trials": trials,
        "recorded": counts["done"],
        "complete": counts["done"] == trials,
        "succeeded": counts["succeeded"],
        "failed": counts["failed"],
        "crashes": counts["crashes"],
        "interrupted": [r["seed"] for r in interrupted],
        "nan_count": sum(1 for r in records if r.get("nan")),
        "verdicts": count_verdicts(records),
        "success_rate": counts["succeeded"] / trials if trials else None,
        "error_percentiles": errors,
        "error_percentiles_note": "over every axis of every trial that did not crash; "
                                  "k, b, force relative to the truth (b: to max(b, 1e-12), "
                                  "so b_abs in N s/m is the useful one near b = 0); p_e in m",
        "tolerances": c.tolerances,
        "tolerances_note": c.tolerances_note,
        **c.summary_extras(records),
        "ranges": c.ranges,
        "failure_seeds": [r["seed"] for r in failed],
        "failures": [{"index": r["index"], "seed": r["seed"], "status": r["status"],
                      "why": r.get("error") or "; ".join(r.get("reasons", []))}
                     for r in failed],
        "seed": int(seed),
        "base": base,
        "base_text": base_text,
        **c.settings,
        "wall_time_s": wall_time_s,
        "campaign_wall_time_s": before + wall_time_s,
        "invocations": (previous.get("invocations", 1) if previous else 0) + 1,
        "ran_this_invocation": ran,
        "resumed": counts["done"] - ran,
        "trial_wall_time_s": _percentiles(r["wall_time_s"] for r in records),
        "workers": workers,
        "scheduler": scheduler,
        "rerun": rerun_command(c, out=True),
    }


# -- reports --------------------------------------------------------------------------

def _error_row(p, scale):
    return (f"median {scale * p['median']:.4g}, p90 {scale * p['p90']:.4g}, "
            f"p99 {scale * p['p99']:.4g}, max {scale * p['max']:.4g}")


ERROR_ROWS = (("k_relative", 100, "%"), ("b_relative", 100, "%"), ("b_abs", 1, "N s/m"),
              ("p_e_m", 1e3, "mm"), ("force_relative", 100, "%"))


def report(summary: Mapping) -> str:
    """A few lines for the terminal."""
    e = summary["error_percentiles"]

    def row(key, scale, unit):
        p = e[key]
        if p["n"] == 0:
            return f"  {key:15s} -"
        return f"  {key:15s} {_error_row(p, scale)} {unit}"
    partial = "" if summary["complete"] else f" (only {summary['recorded']} recorded)"
    name = summary.get("campaign", DEFAULT_CAMPAIGN)
    which = "" if name == DEFAULT_CAMPAIGN else f"campaign {name}, "
    lines = [
        f"sweep: {summary['trials']} trials ({which}seed {summary['seed']}, "
        f"base {summary['base']}): "
        f"{summary['succeeded']} succeeded, {summary['failed']} failed, "
        f"{summary['crashes']} crashed, {summary['nan_count']} with NaN{partial}; "
        f"{summary['campaign_wall_time_s']:.1f} s wall ({summary['ran_this_invocation']} run "
        f"in this invocation, {summary['wall_time_s']:.1f} s; {summary['resumed']} resumed)",
        "  errors over all axes:",
        *(row(*r) for r in ERROR_ROWS),
    ]
    if summary.get("verdicts"):
        lines.insert(1, "  verdicts: " + ", ".join(
            f"{verdict} {n}" for verdict, n in summary["verdicts"].items()))
    if "success_with_stricter_p_e" in summary:
        lines.append("  passing with a stricter p_e tolerance: " + ", ".join(
            f"{what}: {n}" for what, n in summary["success_with_stricter_p_e"].items()))
    if "by_fault" in summary:
        lines.append("  per fault (succeeded/trials): " + ", ".join(
            f"{fault} {c['succeeded']}/{c['trials']}" for fault, c in summary["by_fault"].items()))
        lines.append("  failures caught by: " + ", ".join(
            f"{what} {n}" for what, n in summary["failures_by_criterion"].items()))
    if summary["failure_seeds"]:
        shown = ", ".join(str(s) for s in summary["failure_seeds"][:10])
        more = len(summary["failure_seeds"]) - 10
        lines.append(f"  failure seeds: {shown}{f' (+{more} more)' if more > 0 else ''}"
                     f"  (rerun one: {rerun_command(name)})")
    return "\n".join(lines)


def _sentence(text):
    text = text.strip()
    return text[:1].upper() + text[1:] + ("" if text.endswith(".") else ".")


def _md_number(x, scale=1.0):
    return "-" if x is None else f"{scale * x:.4g}"


def report_markdown(summary: Mapping, command: str, commit: str, date: str) -> str:
    """The campaign's results page: the command, the commit and the date it
    ran on, the counts, the error percentiles, the tolerances, the ranges
    and the failures, every number from the summary."""
    c = summary
    name = c.get("campaign", DEFAULT_CAMPAIGN)
    description = get_campaign(name).description
    lines = [f"# Monte Carlo campaign `{name}`", "",
             f"Generated by `{command}` at {commit} on {date}; every number below is "
             "measured by that command (campaigns/runner.py and "
             f"campaigns/{name}.py describe the trials).", "",
             f"{description[0].upper()}{description[1:]}. {c['trials']} trials, seed "
             f"{c['seed']}, base scenario `{c['base']}`.", ""]
    rate = c["success_rate"]
    lines += ["## Result", "",
              f"**{c['succeeded']} of {c['trials']} succeeded"
              + (f" ({100 * rate:.1f} %)" if rate is not None else "")
              + f", {c['failed']} failed, {c['crashes']} crashed, {c['nan_count']} with NaN**"
              + ("" if c["complete"] else f" (incomplete: {c['recorded']} recorded)") + ".",
              ""]
    if c.get("verdicts"):
        lines += ["Verdicts: " + ", ".join(f"{v} {n}" for v, n in c["verdicts"].items())
                  + ".", ""]
    if "success_with_stricter_p_e" in c:
        lines += ["Passing with a stricter p_e tolerance: " + "; ".join(
            f"{what}: {n}" for what, n in c["success_with_stricter_p_e"].items()) + ".", ""]
    if "by_fault" in c:
        lines += ["| fault | trials | succeeded | failed | crashes |", "|---|---|---|---|---|"]
        lines += [f"| {fault} | {f['trials']} | {f['succeeded']} | {f['failed']} | "
                  f"{f['crashes']} |" for fault, f in c["by_fault"].items()]
        lines += ["", "Failures caught by: " + ", ".join(
            f"{what} {n}" for what, n in c["failures_by_criterion"].items()) + ".", ""]
    lines += ["## Errors over all axes", "", _sentence(c["error_percentiles_note"]), "",
              "| error | unit | median | p90 | p99 | max | axes |",
              "|---|---|---|---|---|---|---|"]
    for key, scale, unit in ERROR_ROWS:
        p = c["error_percentiles"][key]
        lines.append(f"| {key} | {unit} | " + " | ".join(
            _md_number(p[q], scale) for q in ("median", "p90", "p99", "max"))
            + f" | {p['n']} |")
    lines += ["", "## Success", "", _sentence(c["tolerances_note"]), "", "## Ranges", "",
              "| parameter | law | range | unit | note |", "|---|---|---|---|---|"]
    for key, r in c["ranges"].items():
        span = (", ".join(str(v) for v in r["values"]) if "values" in r
                else f"{r['low']:g} to {r['high']:g}")
        lines.append(f"| {key} | {r['law']} | {span} | {r.get('unit', '')} | "
                     f"{r.get('note', '')} |")
    lines += ["", "## Failures", ""]
    if c["failures"]:
        lines += ["| trial | seed | status | why |", "|---|---|---|---|"]
        lines += [f"| {f['index']} | {f['seed']} | {f['status']} | "
                  f"{f['why'].replace('|', '/')} |" for f in c["failures"]]
        lines += ["", f"Rerun one: `{c['rerun']}`."]
    else:
        lines.append("None.")
    lines += ["", "## Run", "",
              f"{c['campaign_wall_time_s']:.1f} s wall over {c['invocations']} invocation"
              f"{'s' if c['invocations'] != 1 else ''} ("
              + (f"{c['workers']} local worker processes" if c["workers"] is not None
                 else f"Dask scheduler {c['scheduler']}")
              + f"); trial wall time median {_md_number(c['trial_wall_time_s']['median'])} s, "
              f"max {_md_number(c['trial_wall_time_s']['max'])} s.", "",
              "The base text over the base scenario:", "", "```yaml",
              c["base_text"].rstrip("\n"), "```", ""]
    return "\n".join(lines)


def write_report_page(path: str | os.PathLike, summary: Mapping, command: str,
                      root: str | os.PathLike = ROOT) -> str:
    """Write the campaign's results page (report_markdown) at path, with the
    commit of the checkout at root and today's date (UTC); returns its text."""
    text = report_markdown(summary, command, describe_commit(root),
                           time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()))
    write_text_atomic(path, text)
    return text

"""The relative k error against time after detection, per estimator, over
seeds of one scenario at one noise level, with the comparison's settings
(campaigns/comparison.py): the median over seeds and axes and its 10-90 %
band, as a figure (docs/design.md, "The cumulative cost")."""

from campaigns import comparison
from campaigns.runner import one_line_error, run_jobs

ONLINE = tuple(e for e in comparison.ESTIMATORS if e != comparison.OFFLINE)


def convergence_figure(scenario, estimators, noise, seeds, workers, figure, progress=print):
    """Run every (estimator, seed) in `workers` processes, draw the figure at
    `figure`; `progress` gets a line per finished run. Returns (the figure's
    path, the lines of the runs that crashed)."""
    jobs = {(est, seed): (scenario, est, noise, seed)
            for est in estimators for seed in comparison.seeds_of(noise, seeds)}
    traces, failed = {est: [] for est in estimators}, []

    def finished(key, trace):
        traces[key[0]].append(trace)
        progress(f"  {key[0]} seed {key[1]}: done ({sum(map(len, traces.values()))}/"
                 f"{len(jobs)})")

    def crashed(key, e):
        failed.append(f"{key[0]} seed {key[1]}: {one_line_error(e)}")

    run_jobs(comparison.k_error_trace, jobs, finished, crashed, workers=workers)
    return comparison.plot_k_error_traces(traces, scenario, noise, figure), failed

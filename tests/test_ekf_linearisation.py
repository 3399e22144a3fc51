"""The EKF's linearisation (campaigns/studies/ekf_linearisation.py,
docs/design.md): on sim 1 without process noise the filter ends at the
least-squares solution of its own linearised rows, which the truth misses by
more than the force itself, on the settled press's curve k (p_ss - p_e) = F_d."""

import pytest

from campaigns.studies.ekf_linearisation import ekf_trace


@pytest.fixture(scope="module")
def trace():
    return ekf_trace("paper_sim1", {"process_noise": [0.0, 0.0, 0.0]})


def test_the_filter_is_the_least_squares_solution_of_its_rows(trace):
    assert trace["matches_loop"]  # the replay is the loop's own filter
    for axis in trace["axes"].values():
        last = axis["rows"][-1]
        for mine, rows in zip((last["k"], last["b"], last["p_e"]), axis["rows_solution"]):
            assert mine == pytest.approx(rows, rel=1e-9)


def test_the_rows_miss_the_truth_by_more_than_the_force(trace):
    for axis in trace["axes"].values():
        assert axis["rms_remainder"] > 2.0 * axis["rms_force"]
        assert axis["errors"]["k_relative"] > 0.5  # far off in k
        # on the settled press's curve, which is all the resting samples say
        assert axis["settled_product"] == pytest.approx(axis["desired_force"], rel=1e-2)
        assert axis["nees"] > 1e4  # and its covariance does not know

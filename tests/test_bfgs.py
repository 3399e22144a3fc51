"""The BFGS pieces of Section 3.1: Wolfe line search and inverse update."""

import math

import numpy as np
import pytest

from systems.bfgs import (bfgs_inverse_update, bfgs_minimize, bfgs_minimize_quadratic,
                          is_positive_definite, wolfe_line_search)


def quadratic(a, g):
    a = np.asarray(a, float)
    g = np.asarray(g, float)

    def cost(z):
        z = np.asarray(z, float)
        return float(z @ a @ z - 2 * g @ z), tuple(2 * (a @ z - g))
    return cost


def random_spd(rng, condition=1e4):
    q, _ = np.linalg.qr(rng.normal(size=(2, 2)))
    return q @ np.diag([1.0, condition ** rng.uniform(0, 1)]) @ q.T


@pytest.mark.parametrize("seed", range(20))
def test_accepted_steps_satisfy_both_wolfe_conditions(seed):
    rng = np.random.default_rng(seed)
    cost = quadratic(random_spd(rng), rng.normal(size=2))
    z = rng.normal(size=2) * 10
    value, g = cost(z)
    d = -np.asarray(g) * 10.0 ** rng.uniform(-3, 3)  # descent, badly scaled
    slope0 = float(d @ g)
    delta1, delta2 = 0.1, 0.5

    def phi(gamma):
        v, gg = cost(z + gamma * d)
        return v, float(d @ gg)

    gamma, v, slope = wolfe_line_search(phi, value, slope0, delta1, delta2)
    assert v <= value + delta1 * gamma * slope0  # eq. (21)
    assert slope >= delta2 * slope0  # eq. (22)


def test_line_search_reports_failure_on_an_ascent_direction():
    cost = quadratic(np.eye(2), [0.0, 0.0])
    z = np.array([1.0, 1.0])
    value, g = cost(z)
    d = np.asarray(g)  # ascent

    def phi(gamma):
        v, gg = cost(z + gamma * d)
        return v, float(d @ gg)

    assert wolfe_line_search(phi, value, float(d @ g), 0.1, 0.5, max_iterations=30) is None


@pytest.mark.parametrize("seed", range(20))
def test_inverse_update_is_symmetric_positive_definite_and_secant(seed):
    rng = np.random.default_rng(seed)
    h = random_spd(rng)
    s = rng.normal(size=2)
    y = random_spd(rng) @ s  # y's > 0
    h1 = bfgs_inverse_update((h[0, 0], h[0, 1], h[1, 1]), tuple(s), tuple(y))
    assert is_positive_definite(h1)
    m = np.array([[h1[0], h1[1]], [h1[1], h1[2]]])
    np.testing.assert_allclose(m @ y, s, rtol=1e-8, atol=1e-12)  # secant: H y = s
    # eq. (20) as the product form of its first line.
    rho = 1.0 / (y @ s)
    v = np.eye(2) - rho * np.outer(s, y)
    np.testing.assert_allclose(m, v @ h @ v.T + rho * np.outer(s, s), rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("seed", range(10))
def test_minimize_reaches_the_minimum_of_a_badly_scaled_quadratic(seed):
    rng = np.random.default_rng(seed)
    a = np.diag([1e-8, 1e-2]) @ random_spd(rng, 10) @ np.diag([1e-8, 1e-2])  # scales of k, b
    z_star = np.array([2e4, 15.0])

    def cost(z):  # (z - z*)' A (z - z*): no cancellation near the minimum
        e = np.asarray(z, float) - z_star
        return float(e @ a @ e), tuple(2 * (a @ e))
    scale = tuple(np.sqrt(2 * np.diag(a)))
    h0 = (1 / scale[0] ** 2, 0.0, 1 / scale[1] ** 2)
    z, h, it = bfgs_minimize(cost, (1e3, 0.0), h0, 0.1, 0.5, 1e-12, 100, scale=scale)
    np.testing.assert_allclose(z, z_star, rtol=1e-6)
    assert is_positive_definite(h)
    assert it <= 20


def test_quadratic_minimizer_is_bfgs_minimize_to_the_bit():
    """bfgs_minimize_quadratic inlines the cost, the Wolfe search and eq. (20):
    on badly scaled, correlated quadratics from many starts it returns what
    bfgs_minimize returns, bit for bit."""
    rng = np.random.default_rng(0)
    for _ in range(300):
        s1, s2 = 10.0 ** rng.uniform(-4, 4), 10.0 ** rng.uniform(-4, 4)
        rho = rng.uniform(-0.999, 0.999)
        a = (s1 * s1, rho * s1 * s2, s2 * s2)
        g = tuple(rng.normal(size=2) * (s1, s2) * 10.0 ** rng.uniform(-2, 2))
        z0 = tuple(rng.normal(size=2) * 10.0 ** rng.uniform(-2, 2, size=2))
        h0 = (rng.uniform(0.1, 2) / a[0], 0.0, rng.uniform(0.1, 2) / a[2])
        tol = 10.0 ** rng.uniform(-8, -1)
        max_it = int(rng.integers(1, 50))
        scale = (math.sqrt(2 * a[0]), math.sqrt(2 * a[2]))

        def cost(z):
            ak, ab = a[0] * z[0] + a[1] * z[1], a[1] * z[0] + a[2] * z[1]
            return (z[0] * ak + z[1] * ab - 2.0 * (g[0] * z[0] + g[1] * z[1]),
                    (2.0 * (ak - g[0]), 2.0 * (ab - g[1])))

        z, h, it = bfgs_minimize(cost, z0, h0, 0.1, 0.5, tol, max_it, scale=scale)
        zq, hq, itq, jq = bfgs_minimize_quadratic(a, g, z0, h0, 0.1, 0.5, tol, max_it,
                                                  scale=scale)
        assert (tuple(z), tuple(h), it, cost(z)[0]) == (zq, tuple(hq), itq, jq)

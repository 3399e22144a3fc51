"""BFGS pieces of Section 3.1 for the two-variable problem z = [k, b].

Plain floats rather than numpy: at two variables a numpy call costs more than
the arithmetic, and the estimator runs these every sample. A symmetric 2x2
matrix is the tuple (h11, h12, h22); a vector is the tuple (z1, z2).
scipy.optimize.line_search would serve for the line search, but it tests the
strong Wolfe conditions, and its per-call overhead is large next to the
arithmetic of two variables.
"""

import math


def wolfe_line_search(phi, phi0, slope0, delta1, delta2, gamma0=1.0, max_iterations=60):
    """A step length gamma satisfying the Wolfe conditions, eqs. (21)-(22).

    phi(gamma) returns (J(z + gamma d), d . grad J(z + gamma d)); phi0 and
    slope0 are those at gamma = 0 (slope0 < 0: d is a descent direction).
    Bisection between a step that decreases too little (21 fails) and one
    that is too short (22 fails), doubling while no upper bound is known.
    Returns (gamma, J, slope) at the accepted step, or None if no step was
    accepted within max_iterations."""
    lo, hi, gamma = 0.0, float("inf"), gamma0
    for _ in range(max_iterations):
        value, slope = phi(gamma)
        if value > phi0 + delta1 * gamma * slope0:  # eq. (21) fails: too long
            hi = gamma
        elif slope < delta2 * slope0:  # eq. (22) fails: too short
            lo = gamma
        else:
            return gamma, value, slope
        gamma = 0.5 * (lo + hi) if hi < float("inf") else 2.0 * lo
    return None


def bfgs_inverse_update(h, s, y):
    """(B^{k+1})^{-1} from (B^k)^{-1}, eq. (20), for a symmetric 2x2 h.

    Requires the curvature condition y . s > 0, which keeps the result
    symmetric positive definite; the caller skips the update otherwise."""
    h11, h12, h22 = h
    ys = y[0] * s[0] + y[1] * s[1]
    hy1 = h11 * y[0] + h12 * y[1]
    hy2 = h12 * y[0] + h22 * y[1]
    yhy = y[0] * hy1 + y[1] * hy2
    a = (1.0 + yhy / ys) / ys  # 1/ys + yhy/ys^2, without squaring a tiny ys
    return (h11 + a * s[0] * s[0] - 2.0 * hy1 * s[0] / ys,
            h12 + a * s[0] * s[1] - (hy1 * s[1] + s[0] * hy2) / ys,
            h22 + a * s[1] * s[1] - 2.0 * hy2 * s[1] / ys)


def is_positive_definite(h):
    """A symmetric 2x2 (h11, h12, h22) is positive definite (Sylvester)."""
    return h[0] > 0.0 and h[0] * h[2] - h[1] * h[1] > 0.0


def bfgs_minimize(cost, z, h, delta1, delta2, epsilon, max_iterations,
                  scale=(1.0, 1.0), recost=None):
    """Algorithm 1's inner loop (lines 2-10) on a cost of two variables.

    cost(z) returns (J, grad J). Iterates z <- z + gamma d with
    d = -(B^k)^{-1} grad J (eq. 19), gamma from the Wolfe line search, and
    updates h = (B^k)^{-1} by eq. (20), until |grad J / scale| <= epsilon.
    `scale` gives the variables' units (the stopping test and a restart of
    h use the scaled gradient). `recost(z)`, if given, is called after each
    accepted step and returns the cost to use from then on (Algorithm 1's
    lines 6-7 move p_e, and with it the cost, after every step).
    Returns (z, h, iterations)."""
    s1, s2 = scale
    value, g = cost(z)
    it = 0
    while it < max_iterations:
        if (g[0] / s1) ** 2 + (g[1] / s2) ** 2 <= epsilon * epsilon:
            break
        d = (-(h[0] * g[0] + h[1] * g[1]), -(h[1] * g[0] + h[2] * g[1]))  # eq. (19)
        slope0 = d[0] * g[0] + d[1] * g[1]
        if not slope0 < 0.0:  # h lost its descent property: restart from I (scaled)
            h = (1.0 / (s1 * s1), 0.0, 1.0 / (s2 * s2))
            d = (-h[0] * g[0], -h[2] * g[1])
            slope0 = d[0] * g[0] + d[1] * g[1]

        def phi(gamma, z=z, d=d):
            v, gg = cost((z[0] + gamma * d[0], z[1] + gamma * d[1]))
            return v, d[0] * gg[0] + d[1] * gg[1]

        step = wolfe_line_search(phi, value, slope0, delta1, delta2)
        if step is None:
            break
        gamma = step[0]
        z_new = (z[0] + gamma * d[0], z[1] + gamma * d[1])
        if recost is not None:
            cost = recost(z_new)
        value, g_new = cost(z_new)
        s = (z_new[0] - z[0], z_new[1] - z[1])
        y = (g_new[0] - g[0], g_new[1] - g[1])
        ys = y[0] * s[0] + y[1] * s[1]
        # Curvature condition, relative to the vectors' sizes (a vanishing
        # y's would overflow the update).
        if ys > 1e-12 * math.hypot(*y) * math.hypot(*s):
            h = bfgs_inverse_update(h, s, y)  # eq. (20)
        z, g = z_new, g_new
        it += 1
    return z, h, it


def bfgs_minimize_quadratic(a, g, z, h, delta1, delta2, epsilon, max_iterations,
                            scale=(1.0, 1.0)):
    """bfgs_minimize on J(z) = z'A z - 2 g'z, A = [[a11, a12], [a12, a22]],
    with the cost, its gradient and the Wolfe search (eqs. 21-22) inlined:
    the same arithmetic in the same order, so the same result to the bit,
    without a Python call per evaluation (the estimators run it every sample,
    per axis). Returns (z, h, iterations, J(z))."""
    a11, a12, a22 = a
    g1, g2 = g
    s1, s2 = scale
    k, b = z
    ak = a11 * k + a12 * b
    ab = a12 * k + a22 * b
    value = k * ak + b * ab - 2.0 * (g1 * k + g2 * b)
    r1, r2 = 2.0 * (ak - g1), 2.0 * (ab - g2)  # grad J
    eps2 = epsilon * epsilon
    inf = float("inf")
    it = 0
    while it < max_iterations:
        if (r1 / s1) ** 2 + (r2 / s2) ** 2 <= eps2:
            break
        d1, d2 = -(h[0] * r1 + h[1] * r2), -(h[1] * r1 + h[2] * r2)  # eq. (19)
        slope0 = d1 * r1 + d2 * r2
        if not slope0 < 0.0:  # h lost its descent property: restart from I (scaled)
            h = (1.0 / (s1 * s1), 0.0, 1.0 / (s2 * s2))
            d1, d2 = -h[0] * r1, -h[2] * r2
            slope0 = d1 * r1 + d2 * r2
        # The Wolfe line search (wolfe_line_search, 60 trials).
        lo, hi, gamma = 0.0, inf, 1.0
        for _ in range(60):
            kn, bn = k + gamma * d1, b + gamma * d2
            ak = a11 * kn + a12 * bn
            ab = a12 * kn + a22 * bn
            vn = kn * ak + bn * ab - 2.0 * (g1 * kn + g2 * bn)
            n1, n2 = 2.0 * (ak - g1), 2.0 * (ab - g2)
            if vn > value + delta1 * gamma * slope0:  # eq. (21) fails: too long
                hi = gamma
            elif d1 * n1 + d2 * n2 < delta2 * slope0:  # eq. (22) fails: too short
                lo = gamma
            else:
                break
            gamma = 0.5 * (lo + hi) if hi < inf else 2.0 * lo
        else:
            break  # no step accepted
        sk, sb = kn - k, bn - b
        y1, y2 = n1 - r1, n2 - r2
        ys = y1 * sk + y2 * sb
        if ys > 1e-12 * math.hypot(y1, y2) * math.hypot(sk, sb):
            # eq. (20), bfgs_inverse_update's arithmetic
            h11, h12, h22 = h
            hy1 = h11 * y1 + h12 * y2
            hy2 = h12 * y1 + h22 * y2
            yhy = y1 * hy1 + y2 * hy2
            c = (1.0 + yhy / ys) / ys
            h = (h11 + c * sk * sk - 2.0 * hy1 * sk / ys,
                 h12 + c * sk * sb - (hy1 * sb + sk * hy2) / ys,
                 h22 + c * sb * sb - 2.0 * hy2 * sb / ys)
        k, b, value, r1, r2 = kn, bn, vn, n1, n2
        it += 1
    return (k, b), h, it, value

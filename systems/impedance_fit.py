"""The paper's estimator's fit per axis (Section 3) as plain functions: the
least-squares cost of eq. (8) over contact samples, minimised by BFGS with
the Wolfe search (systems/bfgs.py), the surface position from eq. (9), the
gate on the fit's standard error, the standard errors, the cumulative
mode's running statistics and its change test.

Floats, tuples and lists in, floats and tuples out (the windowed cost's
moments take and give numpy arrays); no Drake types, so that a compiled twin
can mirror each function (systems/_native/cumulative.c mirrors
cumulative_update and what it calls, bit for bit). The vectors these
functions read and write are laid out by the name tuples below, which the
systems' namedviews are built from:

  est:   ESTIMATE per axis (quantity after quantity: k_x, k_y, k_z, b_x, ...);
  prm:   PARAMETERS;
  cnt:   COUNTERS;
  h:     (h11, h12, h22) of B^-1 per axis, axis after axis;
  stats: STATISTICS per axis, axis after axis.

Each mode's update (windowed_update, literal_update, cumulative_update)
works on those lists in place, all three axes in one call, and returns the
BFGS iterations it ran. The peers' symmetric 3x3 covariances (sym3_*) are
here too: the estimators' numerics are this module's.
"""

import math

import numpy as np

from systems.bfgs import bfgs_minimize, bfgs_minimize_quadratic

# The published estimate: each quantity per axis.
ESTIMATE = ("k", "b", "p_e", "p_fd", "has_estimate", "k_std", "b_std", "p_e_std")
# Each quantity's x entry (axis i's is that + i).
K_X, B_X, PE_X, PFD_X, HAS_X, K_STD_X, B_STD_X, PE_STD_X = range(0, 24, 3)

# The estimator's parameters: the fit's (up to max_stiffness_error), the
# sample tests', the regressors' low-pass coefficient and the change test's.
PARAMETERS = (
    "delta1", "delta2", "epsilon", "max_iterations", "min_position_excitation",
    "min_velocity_excitation", "min_decorrelation", "force_noise_std",
    "max_stiffness_error", "outlier_threshold", "max_consecutive_outliers",
    "anchor_mean", "reject_repeated_readings", "regressor_lowpass", "change_samples",
    "change_threshold")
(DELTA1, DELTA2, EPSILON, MAX_ITERATIONS, MIN_DP, MIN_DV, MIN_DECORRELATION,
 NOISE_STD, MAX_K_ERROR, OUTLIER_THRESHOLD, MAX_OUTLIERS, ANCHOR_MEAN,
 REJECT_REPEATED, LOWPASS, CHANGE_SAMPLES, CHANGE_THRESHOLD) = range(len(PARAMETERS))

# The counters: contact samples per axis (in the window, or in the
# statistics), fits accepted, BFGS iterations of the last update (summed over
# the axes), rejected samples and fits, outliers in a row, restarts.
COUNTERS = ("contact_samples_x", "contact_samples_y", "contact_samples_z", "fits",
            "iterations", "rejected", "outliers_in_a_row", "restarts")
CONTACT_SAMPLES_X, FITS, ITERATIONS, REJECTED, OUTLIERS_IN_A_ROW, RESTARTS = (
    COUNTERS.index(name) for name in ("contact_samples_x", "fits", "iterations",
                                      "rejected", "outliers_in_a_row", "restarts"))

# The cumulative mode's sufficient statistics of one axis: the number of
# contact samples, the means of F, p, p' and the sums of products of their
# deviations from the means (Welford), the change test's running sum of
# squared standardised residuals and its count, the residual variance of the
# last accepted fit (AWAITING_FIT after a restart), the previous sample
# (F, p, p') and the symmetrised lag-one sums of products of deviations
# l_xy = sum_t ((x_t - x_m)(y_{t-1} - y_m) + (y_t - y_m)(x_{t-1} - x_m)) / 2
# (x, y in F, p, p'), from which lag_one_inflation draws the serial
# correlations.
STATISTICS = ("n", "mean_f", "mean_p", "mean_v", "s_ff", "s_fp", "s_fv", "s_pp", "s_pv",
              "s_vv", "test_sum", "test_count", "residual_variance", "last_f", "last_p",
              "last_v", "l_ff", "l_fp", "l_fv", "l_pp", "l_pv", "l_vv")
STATISTICS_SIZE = len(STATISTICS)
(_N, _MEAN_P, _MEAN_V, _S_PP, _TEST_SUM, _TEST_COUNT, _RESIDUAL_VARIANCE, LAST_F,
 _L_FF) = (STATISTICS.index(name) for name in (
     "n", "mean_p", "mean_v", "s_pp", "test_sum", "test_count", "residual_variance",
     "last_f", "l_ff"))

# The change test waits for this many degrees of freedom of the residual
# variance (its relative standard error sqrt(2 / dof), 26 %, is then small
# next to the chi-square threshold's margin).
MIN_TEST_DOF = 30
# The cumulative mode's first fit, without a stated noise, waits for this
# many degrees of freedom of its residual variance.
MIN_GATE_DOF = 10
# Before an axis's first accepted fit, a fit of k alone (b held) is taken
# when adding b does not lower the cost significantly: n (J_k - J_kb) /
# sigma^2 below the chi-square (1 dof) quantile at 1e-3 (fit_held_damping).
NESTED_CHI2 = 10.83
# The largest product of lag-one correlations lag_one_inflation uses: a
# factor (1 + r) / (1 - r) of at most 99 on a variance.
MAX_LAG_PRODUCT = 0.98
# The residual variance's value after a restart until a fit passes the gate
# (the change test pauses, the published estimate stays).
AWAITING_FIT = -1.0

# A window's rows: the x row of F, p and p' (axis i's is that + i).
F_ROW, P_ROW, V_ROW = 0, 3, 6


# -- eq. (9), the sample tests -------------------------------------------------

def surface_from_force(p, v, force, k, b):
    """Eq. (9): p_e = p - (F - b p') / k."""
    return p - (force - b * v) / k


def start_axes(est, started, f, p, v, touching):
    """At an axis's first contact sample, its surface from eq. (9) with the
    prior (k, b) in est (the paper's eq. (6) uses it before any fit); marks
    the axis in `started`. Returns whether an axis started."""
    newly = False
    for i in range(3):
        if touching[i] and started[i] == 0.0:
            est[PE_X + i] = surface_from_force(p[i], v[i], f[i], est[K_X + i], est[B_X + i])
            started[i] = 1.0
            newly = True
    return newly


def is_outlier(prm, est, cnt, f, p, v, touching):
    """A sample the current estimate (once fitted) misses by more than
    outlier_threshold on a touching axis: |F - k (p - p_e) - b p'| (eq. 8's
    residual)."""
    threshold = prm[OUTLIER_THRESHOLD]
    if not threshold > 0 or cnt[FITS] == 0.0:
        return False
    return any(touching[i] and est[HAS_X + i] > 0.0
               and abs(f[i] - est[K_X + i] * (p[i] - est[PE_X + i])
                       - est[B_X + i] * v[i]) > threshold
               for i in range(3))


def lowpass(filtered, x, alpha):
    """The first-order low-pass y[n] = alpha y[n-1] + (1 - alpha) x[n] of
    the regressors [p, p'], started at the first sample: filtered is the
    filter's state [y (6), 1.0 once started]; returns the new state."""
    if filtered[6] == 0.0:
        return list(x) + [1.0]
    return [alpha * filtered[j] + (1.0 - alpha) * x[j] for j in range(6)] + [1.0]


# -- the gated fit -------------------------------------------------------------

def fit_k_alone(a, g, c, b, h0, min_stiffness):
    """The minimum in k of the cost J(k, b) = c - 2 g'z + z'A z (eq. 8's
    least squares) with b held: k = (g1 - a12 b) / a11 (a parabola: closed
    form). Returns the fit ((k, b), h0, None, J) (rho None: b held), or None
    if k is below min_stiffness or not finite (the fit is rejected)."""
    (a11, a12, a22), (g1, g2) = a, g
    k = (g1 - a12 * b) / a11
    if not (k >= min_stiffness and math.isfinite(k)):
        return None
    j_min = c - 2.0 * (g1 * k + g2 * b) + a11 * k * k + 2.0 * a12 * k * b + a22 * b * b
    return (k, b), tuple(h0), None, max(j_min, 0.0)


def stiffness_variance(sigma2, n, a11, rho):
    """The least-squares variance of k, sigma^2 / (n a11 (1 - rho^2)), from
    n samples of position moment a11 and position-velocity correlation rho
    (None: b held, sigma^2 / (n a11))."""
    return sigma2 / (n * a11 * (1.0 if rho is None else 1.0 - rho * rho))


def fit_held_damping(prm, a, g, c, b, h0, n, dof, noise2, min_stiffness):
    """Before an axis's first accepted fit: the fit of k alone with b held
    at b (fit_k_alone), where the data fix k but not b. That is, the
    least-squares (k, b) fails the standard-error gate (sigma^2 / (n a11
    (1 - rho^2)) <= (max_k_err k)^2, sigma^2 its residual variance with
    n - dof degrees of freedom, at least noise2), adding b does not lower the
    cost significantly (n (J_k - J_kb) / sigma^2 below NESTED_CHI2, J_kb the
    cost's exact minimum c - g'A^-1 g), and k alone passes the gate
    (sigma_k^2 / (n a11), dof - 1). Decided on the exact least-squares
    solutions, whatever BFGS would do. Returns (fit or None, rejected): 1 if
    the fit of k alone was tried and rejected."""
    (a11, a12, a22), (g1, g2) = a, g
    det = a11 * a22 - a12 * a12
    if not (a11 >= prm[MIN_DP] ** 2 and det > 0.0 and n > dof):
        return None, 0
    max_k_err = prm[MAX_K_ERROR]
    ks = (a22 * g1 - a12 * g2) / det
    j_kb = max(c - (a22 * g1 * g1 - 2.0 * a12 * g1 * g2 + a11 * g2 * g2) / det, 0.0)
    sigma2 = max(j_kb * n / (n - dof), noise2)
    if sigma2 * a22 / (n * det) <= (max_k_err * ks) ** 2:
        return None, 0  # the fit of (k, b) can pass: it is the one to make
    alone = fit_k_alone(a, g, c, b, h0, min_stiffness)
    if alone is None:
        return None, 1
    if n * (alone[3] - j_kb) > NESTED_CHI2 * sigma2:
        return None, 0
    sigma2_k = max(alone[3] * n / (n - dof + 1.0), noise2)
    return (alone if sigma2_k / (n * a11) <= (max_k_err * alone[0][0]) ** 2 else None), 0


def fit_quadratic(prm, a, g, c, z0, h0, fresh, min_stiffness, gate=None, first=False):
    """BFGS with the Wolfe search (eqs. 19-22) on the least-squares cost of
    eq. (8) over the samples' differences to an anchor,
        J(z) = c - 2 g'z + z'A z,   A = [[a11, a12], [a12, a22]],
    the mean squared residual of r_i = dF_i - k dp_i - b dp'_i (c: the mean
    dF_i^2; g: the means of dF_i dp_i and dF_i dp'_i; A: those of the
    position and velocity differences), from z0 and B^-1 = h0 (B^0 = I in
    the scaled variables when `fresh` or when h0 is no longer a sensible
    start).

    Returns (fit, iterations, rejected): fit is None when the data cannot
    identify z (min_position_excitation, min_velocity_excitation,
    min_decorrelation) or the fit is rejected (k below min_stiffness or not
    finite: rejected 1), else (z, B^-1, rho, J(z)), rho the correlation of
    the position and velocity differences. gate = (n, dof, noise2,
    max_k_err), when given, is the caller's standard-error gate on the fit
    (below).

    `first` (no fit accepted yet on the axis): where the positions vary but
    the velocities do not vary apart from them, k alone is fitted with b held
    at z0's, and rho is None (fit_held_damping: where they vary apart only a
    little). A loop creeping into a soft surface moves as p' = alpha -
    gamma p, so F = k p + b p' + c fits any (k, b) with k - b gamma fixed: b
    is not identifiable, but with b held at b_0 the fit's k is off by
    (b - b_0) gamma only, small while the creep is slow; the first fit
    unlocks the schedule's gains, whose faster motion then identifies b."""
    a11, a12, a22 = a
    g1, g2 = g
    if a11 < prm[MIN_DP] ** 2:
        return None, 0, 0
    rho = a12 / math.sqrt(a11 * a22) if a22 > 0.0 else 1.0
    if a22 < prm[MIN_DV] ** 2 or 1.0 - rho * rho < prm[MIN_DECORRELATION]:
        if not first:
            return None, 0, 0
        alone = fit_k_alone(a, g, c, z0[1], h0, min_stiffness)
        return alone, 0, int(alone is None)
    if gate is not None:
        # The caller keeps the fit only if sigma2 / (n a11 (1 - rho^2)) <=
        # (max_k_err k)^2, sigma2 at least noise2 and J n / (n - dof). BFGS
        # ends within epsilon (relative) of the least-squares solution z*
        # (J* its cost): where z* fails that gate by a factor of 4 in
        # variance, no BFGS iterate would pass it, and none is run.
        n, dof, noise2, max_k_err = gate
        det = a11 * a22 - a12 * a12
        ks = (a22 * g1 - a12 * g2) / det
        j_star = c - (g1 * ks + (a11 * g2 - a12 * g1) / det * g2)
        sigma2 = max(noise2, j_star * n / (n - dof) if n > dof else 0.0)
        if stiffness_variance(sigma2, n, a11, rho) > 4.0 * (max_k_err * ks) ** 2:
            if ks < 0.5 * min_stiffness:
                return None, 0, 1  # as the fit, k below min_stiffness, would be
            if ks > 2.0 * min_stiffness:
                return None, 0, 0
    s1, s2 = math.sqrt(2.0 * a11), math.sqrt(2.0 * a22)  # unit-diagonal Hessian
    hi = tuple(h0)
    hu = (hi[0] * s1 * s1, hi[1] * s1 * s2, hi[2] * s2 * s2)
    tr = hu[0] + hu[2]
    if fresh or not (hu[0] > 0.0 and hu[0] * hu[2] - hu[1] * hu[1] > 0.0  # B^-1 > 0
                     and tr < 1e3 and (hu[0] * hu[2] - hu[1] ** 2) > 1e-3 * tr):
        hi = (1.0 / (s1 * s1), 0.0, 1.0 / (s2 * s2))  # B^0 = I, scaled
    # Stop when the scaled gradient is epsilon times its size at z = 0
    # (about 2 RMS(dF_i)), times the scaled Hessian's smallest eigenvalue
    # 1 - |rho|: then epsilon bounds the relative error of z.
    tol = 2.0 * prm[EPSILON] * math.sqrt(c) * (1.0 - abs(rho))
    # (J(z) - c and its gradient inlined: bfgs_minimize's arithmetic.)
    z, hi, it, j = bfgs_minimize_quadratic(a, g, z0, hi, prm[DELTA1], prm[DELTA2], tol,
                                           int(prm[MAX_ITERATIONS]), scale=(s1, s2))
    if not (z[0] >= min_stiffness and all(map(math.isfinite, z + hi))):
        return None, it, 1
    return (z, hi, rho, max(c + j, 0.0)), it, 0


def fit_axis(prm, a, g, c, z0, h0, fresh, min_stiffness, gate=None, first=False, held=None):
    """An axis's fit: with held = (n, dof, noise2), fit_held_damping's fit
    of k alone where it applies, else fit_quadratic's (the other arguments
    theirs). Returns (fit, iterations, rejected)."""
    rejected = 0
    if held is not None:
        fit, rejected = fit_held_damping(prm, a, g, c, z0[1], h0, *held, min_stiffness)
        if fit is not None:
            return fit, 0, rejected
    fit, iterations, also = fit_quadratic(prm, a, g, c, z0, h0, fresh, min_stiffness, gate,
                                          first)
    return fit, iterations, rejected + also


# -- the standard errors -------------------------------------------------------

def lag_one_inflation(k, b, s, lag):
    """Factors on the least-squares variances of k, b and the mean force for
    serially correlated residuals, from the data's own lag-one correlations.

    s = (s_ff, s_fp, s_fv, s_pp, s_pv, s_vv) are the sums of products of the
    deviations of F, p, p' from their means; lag = (l_ff, l_fp, l_fv, l_pp,
    l_pv, l_vv) the symmetrised lag-one sums l_xy = sum_t ((x_t - x_m)(y_{t-1}
    - y_m) + (y_t - y_m)(x_{t-1} - x_m)) / 2. The residual r = F - k p - b p'
    - c has lag-one correlation rho_r = w'L w / w'S w, w = (1, -k, -b); the
    regressor of k with p' partialled out, p - (s_pv / s_vv) p', has rho_p,
    and that of b, p' - (s_pv / s_pp) p, rho_v. For AR(1) residuals and
    regressors the variance of a slope grows by (1 + rho_r rho_x) / (1 -
    rho_r rho_x) and that of the mean by (1 + rho_r) / (1 - rho_r)
    (Bartlett's correction); each factor is at least 1 (white residuals: the
    iid variances), with the products of correlations capped at
    MAX_LAG_PRODUCT."""
    sff, sfp, sfv, spp, spv, svv = s
    lff, lfp, lfv, lpp, lpv, lvv = lag
    r0 = sff - 2.0 * (k * sfp + b * sfv) + k * k * spp + 2.0 * k * b * spv + b * b * svv
    if not (r0 > 0.0 and spp > 0.0 and svv > 0.0):
        return 1.0, 1.0, 1.0
    rho_r = (lff - 2.0 * (k * lfp + b * lfv) + k * k * lpp + 2.0 * k * b * lpv
             + b * b * lvv) / r0
    bp, bv = spv / svv, spv / spp
    xp0, xv0 = spp - bp * spv, svv - bv * spv
    rho_p = (lpp - 2.0 * bp * lpv + bp * bp * lvv) / xp0 if xp0 > 0.0 else 0.0
    rho_v = (lvv - 2.0 * bv * lpv + bv * bv * lpp) / xv0 if xv0 > 0.0 else 0.0
    # (Plain comparisons rather than min and max: this runs every sample.)
    rho_p = -1.0 if rho_p < -1.0 else (1.0 if rho_p > 1.0 else rho_p)
    rho_v = -1.0 if rho_v < -1.0 else (1.0 if rho_v > 1.0 else rho_v)
    cap = MAX_LAG_PRODUCT
    pk, pb, pm = rho_p * rho_r, rho_v * rho_r, rho_r
    pk, pb, pm = (cap if pk > cap else pk), (cap if pb > cap else pb), (cap if pm > cap else pm)
    fk, fb, fm = (1.0 + pk) / (1.0 - pk), (1.0 + pb) / (1.0 - pb), (1.0 + pm) / (1.0 - pm)
    return (fk if fk > 1.0 else 1.0), (fb if fb > 1.0 else 1.0), (fm if fm > 1.0 else 1.0)


def standard_errors(sigma2, n, a11, a12, a22, k, depth, v, anchor_samples,
                    inflation=(1.0, 1.0, 1.0)):
    """Least-squares standard errors of (k, b, p_e) for the fit of
    F = k p + b p' + c with residual variance sigma2, where n A, A = [[a11,
    a12], [a12, a22]], is the sum of the outer products of the position and
    velocity differences to the anchor, and the anchor (depth p - p_e,
    velocity v) is the mean of anchor_samples samples. (k, b) have
    covariance sigma2 (n A)^-1; p_e = p - (F - b p') / k (eq. 9) at the anchor
    moves with its F (sigma2 / anchor_samples; about the means uncorrelated
    with the slopes), with k (by depth / k) and with b (by v / k).
    inflation = (f_k, f_b, f_m) multiplies the variances of k, b and the
    anchor's F (lag_one_inflation; their covariance by sqrt(f_k f_b))."""
    det = a11 * a22 - a12 * a12
    if not (n > 0 and det > 0 and k > 0):
        return math.nan, math.nan, math.nan
    s = sigma2 / (n * det)
    fk, fb, fm = inflation
    vk, vkb, vb = s * a22 * fk, -s * a12 * math.sqrt(fk * fb), s * a11 * fb
    gk, gb = depth / k, v / k
    vpe = (sigma2 * fm / (anchor_samples * k * k) + gk * gk * vk + 2.0 * gk * gb * vkb
           + gb * gb * vb)
    return math.sqrt(vk), math.sqrt(vb), math.sqrt(max(vpe, 0.0))


def held_damping_standard_errors(sigma2, n, a11, k, depth, anchor_samples,
                                 inflation=(1.0, 1.0, 1.0)):
    """standard_errors of a fit of k alone, b held (not identified: NaN):
    k has variance sigma2 / (n a11), p_e (eq. 9) that of its F and of k;
    inflation = (f_k, f_b, f_m) as in standard_errors (f_b unused)."""
    if not (n > 0 and a11 > 0 and k > 0):
        return math.nan, math.nan, math.nan
    vk = sigma2 / (n * a11) * inflation[0]
    gk = depth / k
    return math.sqrt(vk), math.nan, math.sqrt(
        sigma2 * inflation[2] / (anchor_samples * k * k) + gk * gk * vk)


def fit_standard_errors(fit, sigma2, n, a, k, depth, v, anchor_samples,
                        inflation=(1.0, 1.0, 1.0)):
    """The standard errors of a fit (fit_quadratic's): standard_errors, or
    held_damping_standard_errors for a fit of k alone."""
    a11, a12, a22 = a
    if fit[2] is not None:
        return standard_errors(sigma2, n, a11, a12, a22, k, depth, v, anchor_samples,
                               inflation)
    return held_damping_standard_errors(sigma2, n, a11, k, depth, anchor_samples, inflation)


# -- the paper-literal mode ----------------------------------------------------

def literal_update(prm, est, h, f, p, v, touching, min_stiffness):
    """Algorithm 1 as printed, per touching axis: BFGS (eqs. 19-22) on the
    cost of eq. (8) at the newest sample alone, its gradient eq. (11), with
    p_e moved by eq. (9) after every step (lines 6-7) and B^-1 carried in
    physical units. Writes est's k, b, p_e and has_estimate and h; returns
    (BFGS iterations, fits rejected: k below min_stiffness or not finite)."""
    delta1, delta2, eps = prm[DELTA1], prm[DELTA2], prm[EPSILON]
    max_it = int(prm[MAX_ITERATIONS])
    total = rejected = 0
    for i in range(3):
        if not touching[i]:
            continue
        fi, pi, vi = f[i], p[i], v[i]
        pe = [est[PE_X + i]]

        def cost_at(p_e, fi=fi, pi=pi, vi=vi):
            dp = pi - p_e

            def cost(z):  # eq. (8) and its gradient, eq. (11)
                r = fi - z[0] * dp - z[1] * vi
                return r * r, (-2.0 * r * dp, -2.0 * r * vi)
            return cost

        def recost(z, fi=fi, pi=pi, vi=vi, pe=pe):  # Algorithm 1, lines 6-7
            if z[0] >= min_stiffness:
                pe[0] = surface_from_force(pi, vi, fi, z[0], z[1])  # eq. (9)
            return cost_at(pe[0])

        hi = tuple(h[3 * i:3 * i + 3])
        z, hi, it = bfgs_minimize(cost_at(pe[0]), (est[K_X + i], est[B_X + i]), hi,
                                  delta1, delta2, eps, max_it, recost=recost)
        total += it
        if not (z[0] >= min_stiffness and all(map(math.isfinite, z + hi))):
            rejected += 1
            continue
        est[K_X + i], est[B_X + i], est[PE_X + i] = z[0], z[1], pe[0]
        est[HAS_X + i] = 1.0
        h[3 * i:3 * i + 3] = hi
    return total, rejected


# -- the windowed mode ---------------------------------------------------------

def window_masks(w):
    """For a window of w samples, newest last: row c of the first table
    marks which differences to the newest sample belong to the last c
    samples, row c of the second which samples of the window are the last
    c (c = 0 ... w)."""
    counts = np.arange(w + 1)[:, None]
    return (np.arange(1 - w, 0)[None, :] >= 1 - counts,
            np.arange(1 - w, 1)[None, :] >= 1 - counts)


def shift_window(window, sample):
    """The window (9 rows F_xyz, p_xyz, p'_xyz by w samples, newest last)
    with the oldest sample dropped and `sample` (9: F, p, p') appended."""
    new = np.empty(window.shape)
    new[:, :-1] = window[:, 1:]
    new[:, -1] = sample
    return new


def window_moments(window, contact_samples, anchor_mean, masks):
    """The windowed cost's moments: the differences of each row's contact
    samples (each axis's last contact_samples[i]) to the anchor, the newest
    sample (eq. 9's p_e eliminated there) or, with anchor_mean, the window's
    means (the least-squares fit with an intercept), and their Gram matrix.
    masks: window_masks(w). Returns (anchor (9), Gram matrix (9 x 9 lists))."""
    full = min(contact_samples) >= window.shape[1]
    rows = [int(c) for c in contact_samples] * 3  # each row's count of contact samples
    if anchor_mean:  # anchor = mean: differences to the window's means
        if full:
            anchor = window.mean(axis=1)
            d = window - anchor[:, None]
        else:  # each axis's contact samples only
            valid = masks[1][rows]
            anchor = (window * valid).sum(axis=1) / np.maximum(rows, 1)
            d = (window - anchor[:, None]) * valid
    else:
        anchor = window[:, -1]
        d = window[:, :-1] - window[:, -1:]  # differences to the newest sample N
        if not full:  # keep each axis's contact samples only
            d *= masks[0][rows]
    # (One BLAS call for the Gram matrix of the rows [dF_xyz, dp_xyz, dp'_xyz].)
    return anchor, (d @ d.T).tolist()


def windowed_update(prm, est, h, cnt, window, touching, masks, min_stiffness):
    """Eq. (8) averaged over the last contact samples of the window (already
    holding this sample), p_e eliminated by eq. (9) at the anchor:
        r_i = (F_i - F_a) - k (p_i - p_a) - b (p'_i - p'_a),  J(z) = mean_i r_i^2,
    minimised by fit_quadratic from the last estimate; a fit is published
    only while its standard error of k is at most max_stiffness_error k (the
    residual noise the fit's own, with n - 2 degrees of freedom, n - 1 with b
    held, and at least force_noise_std), then p_e from eq. (9) at the anchor.
    Updates the window's contact-sample counts in cnt, est, h and cnt's fits
    and rejections; returns the BFGS iterations."""
    w = window.shape[1]
    contact_samples = cnt[CONTACT_SAMPLES_X:CONTACT_SAMPLES_X + 3]
    for i in range(3):  # per axis, how many of the newest samples are contact data
        contact_samples[i] = float(min(int(contact_samples[i]) + 1, w)) \
            if touching[i] else 0.0
    cnt[CONTACT_SAMPLES_X:CONTACT_SAMPLES_X + 3] = contact_samples
    if max(contact_samples) < 3:
        return 0
    anchor_mean = prm[ANCHOR_MEAN] > 0.5
    anchor, gram = window_moments(window, contact_samples, anchor_mean, masks)
    fa, pa, va = anchor[F_ROW:F_ROW + 3], anchor[P_ROW:P_ROW + 3], anchor[V_ROW:V_ROW + 3]
    noise2, max_k_err = prm[NOISE_STD] ** 2, prm[MAX_K_ERROR]
    total = 0
    for i in range(3):
        n = contact_samples[i] - 1.0
        if n < 2.0:
            continue  # fewer than three contact samples: nothing to fit yet
        fi, pi, vi = gram[F_ROW + i], gram[P_ROW + i], gram[V_ROW + i]
        c, g = fi[F_ROW + i] / n, (fi[P_ROW + i] / n, fi[V_ROW + i] / n)
        a = (pi[P_ROW + i] / n, pi[V_ROW + i] / n, vi[V_ROW + i] / n)
        first = est[HAS_X + i] == 0.0
        fit, it, rejected = fit_axis(prm, a, g, c, (est[K_X + i], est[B_X + i]),
                                     h[3 * i:3 * i + 3], cnt[FITS] == 0.0, min_stiffness,
                                     (n, 2.0, noise2, max_k_err), first,
                                     (n, 2.0, noise2) if first else None)
        cnt[REJECTED] += rejected
        total += it
        if fit is None:
            continue  # nothing to identify z from, or a fit rejected: hold
        z, hi, rho, j_min = fit
        dof = 2.0 if rho is not None else 1.0
        sigma2 = max(j_min * n / (n - dof) if n > dof else 0.0, noise2)
        if stiffness_variance(sigma2, n, a[0], rho) > (max_k_err * z[0]) ** 2:
            continue
        est[K_X + i], est[B_X + i] = z
        est[PE_X + i] = surface_from_force(pa[i], va[i], fa[i], z[0], z[1])  # eq. (9)
        est[HAS_X + i] = 1.0
        # (No residual degrees of freedom and no stated noise: unknown.)
        anchored = n + 1.0 if anchor_mean else 1.0
        sigma2 = sigma2 if n > dof or noise2 > 0.0 else math.nan
        est[K_STD_X + i], est[B_STD_X + i], est[PE_STD_X + i] = fit_standard_errors(
            fit, sigma2, n, a, z[0], pa[i] - est[PE_X + i], va[i], anchored)
        h[3 * i:3 * i + 3] = hi
        cnt[FITS] += 1.0
    return total


# -- the cumulative mode -------------------------------------------------------

def change_test(stats, k, b, pe, f, p, v, noise2, change_samples, change_threshold):
    """The change test before a sample of one axis enters its statistics
    (STATISTICS): the sample's residual under the published estimate,
    e = F - k (p - p_e) - b p' (eq. 8's), standardised by its predictive
    variance sigma^2 (1 + 1/n + d'(n A)^-1 d) (sigma^2 the last fit's
    residual variance, at least noise2; d the sample's distance from the
    means, its leverage), its square added to the running sum; once the sum
    holds change_samples squares it is compared with change_threshold (a
    chi-square quantile) and starts afresh. Runs only once the residual
    variance has MIN_TEST_DOF degrees of freedom, and not while a restart
    awaits its first gated fit (the caller runs it only on an axis with an
    estimate). Returns (test_sum, test_count, changed)."""
    n, mp, mv = stats[_N], stats[_MEAN_P], stats[_MEAN_V]
    test_sum, test_count = stats[_TEST_SUM], stats[_TEST_COUNT]
    res_var = stats[_RESIDUAL_VARIANCE]
    if not (res_var >= 0.0 and n >= 3.0 + MIN_TEST_DOF):
        return test_sum, test_count, False
    spp, spv, svv = stats[_S_PP:_S_PP + 3]
    d1, d2 = p - mp, v - mv
    det = spp * svv - spv * spv
    var = max(res_var, noise2) * (
        1.0 + 1.0 / n + (svv * d1 * d1 - 2.0 * spv * d1 * d2 + spp * d2 * d2)
        / det) if det > 0.0 else 0.0
    e = f - k * (p - pe) - b * v
    if var > 0.0:
        test_sum += e * e / var
        test_count += 1.0
    changed = False
    if test_count >= change_samples:
        changed = test_sum > change_threshold
        test_sum = test_count = 0.0
    return test_sum, test_count, changed


def restarted(stats):
    """An axis's statistics emptied by a detected change: no samples, the
    residual variance AWAITING_FIT, the previous sample kept."""
    return ([0.0] * _TEST_SUM + [stats[_TEST_SUM], stats[_TEST_COUNT], AWAITING_FIT]
            + list(stats[LAST_F:_L_FF]) + [0.0] * (STATISTICS_SIZE - _L_FF))


def add_sample(stats, f, p, v):
    """An axis's statistics (STATISTICS) with the sample (F, p, p') added:
    Welford's update of the count, the means and the sums of products of the
    deviations (O(1) per sample), and the lag-one sums about the current
    means. Returns the new statistics."""
    (n, mf, mp, mv, sff, sfp, sfv, spp, spv, svv, test_sum, test_count,
     res_var, lf, lp, lv, lff, lfp, lfv, lpp, lpv, lvv) = stats
    n += 1.0
    df, dp, dv = f - mf, p - mp, v - mv
    mf, mp, mv = mf + df / n, mp + dp / n, mv + dv / n
    ef, ep, ev = f - mf, p - mp, v - mv
    sff += df * ef
    sfp += df * ep
    sfv += df * ev
    spp += dp * ep
    spv += dp * ev
    svv += dv * ev
    if n > 1.0:  # the lag-one sums, about the current means
        lf, lp, lv = lf - mf, lp - mp, lv - mv
        lff += ef * lf
        lfp += 0.5 * (ef * lp + ep * lf)
        lfv += 0.5 * (ef * lv + ev * lf)
        lpp += ep * lp
        lpv += 0.5 * (ep * lv + ev * lp)
        lvv += ev * lv
    return [n, mf, mp, mv, sff, sfp, sfv, spp, spv, svv, test_sum, test_count, res_var,
            f, p, v, lff, lfp, lfv, lpp, lpv, lvv]


def cumulative_update(prm, est, h, cnt, stats, f, p, v, touching, min_stiffness):
    """Eq. (8) over every contact sample since the first contact (or since
    the last restart; a contact lost and found again keeps them): the
    least-squares cost of F = k p + b p' + c,
        J(z) = mean_i (F_i - F_m - k (p_i - p_m) - b (p'_i - p'_m))^2,
    (means m over the samples) from each axis's running statistics
    (add_sample), minimised by fit_quadratic from the last estimate; p_e from
    eq. (9) at the means. Before a sample enters, change_test; a change
    empties the statistics (restarted) and counts a restart. The first fit
    waits until k is pinned down to max_stiffness_error, judged with the
    stated noise or else with a residual variance of MIN_GATE_DOF degrees of
    freedom at least (from fewer, three noisy samples fit exactly and look
    certain); so does the first after a restart, which holds less data than
    the estimate it would replace. Once accepted, every fit is published: it
    holds all the data the earlier ones held, and more. Serially correlated
    residuals (the loop feeds the sensor's noise and bias walk back into the
    regressors) hold fewer independent samples than n: the variances grow by
    their lag-one factors (lag_one_inflation).

    Updates est, h, cnt and stats in place (the layouts of the module's
    docstring); returns the BFGS iterations. systems/_native/cumulative.c's
    update is this function compiled, bit for bit."""
    noise2, max_k_err = prm[NOISE_STD] ** 2, prm[MAX_K_ERROR]
    change_samples, change_threshold = prm[CHANGE_SAMPLES], prm[CHANGE_THRESHOLD]
    total = 0
    for i in range(3):
        o = STATISTICS_SIZE * i
        if not touching[i]:
            # Contact lost: the statistics stay (the surface is the one they
            # describe until the change test says otherwise).
            cnt[CONTACT_SAMPLES_X + i] = 0.0
            continue
        has = est[HAS_X + i] > 0.0
        axis = stats[o:o + STATISTICS_SIZE]
        res_var = axis[_RESIDUAL_VARIANCE]
        if has:
            test_sum, test_count, changed = change_test(
                axis, est[K_X + i], est[B_X + i], est[PE_X + i], f[i], p[i], v[i], noise2,
                change_samples, change_threshold)
            axis[_TEST_SUM], axis[_TEST_COUNT] = test_sum, test_count
            if changed:
                axis = restarted(axis)
                res_var = AWAITING_FIT
                cnt[RESTARTS] += 1.0
        axis = add_sample(axis, f[i], p[i], v[i])
        stats[o:o + STATISTICS_SIZE] = axis
        n, mf, mp, mv, sff, sfp, sfv, spp, spv, svv = axis[:_TEST_SUM]
        cnt[CONTACT_SAMPLES_X + i] = n
        if n < 3.0:
            continue  # fewer than three contact samples: nothing to fit yet
        c, g, a = sff / n, (sfp / n, sfv / n), (spp / n, spv / n, svv / n)
        fit, it, rejected = fit_axis(
            prm, a, g, c, (est[K_X + i], est[B_X + i]), h[3 * i:3 * i + 3], not has,
            min_stiffness, None if has or noise2 == 0.0 else (n, 3.0, noise2, max_k_err),
            not has, (n, 3.0, noise2)
            if not has and (noise2 > 0.0 or n >= 3.0 + MIN_GATE_DOF) else None)
        cnt[REJECTED] += rejected
        total += it
        if fit is None:
            continue  # nothing to identify z from, or a fit rejected: hold
        z, hi, rho, j_min = fit
        # The residual variance with n - 3 degrees of freedom (k, b, c; n - 2
        # with b held); with none left, only the stated noise (NaN: unknown).
        dof = 3.0 if rho is not None else 2.0
        residual = j_min * n / (n - dof) if n > dof else math.nan
        sigma2 = max(residual, noise2) if n > dof else (noise2 or math.nan)
        if (not has or res_var < 0.0) and (
                (noise2 == 0.0 and n < 3.0 + MIN_GATE_DOF)
                or stiffness_variance(sigma2, n, a[0], rho) > (max_k_err * z[0]) ** 2):
            continue
        est[K_X + i], est[B_X + i] = z
        est[PE_X + i] = surface_from_force(mp, mv, mf, z[0], z[1])  # eq. (9)
        est[HAS_X + i] = 1.0
        inflation = lag_one_inflation(z[0], z[1], (sff, sfp, sfv, spp, spv, svv),
                                      tuple(axis[_L_FF:_L_FF + 6]))
        est[K_STD_X + i], est[B_STD_X + i], est[PE_STD_X + i] = fit_standard_errors(
            fit, sigma2, n, a, z[0], mp - est[PE_X + i], mv, n, inflation)
        stats[o + _RESIDUAL_VARIANCE] = residual if n > dof else 0.0
        h[3 * i:3 * i + 3] = hi
        cnt[FITS] += 1.0
    return total


# -- the peers' covariances ----------------------------------------------------

# A symmetric 3x3 per axis stored as its upper triangle (the recursive least
# squares' and the Kalman filter's covariances).
SYM3_ENTRIES = ("p11", "p12", "p13", "p22", "p23", "p33")


def sym3_is_positive_definite(a, eps=1e-13):
    """A symmetric 3x3 given as (a11, a12, a13, a22, a23, a33) is positive
    definite, with its correlation matrix's leading minors above eps (so a
    matrix on the edge of rounding to singular counts as not definite)."""
    a11, a12, a13, a22, a23, a33 = a
    if not (a11 > 0.0 and a22 > 0.0 and a33 > 0.0):
        return False
    s1, s2, s3 = 1.0 / math.sqrt(a11), 1.0 / math.sqrt(a22), 1.0 / math.sqrt(a33)
    r12, r13, r23 = a12 * s1 * s2, a13 * s1 * s3, a23 * s2 * s3
    m2 = 1.0 - r12 * r12
    det = m2 - r13 * r13 - r23 * r23 + 2.0 * r12 * r13 * r23
    return m2 > eps and det > eps


def sym3_matrices(values):
    """The 3x3 matrices of a state vector of (a11, a12, a13, a22, a23, a33)
    per axis (for tests and logging)."""
    out = []
    for a11, a12, a13, a22, a23, a33 in np.asarray(values, float).reshape(-1, 6):
        out.append(np.array([[a11, a12, a13], [a12, a22, a23], [a13, a23, a33]]))
    return out

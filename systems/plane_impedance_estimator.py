"""An estimator for a contact on one plane of unknown orientation: its unit
normal n, and along it the paper's Kelvin-Voigt k, b and the plane's offset
(k_e = k n n', b_e = b n n'), online, with friction in the plane
(docs/design.md, "A tilted plane").

Two relations hold whatever the friction coefficient:

* Coplanarity. The reading is F = -F_n n + (friction along the tangential
  velocity), so n, F and v are coplanar: n.(F x v) = 0 at every moving
  contact sample; a sample gives the row u = (F x v) / (|F| |v|) (while
  sliding along t, u is along n x t).
* The contact points lie on the plane. The normal law divided by k,
  -n.F = k n.(p0 - p) - b n.v, reads n.q = n.p0 for q = p + alpha F +
  beta v, alpha = -1 / k, beta = b / k (the friction is tangential and
  drops out of n.F).

The normal minimises

    J(n, alpha, beta) = sum_i (n.(q_i - q_mean))^2 + l^2 sum_i (n.u_i)^2,   |n| = 1

(l = min_slide), by Gauss-Newton on the two tilts of n and (alpha, beta),
from the last fit, every sample. Along the published normal the 1-D law
F_n = -n.F = k x + b x' + c, x = -n.p, is fitted as the paper's estimator
fits it in its cumulative mode (systems/impedance_fit.py: BFGS with the
Wolfe search on the least-squares cost, the gate and the standard errors):
its statistics are the second moments of [F, p, v] over the contact samples
projected on the normal, so a new normal re-projects all the data at once.
Everything is a function of those moments and of the sum of u u': O(1) per
sample.

A convex contact approximation (Drake's SAP) adds about mu (k dt + b) s to
the normal force of a slipping contact (dt the plant's step), s = |v - (n.v) n|
the slip speed. Once the geometric normal is accepted both fits take s as
one more regressor, partialled out of the moments (its sums with [F, p, v]),
and the plane's offset is the law's at s = 0. s is not linear in n: each
sample's is taken along the normal published when it comes, the impact's
samples' (the first IMPACT_TIME of contact) along the geometric normal once
accepted, since along the reading's direction, up to the friction cone off,
theirs would carry the impact's normal velocity. With forgetting only the
k, b fit takes s: over the last tau the slip varies only as the slide
starts or stops, together with the contact points' motion along the slide,
whose tilt information the plane fit would lose with it. A bias c of the
reading turns the coplanarity rows alike and does not average out:
force_bias_std states its size per axis, and surface_normal_std counts the
tilt it gives (docs/design.md, "The normal's standard error and b on the
UR10").

With forgetting_time tau > 0 the moments and the sum of u u' are weighted
exponentially, each sample by lambda^age, lambda = exp(-period / tau), so
that the fit follows a surface whose normal turns (a curved one) over the
last tau or so: a plane fitted to the contact points of the last tau
(docs/design.md, "A curved surface"). tau = 0 weighs the whole contact
equally (one plane).

With hold_plane (a surface stated to be flat) the plane is held from the
first sample at which the geometric normal is accepted with an estimate
and its angular standard error is at most hold_normal_std (until then the
moments are not forgotten: the whole contact, the press's impact among it,
fixes the plane, k and b, and forgetting_time applies from the hold on):
its normal n and offset c = n.p0 no longer move, and k and b are fitted
along it with the surface's position known, F_n = k X + b X', X = c - n.p
the penetration (no intercept: a stiffer patch and a raised surface are no
longer the same data). The fit's moments about X = 0 follow from the same
weighted means and central moments, E[X X] = M2_XX / W + mean(X)^2. With
change_test the held fit is restarted where its residuals say k or b
changed (a boundary): before a sample enters, its residual under the
published estimate, e = F_n - k X - b X', standardised by the residual
variance (at least force_noise_std^2) times 1 + its leverage X^2 / (W
E[X X]), is squared into a running sum; once the sum holds change_samples
squares, a sum above the chi-square quantile at change_false_alarm empties
the moments, and the first fit after it waits for the standard-error gate
(max_stiffness_error), as the cumulative mode's does. The held fit keeps
b >= 0 (a passive surface): where the window spans a change of k the
penetration's rate is nearly constant and stands in for the intercept the
hold removed, and a fit of (k, b) can trade k for a negative b; such a fit
is refitted with k alone at b = 0. The held fit does not
take the slip speed: at a steady scan speed s is nearly constant, and with
it as a regressor the fit would have its intercept back (the held offset is
the law's at s = 0, taken before the hold; on the point mass the slip adds
nothing to the normal force).
"""

import math

import numpy as np

from systems.bfgs_estimator_base import BfgsEstimatorBase
from systems.impedance_fit import (AWAITING_FIT, B_STD_X, B_X, CHANGE_SAMPLES,
                                   CHANGE_THRESHOLD, CONTACT_SAMPLES_X, FITS, HAS_X, ITERATIONS,
                                   K_STD_X, K_X, LOWPASS, MAX_K_ERROR, MIN_GATE_DOF, NOISE_STD,
                                   PE_STD_X, PE_X, PFD_X, REJECTED, RESTARTS,
                                   fit_k_alone, fit_quadratic, fit_standard_errors, standard_errors,
                                   stiffness_variance, surface_from_force)

# The plane state group: the contact samples' count, the means of
# x = [F (3), p (3), v (3)] and the sums of products of their deviations
# (Welford, 9 x 9), the moving samples' count and the sum of their u u'
# (3 x 3), the published normal (3), its angular standard error, 1.0 once
# the geometric normal is accepted, the plane fit's alpha, beta, normal.
_N, _MEAN, _M2 = 0, slice(1, 10), slice(10, 91)
_NU, _CU = 91, slice(92, 101)
_NORMAL, _NORMAL_STD, _HAS_NORMAL = slice(101, 104), 104, 105
_ALPHA, _BETA, _FIT = 106, 107, slice(108, 111)
# The slip speed s = |v - (n.v) n| (n the published normal): the sums of s,
# s [F, p, v] and s^2; the sum of u v' / (|F| |v|) over the coplanarity rows
# (3 x 3); the contact samples' count.
_S_SUM, _S_Y, _S_SQ, _W = 111, slice(112, 121), 121, slice(122, 131)
_COUNT = 131
# 1.0 once the plane is held and its held offset n.p0; the change test's
# running sum and count and the held fit's residual variance (AWAITING_FIT
# after a restart); the mean contact position at the hold and the held
# offset's standard error; from _IMPACT on, the [F, p, v] of the impact's
# samples (the first IMPACT_TIME of contact), whose s waits for the
# geometric normal.
_HELD, _HELD_OFFSET, _TEST_SUM, _TEST_COUNT, _RESIDUAL_VARIANCE = range(132, 137)
_HELD_POINT, _HELD_OFFSET_STD = slice(137, 140), 140
_IMPACT = 141
# The impact (s): the normal velocity is large, and s along a normal off by
# e is off by about e |n.v|, so that along the reading's direction (the
# normal published until the geometric one, off by up to the friction cone's
# angle) it would carry the normal velocity.
IMPACT_TIME = 0.1
# Gauss-Newton steps of the plane fit per sample (it starts from the last).
GAUSS_NEWTON_STEPS = 5
# surface_normal_std before the geometric normal (rad): no bound. The
# reading's direction is within the friction cone, whose angle is not known.
NO_BOUND = math.pi / 2


def tangent_basis(normal):
    """Two unit vectors (the columns of a 3 x 2 array) completing the unit
    `normal` to a right-handed orthonormal frame (cross products written out:
    numpy's cross costs more than the arithmetic at three entries)."""
    x, y, z = (float(c) for c in normal)
    if abs(x) < 0.9:  # e1 = n x [1, 0, 0]
        e1 = (0.0, z, -y)
    else:  # e1 = n x [0, 1, 0]
        e1 = (-z, 0.0, x)
    size = math.sqrt(e1[0] ** 2 + e1[1] ** 2 + e1[2] ** 2)
    a, b, c = e1[0] / size, e1[1] / size, e1[2] / size
    return np.array([[a, y * c - z * b], [b, z * a - x * c], [c, x * b - y * a]])


def angular_standard_error(hessian, sigma2):
    """The standard error (rad) of the normal's direction from the
    Gauss-Newton normal matrix `hessian` of (two tilts, alpha, beta) and the
    residual variance sigma2: sqrt(sigma2 trace((H^-1) on the tilts)). inf
    while H is singular (the data leave a tilt free)."""
    scale = np.sqrt(np.maximum(np.diag(hessian), 0.0))
    if not np.all(scale > 0.0):
        return math.inf
    scaled = hessian / np.outer(scale, scale)
    if np.linalg.eigvalsh(scaled)[0] < 1e-10:
        return math.inf
    covariance = np.linalg.inv(scaled) / np.outer(scale, scale)
    return math.sqrt(max(sigma2, 0.0) * (covariance[0, 0] + covariance[1, 1]))


class PlaneImpedanceEstimator(BfgsEstimatorBase):
    """The plane's normal, and k, b and its offset along it (the module's
    method).

    .. pydrake_system::

        name: PlaneImpedanceEstimator
        input_ports:
        - measured_force
        - contact
        - measured_state
        - desired_force
        output_ports:
        - estimate
        - stiffness
        - damping
        - surface_position
        - virtual_desired_position
        - has_estimate
        - stiffness_std
        - damping_std
        - surface_position_std
        - estimate_std
        - estimate_started
        - surface_normal
        - surface_normal_std
        - has_surface_normal
        - estimate_position
        - has_held_plane

    Input ports as ImpedanceEstimatorBase's; measured_force is the force the
    tool exerts on the surface (into it), desired_force's norm is the
    desired normal force.

    Output ports, the base's read for a plane:
      stiffness, damping (3 each): k and b of the normal law on every entry
        (k_e = k n n', b_e = b n n'); their standard errors likewise.
      surface_position (3): the point of the estimated plane nearest the
        newest contact position (world); surface_position_std (3): the
        standard error of the plane's offset n.p0 on every entry (a held
        plane's at the fit's mean contact position, _fit_held).
      virtual_desired_position (3): p_fd = surface_position - n |F_d| / k,
        where the normal law gives |F_d| at rest.
      has_estimate, estimate_started (3): as the base's, equal on all axes.
      surface_normal (3): the unit normal n (world, out of the surface):
        initial_normal before contact; then the direction of the mean reading,
        -mean(F) / |mean(F)|, which is within the friction cone (atan mu) of
        n; the geometric estimate once its angular standard error is at most
        max_normal_std.
      surface_normal_std (1): the geometric estimate's angular standard error
        (rad, angular_standard_error: the Gauss-Newton covariance of the two
        tilts, and in quadrature the tilt force_bias_std gives); NO_BOUND
        (pi / 2) until the geometric normal is accepted.
      has_surface_normal (1): 1.0 once the geometric normal is accepted (when
        alpha < 0, the contact points have spread at least min_slide, RMS,
        in the tangent plane and the standard error is at most
        max_normal_std), then every fit is published.
      estimate_position (3): the weighted mean position of the contact
        samples in the moments (world), where the estimate applies: with
        forgetting it trails the probe, after a restart it is the mean of
        the samples since.
      has_held_plane (1): 1.0 once the plane is held (hold_plane).

    With lowpass_cutoff_hz (BfgsEstimatorBase's) the position and velocity
    pass through the sensor's first-order low-pass before they enter the
    statistics, as the reading did (the filter runs in free motion too).
    Every finite contact sample enters (no stale or outlier test), and a
    lost contact keeps the moments.

    Parameters: BfgsEstimatorBase's (the fit is the cumulative mode's, its
    change test not run: one plane); the constructor's beyond them (not in
    the Context): initial_normal; min_slide_speed (m/s), the
    speed from which a sample gives a coplanarity row; min_slide (m), the
    spread of the contact points needed, and the weight l of the rows;
    max_normal_std (rad); forgetting_time (s): the time constant tau of the
    moments' exponential forgetting (0: none). With it the counts are the
    weights' sums (at most 1 / (1 - lambda), about tau / period);
    force_bias_std (N, per axis): the reading's bias, which turns every
    coplanarity row alike, its tilt added to surface_normal_std (0: none);
    hold_plane, hold_normal_std (rad; 0: max_normal_std), change_test (the
    module's; the test's change_samples and change_false_alarm are
    BfgsEstimatorBase's).

    Discrete state groups: BfgsEstimatorBase's (of which the plane uses the
    inverse Hessian's x entries, the counters, their contact samples' x
    entry holding the moments' count, and the low-pass), and 7, the plane
    statistics (_IMPACT + 9 impact_samples entries: the moments of [F, p, v],
    the coplanarity rows, the published normal, its standard error and
    whether it is accepted, the fit's alpha, beta and normal, the slip
    speed's sums, the held plane and its change test, and the impact's
    samples).
    """

    def __init__(self, period, z0, initial_normal=(0.0, 0.0, 1.0), min_slide_speed=1e-3,
                 min_slide=5e-4, max_normal_std=math.radians(0.2), forgetting_time=0.0,
                 force_bias_std=0.0, hold_plane=False, change_test=False, hold_normal_std=0.0,
                 **bfgs):
        bfgs.pop("mode", None)  # (the cumulative fit, whatever the mode)
        bfgs.pop("window", None)
        super().__init__(period, z0, **bfgs)
        if not forgetting_time >= 0:
            raise ValueError("forgetting_time must be >= 0")
        if not force_bias_std >= 0:
            raise ValueError("force_bias_std must be >= 0")
        self.force_bias_std = float(force_bias_std)
        # Each sample's weight decays by lambda per period (1.0: none).
        self.forgetting = math.exp(-period / forgetting_time) if forgetting_time > 0 else 1.0
        n0 = np.asarray(initial_normal, float)
        if not (n0.shape == (3,) and np.linalg.norm(n0) > 0):
            raise ValueError("initial_normal must be a nonzero 3-vector")
        if not (min_slide_speed > 0 and min_slide > 0 and max_normal_std > 0):
            raise ValueError("min_slide_speed, min_slide and max_normal_std must be > 0")
        self.min_slide_speed, self.min_slide = float(min_slide_speed), float(min_slide)
        self.max_normal_std = float(max_normal_std)
        if change_test and not hold_plane:
            raise ValueError("change_test needs hold_plane")
        self.hold_plane, self.change_test = bool(hold_plane), bool(change_test)
        if not hold_normal_std >= 0:
            raise ValueError("hold_normal_std must be >= 0 (0: max_normal_std)")
        self.hold_normal_std = float(hold_normal_std or max_normal_std)
        # The impact's samples, whose slip speed waits for the geometric normal.
        self.impact_samples = max(1, math.ceil(IMPACT_TIME / period - 1e-9))
        plane = np.zeros(_IMPACT + 9 * self.impact_samples)
        plane[_NORMAL] = n0 / np.linalg.norm(n0)
        plane[_NORMAL_STD] = NO_BOUND
        plane[_ALPHA], plane[_BETA] = -1.0 / z0[0], z0[1] / z0[0]
        plane_index = self.DeclareDiscreteState(plane)
        self._plane = int(plane_index)
        deps = {self.discrete_state_ticket(plane_index)}
        self.DeclareVectorOutputPort(
            "surface_normal", 3, lambda c, o: o.set_value(
                c.get_discrete_state(self._plane).value()[_NORMAL]), prerequisites_of_calc=deps)
        self.DeclareVectorOutputPort(
            "surface_normal_std", 1, lambda c, o: o.SetAtIndex(
                0, c.get_discrete_state(self._plane).value()[_NORMAL_STD]),
            prerequisites_of_calc=deps)
        self.DeclareVectorOutputPort(
            "has_surface_normal", 1, lambda c, o: o.SetAtIndex(
                0, c.get_discrete_state(self._plane).value()[_HAS_NORMAL]),
            prerequisites_of_calc=deps)
        self.DeclareVectorOutputPort(
            "estimate_position", 3, lambda c, o: o.set_value(
                c.get_discrete_state(self._plane).value()[_MEAN][3:6]),
            prerequisites_of_calc=deps)
        self.DeclareVectorOutputPort(
            "has_held_plane", 1, lambda c, o: o.SetAtIndex(
                0, c.get_discrete_state(self._plane).value()[_HELD]),
            prerequisites_of_calc=deps)

    def _free_motion(self, context, discrete_state):
        self._filter_free_motion(context, discrete_state)

    def _contact_update(self, discrete_state, prm, est, started, cnt, f, x, fd):
        if prm[LOWPASS] > 0.0:
            # The reading went through the sensor's low-pass: so do [p, p'], so
            # that the plane's relations (linear in F, p, v) hold between them.
            x = self._lowpass(discrete_state, prm[LOWPASS], x)
        plane = discrete_state.value(self._plane).copy()
        h = discrete_state.value(self._inverse_hessian).tolist()
        y = np.array(f + x)  # [F, p, v]
        held = plane[_HELD] > 0.5
        if held and self.change_test and est[HAS_X] > 0.0 and self._changed(prm, plane, est, y):
            plane[_N], plane[_MEAN], plane[_M2] = 0.0, 0.0, 0.0
            plane[_S_SUM], plane[_S_Y], plane[_S_SQ] = 0.0, 0.0, 0.0
            plane[_RESIDUAL_VARIANCE] = AWAITING_FIT
            cnt[RESTARTS] += 1.0
        # With hold_plane the forgetting starts once the plane is held: until
        # then the whole contact fixes the plane, k and b.
        lam = self.forgetting if held or not self.hold_plane else 1.0
        # Welford on [F, p, v], weighted: W+ = lam W + 1, M2+ = lam M2 + dev (y - mean+)'
        # (lam = 1: unweighted, and the products by lam are exact).
        n = lam * plane[_N] + 1.0
        mean = plane[_MEAN]
        dev = y - mean
        mean = mean + dev / n
        m2 = lam * plane[_M2].reshape(9, 9) + np.outer(dev, y - mean)
        plane[_NU] *= lam
        plane[_CU] *= lam
        plane[_W] *= lam
        plane[_N], plane[_MEAN], plane[_M2] = n, mean, m2.reshape(-1)
        held_m2 = m2  # (the held fit's: without the slip speed)
        # The slip speed's sums, along the published normal (the impact's
        # samples kept until the geometric normal).
        plane[_S_SUM] *= lam
        plane[_S_Y] *= lam
        plane[_S_SQ] *= lam
        kept = int(plane[_COUNT])
        if plane[_HAS_NORMAL] > 0.5 or kept >= self.impact_samples:
            self._add_slip(plane, y, plane[_NORMAL], 1.0)
        else:
            plane[_IMPACT + 9 * kept:_IMPACT + 9 * kept + 9] = y
        plane[_COUNT] += 1.0
        # With the geometric normal accepted both fits take s as a regressor
        # (the plane fit only without forgetting; the held fit never: the
        # module's docstring); slip: y's regression on s and s's mean, for
        # the offset.
        slip, m2_plane = None, m2
        if plane[_HAS_NORMAL] > 0.5 and not held:
            m2, slip = self._partial_slip(plane, n, mean, m2)
            if self.forgetting == 1.0:
                m2_plane = m2
        cnt[CONTACT_SAMPLES_X] = n
        p = y[3:6]
        (f0, f1, f2), (v0, v1, v2) = f, x[3:]
        speed = math.sqrt(v0 * v0 + v1 * v1 + v2 * v2)
        size = math.sqrt(f0 * f0 + f1 * f1 + f2 * f2)
        if speed > self.min_slide_speed and size > 0.0:
            scale = 1.0 / (size * speed)  # u = F x v / (|F| |v|): n.u = 0
            u = np.array([f1 * v2 - f2 * v1, f2 * v0 - f0 * v2, f0 * v1 - f1 * v0]) * scale
            plane[_NU] += 1.0
            plane[_CU] += np.outer(u, u).reshape(-1)
            plane[_W] += (np.outer(u, x[3:]) * scale).reshape(-1)
        if started[0] == 0.0:
            started[:] = [1.0, 1.0, 1.0]
        has_normal = plane[_HAS_NORMAL] > 0.5
        if not has_normal and np.linalg.norm(mean[:3]) > 0.0:
            plane[_NORMAL] = -mean[:3] / np.linalg.norm(mean[:3])  # the mean reading's
        if held:
            iterations = self._fit_held(prm, plane, n, mean, held_m2, est, h, cnt)
            normal, offset = plane[_NORMAL], plane[_HELD_OFFSET]
        else:
            iterations, _ = self._fit_along(prm, plane[_NORMAL], n, mean, m2, est, h, cnt)
            self._update_normal(plane, mean, m2_plane)
            hold = (self.hold_plane and plane[_HAS_NORMAL] > 0.5 and est[HAS_X] > 0.0
                    and plane[_NORMAL_STD] <= self.hold_normal_std)
            if hold:  # the fit along the normal the plane is held with
                if slip is None:
                    m2, slip = self._partial_slip(plane, n, mean, m2)
                iterations += self._fit_along(prm, plane[_NORMAL], n, mean, m2, est, h, cnt)[0]
            # The plane's offset c = n.p0 (the law's at s = 0) and the
            # nearest point of the plane.
            normal = plane[_NORMAL]
            offset = -self._surface_depth(normal, mean, est[K_X], est[B_X], slip)
            if hold:
                # Held: the fit along it waits for the gate, as after a restart.
                plane[_HELD], plane[_HELD_OFFSET] = 1.0, offset
                plane[_RESIDUAL_VARIANCE] = AWAITING_FIT
                plane[_HELD_POINT], plane[_HELD_OFFSET_STD] = mean[3:6], est[PE_STD_X]
        pe = p - normal * (normal @ p - offset)
        for i in range(3):
            est[PE_X + i] = pe[i]
            if i > 0:
                for q in (K_X, B_X, HAS_X, K_STD_X, B_STD_X):
                    est[q + i] = est[q]
            est[PE_STD_X + i] = est[PE_STD_X]
        fn = math.sqrt(sum(c * c for c in fd))
        for i in range(3):  # p_fd = p_e - n |F_d| / k
            est[PFD_X + i] = est[PE_X + i] - normal[i] * fn / est[K_X]
        cnt[ITERATIONS] = iterations
        discrete_state.set_value(self._inverse_hessian, np.array(h))
        discrete_state.set_value(self._plane, plane)
        return True

    @staticmethod
    def _add_slip(plane, y, normal, weight):
        """One sample y = [F, p, v]'s slip speed s = |v - (n.v) n| into the
        slip sums, weighted."""
        v_n = normal @ y[6:]
        s = math.sqrt(max(y[6:] @ y[6:] - v_n * v_n, 0.0))
        plane[_S_SUM] += weight * s
        plane[_S_Y] += weight * s * y
        plane[_S_SQ] += weight * s * s

    @staticmethod
    def _partial_slip(plane, n, mean, m2):
        """The moments of [F, p, v] with the slip speed s partialled out,
        M2 - c c' / S_ss (c = sum s (y - mean), S_ss = sum (s - s_mean)^2),
        and (c / S_ss, s_mean): y's regression on s and s's mean (None
        while s does not vary: M2 unchanged)."""
        s_ss = plane[_S_SQ] - plane[_S_SUM] ** 2 / n
        if not s_ss > 1e-12 * plane[_S_SQ]:
            return m2, None
        cross = plane[_S_Y] - plane[_S_SUM] * mean
        return m2 - np.outer(cross, cross) / s_ss, (cross / s_ss, plane[_S_SUM] / n)

    @staticmethod
    def _surface_depth(normal, mean, k, b, slip=None):
        """Eq. (9) at the means along n and zero slip: the plane's depth
        coordinate x_e = x_m - (F_m - b x'_m - g s_m) / k, with x = -n.p,
        F_n = -n.F, g the slope of the law's residual F_n - k x - b x' on
        the slip speed (slip: y's regression d on s and s's mean s_m, from
        _partial_slip; None: g = 0)."""
        force = -(normal @ mean[:3])
        if slip is not None:
            d, s_m = slip
            force -= (-(normal @ d[:3]) + k * (normal @ d[3:6]) + b * (normal @ d[6:])) * s_m
        return surface_from_force(-(normal @ mean[3:6]), -(normal @ mean[6:]), force, k, b)

    @staticmethod
    def _projected(normal, m2):
        """The central sums of products of F_n = -n.F, x = -n.p, x' = -n.v,
        (s_ff, s_fp, s_fv, s_pp, s_pv, s_vv), from the moments of [F, p, v]."""
        blocks = m2.reshape(3, 3, 3, 3).transpose(0, 2, 1, 3)  # [block row, col, 3, 3]
        s = [[normal @ blocks[r, c] @ normal for c in range(3)] for r in range(3)]
        # F_n, x and x' are all minus the projections: their products keep the sign.
        return s[0][0], s[0][1], s[0][2], s[1][1], s[1][2], s[2][2]

    @staticmethod
    def _held_moments(normal, offset, n, mean, m2):
        """The held plane's moments about X = 0 per weight, (a11, a12, a22),
        (g1, g2), c of F_n = k X + b X' (X = offset - n.p, X' = -n.v): E[X X],
        E[X X'], E[X' X'], E[F_n X], E[F_n X'], E[F_n F_n], each the central
        sum over n plus the product of the means."""
        sff, sfp, sfv, spp, spv, svv = PlaneImpedanceEstimator._projected(normal, m2)
        mf, mx, mv = -(normal @ mean[:3]), offset - normal @ mean[3:6], -(normal @ mean[6:])
        return ((spp / n + mx * mx, spv / n + mx * mv, svv / n + mv * mv),
                (sfp / n + mf * mx, sfv / n + mf * mv), sff / n + mf * mf)

    def _changed(self, prm, plane, est, y):
        """The change test of the module's docstring on the sample y = [F, p,
        v] before it enters: whether the running sum says k or b changed
        (the test's sum and count updated in `plane`)."""
        n = plane[_N]
        res_var = plane[_RESIDUAL_VARIANCE]
        if not (res_var >= 0.0 and n >= 3.0):
            return False
        normal, offset = plane[_NORMAL], plane[_HELD_OFFSET]
        fn, x, v = -(normal @ y[:3]), offset - normal @ y[3:6], -(normal @ y[6:])
        a, _, _ = self._held_moments(normal, offset, n, plane[_MEAN], plane[_M2].reshape(9, 9))
        variance = max(res_var, prm[NOISE_STD] ** 2) * (1.0 + x * x / (n * a[0]))
        e = fn - est[K_X] * x - est[B_X] * v
        if variance > 0.0:
            plane[_TEST_SUM] += e * e / variance
            plane[_TEST_COUNT] += 1.0
        if plane[_TEST_COUNT] < prm[CHANGE_SAMPLES]:
            return False
        changed = plane[_TEST_SUM] > prm[CHANGE_THRESHOLD]
        plane[_TEST_SUM] = plane[_TEST_COUNT] = 0.0
        return changed

    def _fit_held(self, prm, plane, n, mean, m2, est, h, cnt):
        """The fit of F_n = k X + b X' along the held plane (the module's
        docstring), k alone with b held where X' does not vary apart from X;
        writes k, b and their standard errors into est: k's with the held
        plane's error at the fit's mean contact position (delta, the
        offset's standard error and the normal's times the distance from the
        hold's mean contact point), which is the offset's standard error
        published there. The first fit after a restart waits for the gate.
        Returns the BFGS iterations."""
        if n < 2.0:
            return 0
        normal, offset = plane[_NORMAL], plane[_HELD_OFFSET]
        a, g, c = self._held_moments(normal, offset, n, mean, m2)
        noise2, max_k_err = prm[NOISE_STD] ** 2, prm[MAX_K_ERROR]
        fit, it, rejected = fit_quadratic(prm, a, g, c, (est[K_X], est[B_X]),
                                          (h[0], h[1], h[2]), False, self.MIN_STIFFNESS,
                                          first=True)
        if fit is not None and fit[0][1] < 0.0:
            # b >= 0 (a passive surface): k alone with b = 0 (the module's docstring).
            fit = fit_k_alone(a, g, c, 0.0, (h[0], h[1], h[2]), self.MIN_STIFFNESS)
            rejected += int(fit is None)
        cnt[REJECTED] += rejected
        if fit is None:
            return it
        z, hi, rho, j_min = fit
        dof = 2.0 if rho is not None else 1.0
        residual = j_min * n / (n - dof) if n > dof else math.nan
        sigma2 = max(residual, noise2) if n > dof else (noise2 or math.nan)
        if plane[_RESIDUAL_VARIANCE] < 0.0 and (
                (noise2 == 0.0 and n < dof + MIN_GATE_DOF)
                or not stiffness_variance(sigma2, n, a[0], rho) <= (max_k_err * z[0]) ** 2):
            return it
        est[K_X], est[B_X] = z
        mx, mv = offset - normal @ mean[3:6], -(normal @ mean[6:])
        k_std, est[B_STD_X], _ = fit_standard_errors(fit, sigma2, n, a, z[0], mx, mv, n)
        # The held plane's error at the fit's mean contact position moves X by
        # delta: its offset's standard error and its normal's, times the
        # distance r from the hold's mean contact point; k = F_n / X by k delta / X.
        r = mean[3:6] - plane[_HELD_POINT]
        r = math.sqrt(max(r @ r - (normal @ r) ** 2, 0.0))
        delta = math.hypot(plane[_HELD_OFFSET_STD], r * plane[_NORMAL_STD])
        est[K_STD_X] = math.hypot(k_std, z[0] * delta / mx) if mx > 0.0 else k_std
        est[PE_STD_X] = delta
        plane[_RESIDUAL_VARIANCE] = residual if n > dof else 0.0
        h[0], h[1], h[2] = hi
        cnt[FITS] += 1.0
        return it

    def _fit_along(self, prm, normal, n, mean, m2, est, h, cnt):
        """The cumulative fit of F_n = k x + b x' + c along `normal` from the
        projected statistics (x = -n.p, F_n = -n.F); writes k, b, their
        standard errors and has_estimate into est (axis x's entries). Returns
        (BFGS iterations, whether a fit was accepted)."""
        if n < 3.0:
            return 0, False
        sff, sfp, sfv, spp, spv, svv = self._projected(normal, m2)
        c, g1, g2 = sff / n, sfp / n, sfv / n
        a11, a12, a22 = spp / n, spv / n, svv / n
        noise2, max_k_err = prm[NOISE_STD] ** 2, prm[MAX_K_ERROR]
        fit, it, rejected = fit_quadratic(prm, (a11, a12, a22), (g1, g2), c,
                                          (est[K_X], est[B_X]), (h[0], h[1], h[2]),
                                          est[HAS_X] == 0.0, self.MIN_STIFFNESS)
        cnt[REJECTED] += rejected
        if fit is None:
            return it, False
        z, hi, rho, j_min = fit
        residual = j_min * n / (n - 3.0) if n > 3.0 else math.nan
        sigma2 = max(residual, noise2) if n > 3.0 else (noise2 or math.nan)
        if est[HAS_X] == 0.0 and (
                (noise2 == 0.0 and n < 3.0 + MIN_GATE_DOF)
                or stiffness_variance(sigma2, n, a11, rho) > (max_k_err * z[0]) ** 2):
            return it, False
        est[K_X], est[B_X] = z
        est[HAS_X] = 1.0
        mp, mv = -(normal @ mean[3:6]), -(normal @ mean[6:])
        xe = self._surface_depth(normal, mean, z[0], z[1])
        est[K_STD_X], est[B_STD_X], est[PE_STD_X] = standard_errors(
            sigma2, n, a11, a12, a22, z[0], mp - xe, mv, n)
        h[0], h[1], h[2] = hi
        cnt[FITS] += 1.0
        return it, True

    def _update_normal(self, plane, mean, m2):
        """Gauss-Newton on the plane fit (the module's J), from the last
        fit (first from the published normal): up to GAUSS_NEWTON_STEPS steps
        on (n, alpha, beta), n moved in its tangent plane. The geometric
        normal is published once alpha < 0 (k > 0), the contact points
        have spread at least min_slide in the tangent plane and the angular
        standard error is at most max_normal_std; from then on every fit is."""
        count = plane[_N]
        if count < 5.0:
            return
        fit = plane[_FIT]
        if not np.any(fit):
            fit = plane[_NORMAL].copy()
        alpha, beta = plane[_ALPHA], plane[_BETA]
        rows = plane[_CU].reshape(3, 3)
        weight = self.min_slide ** 2  # a coplanarity row's sine as a residual of min_slide
        zero = np.zeros(3)
        for _ in range(GAUSS_NEWTON_STEPS):
            basis = tangent_basis(fit)
            g0 = np.concatenate([alpha * fit, fit, beta * fit])  # r_i = g0 . x'_i
            jac = np.array([np.concatenate([alpha * e, e, beta * e]) for e in basis.T]
                           + [np.concatenate([fit, zero, zero]),
                              np.concatenate([zero, zero, fit])])
            hessian = jac @ m2 @ jac.T
            gradient = jac @ m2 @ g0
            hessian[:2, :2] += weight * basis.T @ rows @ basis
            gradient[:2] += weight * basis.T @ rows @ fit
            scale = np.sqrt(np.diag(hessian))
            if not np.all(scale > 0.0):
                break
            step = -np.linalg.pinv(hessian / np.outer(scale, scale), rcond=1e-10) \
                @ (gradient / scale) / scale
            fit = fit + basis @ step[:2]
            fit /= np.linalg.norm(fit)
            alpha, beta = alpha + step[2], beta + step[3]
            if np.max(np.abs(step[:2])) < 1e-12:
                break
        if fit @ mean[:3] > 0.0:  # out of the surface: against the reading
            fit = -fit
        plane[_FIT], plane[_ALPHA], plane[_BETA] = fit, alpha, beta
        # The angular standard error: sigma^2 (H^-1) on the two tilts, sigma^2
        # the residual sum over count - 4 degrees of freedom.
        basis = tangent_basis(fit)
        g0 = np.concatenate([alpha * fit, fit, beta * fit])
        jac = np.array([np.concatenate([alpha * e, e, beta * e]) for e in basis.T]
                       + [np.concatenate([fit, zero, zero]), np.concatenate([zero, zero, fit])])
        hessian = jac @ m2 @ jac.T
        hessian[:2, :2] += weight * basis.T @ rows @ basis
        residual = max(g0 @ m2 @ g0 + weight * fit @ rows @ fit, 0.0)
        std = angular_standard_error(hessian, residual / (count - 4.0))
        if self.force_bias_std > 0.0 and plane[_NU] > 0.0 and math.isfinite(std):
            std = math.hypot(std, self.force_bias_std * self._bias_tilt(
                hessian, weight * basis.T @ plane[_W].reshape(3, 3), fit))
        a = np.hstack([alpha * np.eye(3), np.eye(3), beta * np.eye(3)])
        tangent = np.eye(3) - np.outer(fit, fit)
        spread = np.linalg.eigvalsh(tangent @ (a @ m2 @ a.T) @ tangent)[2] / count
        if plane[_HAS_NORMAL] > 0.5 or (alpha < 0.0 and std <= self.max_normal_std
                                        and spread >= self.min_slide ** 2):
            if plane[_HAS_NORMAL] < 0.5:  # the impact's slip speeds, along the fit
                for i in range(min(int(plane[_COUNT]), self.impact_samples)):
                    self._add_slip(plane, plane[_IMPACT + 9 * i:_IMPACT + 9 * i + 9], fit,
                                   self.forgetting ** (plane[_COUNT] - 1.0 - i))
            plane[_NORMAL] = fit
            plane[_NORMAL_STD] = std
            plane[_HAS_NORMAL] = 1.0

    @staticmethod
    def _bias_tilt(hessian, rows_by_velocity, normal):
        """The RMS angle (rad) by which a bias c of the reading, one unit per
        axis, turns the fitted normal: a row's residual moves by n.(c x v) /
        (|F| |v|) = v' [n]x c / (|F| |v|), the tilts' gradient by
        l^2 B' W [n]x c (rows_by_velocity: l^2 B' W, W the sum of u v' /
        (|F| |v|), B the tangent basis), the tilts by (H^-1)_tilts times it;
        sqrt of the sum of the squares of that 2 x 3 map's entries."""
        x0, x1, x2 = normal
        cross = np.array([[0.0, -x2, x1], [x2, 0.0, -x0], [-x1, x0, 0.0]])  # [n]x
        scale = np.sqrt(np.diag(hessian))
        covariance = np.linalg.inv(hessian / np.outer(scale, scale)) / np.outer(scale, scale)
        shift = covariance[:2, :2] @ rows_by_velocity @ cross
        return math.sqrt(float(np.sum(shift * shift)))

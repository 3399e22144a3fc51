"""A peer estimator with a nonlinear environment model: single-stage
identification of the Hunt-Crossley law F = k x^n + lam x^n x' (Haddadi and
Hashtrudi-Zaad, T-RO 2012), with the surface position p_e as an unknown."""

import math

import numpy as np
from pydrake.common.containers import namedview
from pydrake.systems.framework import BasicVector

from systems.impedance_estimator_base import ImpedanceEstimatorBase, virtual_desired_positions
from systems.impedance_fit import B_X, HAS_X, K_X, PE_X, PFD_X
from systems.named_vectors import axis_fields, axis_slice, field_index, per_axis_view, vector

_TINY_X = 1e-12  # m, the smallest penetration a residual is evaluated at
_MU0, _MU_MIN, _MU_MAX = 1e-2, 1e-12, 1e12  # Levenberg-Marquardt damping

HuntCrossleyParameters = namedview("HuntCrossleyParameters", [
    "n_min", "n_max", "max_surface_depth", "min_position_excitation", "iterations",
    "min_samples", "min_position_step", "viscous_damping", "n0"])
# State group 2: the model per axis, and each entry's place in an axis's five.
_MODEL_ENTRIES = ("k", "n", "lam", "b", "p_e")
HuntCrossleyModel, _MODEL_AXIS = per_axis_view("HuntCrossleyModel", _MODEL_ENTRIES)
_N, _PE = (_MODEL_ENTRIES.index(entry) for entry in ("n", "p_e"))
# State group 3, per axis: the window's rows F, p, p'.
_F_ROW, _P_ROW, _V_ROW = 0, 1, 2
# State group 4: per axis the sign sigma, the Marquardt damping mu, the
# number of samples in the window and the first contact position.
HuntCrossleyAxes = namedview("HuntCrossleyAxes", axis_fields(
    "sigma", "mu", "samples", "p_first"))
_SIGMA_X, _MU_X, _SAMPLES_X, _P_FIRST_X = (
    field_index(HuntCrossleyAxes, f"{name}_x")
    for name in ("sigma", "mu", "samples", "p_first"))
_SAMPLES = axis_slice(HuntCrossleyAxes, "samples")
# State group 5.
HuntCrossleyCounters = namedview("HuntCrossleyCounters", [
    "steps_accepted", "steps_rejected", "held", "rejected"])
_ACCEPTED, _STEP_REJECTED, _HELD, _REJECTED = (
    field_index(HuntCrossleyCounters, name) for name in HuntCrossleyCounters.get_fields())


class HuntCrossleyEstimator(ImpedanceEstimatorBase):
    """Windowed single-stage Hunt-Crossley identification per axis.

    .. pydrake_system::

        name: HuntCrossleyEstimator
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

    Ports as ImpedanceEstimatorBase's; the outputs are the fit's Kelvin-Voigt
    equivalents (below).

    Model, per axis, in the axis's penetration frame (sigma = the sign of
      the force at the axis's first contact sample, so that pushing into
      the surface is positive; x = sigma (p - p_e), x' = sigma p'):
        sigma F = k x^n + lam x^n x' + b x'.
      With viscous_damping=False, b = 0: the Hunt-Crossley law as Haddadi
      and Hashtrudi-Zaad identify it. With viscous_damping=True (default)
      a constant viscous term is added so that a Kelvin-Voigt environment
      (n = 1, lam = 0, b = its damping; its force b x' at x = 0 has no
      Hunt-Crossley counterpart) is an exact special case, as is
      Hunt-Crossley (b = 0). Without it, Kelvin-Voigt data is fitted with
      the surface too deep and n > 1, for lam x^n x' has to mimic b x'
      near x = 0.
    The unknown surface: Haddadi and Hashtrudi-Zaad identify (k, n, lam) in
      one stage with the contact position known (their regression
      ln F = ln k + n ln x + ln(1 + (lam/k) x')). Here p_e is unknown too
      and is identified in the same single stage: over a window of contact
      samples (kept in the state) the force-domain residuals
        r_i = sigma F_i - x_i^n (k + lam x'_i) - b x'_i
      are minimised over (k, n, lam, b, p_e) by variable projection: the
      model is linear in c = (k, lam, b) for given (n, p_e), so c is solved
      in closed form and Levenberg-Marquardt (Marquardt scaling, Kaufman's
      Jacobian) runs on (n, p_e) alone, `iterations` steps per new sample,
      warm-started. p_e is kept in [p_first - max_surface_depth, min_i p_i)
      (penetration frame; p_first = the first contact position): below
      every sample in the window, so every x_i > 0, and at most
      max_surface_depth below first contact. n is kept in [n_min, n_max];
      a step that leaves k <= 0 or does not lower the cost is rejected
      (and the Marquardt damping raised). Each fit also tries a restart
      from the window's linear Kelvin-Voigt least-squares fit (n = 1,
      p_e = -c / k of F = k p + b p' + c) and takes it when that halves
      the cost, so that a wrong basin reached early (few, noisy samples)
      is left. The force domain (rather than the log-linear form) weighs
      every sample by its force noise and needs no ln(1 + u) ~ u
      approximation; near x = 0, ln x is unbounded.
    Window: a contact sample enters the axis's window only when its
      position differs from the window's newest entry by at least
      min_position_step, so steady pressing neither flushes the informative
      approach out of the window nor refits it: the estimate holds exactly.
      The fit is also held while the window's positions span less than
      min_position_excitation, and starts once it holds min_samples.
    Start: at the first contact sample p_e0 from eq. (9) with the prior,
      p_e0 = p - (F - b0 p') / k0, and (k, n, lam, b) = (k0, n0, 0, b0)
      (viscous) or (k0, n0, b0 / x0^n0, 0), x0 = sigma (p - p_e0).
    Outputs (Kelvin-Voigt equivalents, linearised at the newest sample):
      stiffness = dF/dp = n k x^(n-1) (= k for n = 1);
      damping = dF/dp' = lam x^n + b (Hunt-Crossley damping grows with
        depth, so this is the damping at the current depth);
      surface_position = p_e;
      virtual_desired_position = p_e + sigma (sigma F_d / k)^(1/n): where
        the static force equals F_d (for n = 1 it is the base's
        p_e + F_d / k; F_d pulling out of the surface gives p_e).
      k, n, lam and b themselves: `model(context)` (state group 2).

    Discrete state groups beyond the base's (0 the estimate, 1 the started axes):
      2 model (15), HuntCrossleyModel: per axis [k (N/m^n), n,
        lam (N s/m^(n+1)), b (N s/m), p_e (m)].
      3 window (9 * window): per axis rows [F, p, p'] x window, newest last.
      4 axis (12), HuntCrossleyAxes: [sigma (3), Marquardt damping mu (3),
        samples in the window (3), first contact position (3)].
      5 counters (4), HuntCrossleyCounters: [steps accepted, steps
        rejected, fits held for too little motion, rejected non-finite
        samples].
    Parameters (one vector), HuntCrossleyParameters: n_min, n_max,
      max_surface_depth (m), min_position_excitation (m), iterations,
      min_samples, min_position_step (m), viscous_damping (0 or 1), n0.
    """

    (N_MIN, N_MAX, MAX_DEPTH, MIN_EXCITATION, ITERATIONS, MIN_SAMPLES, MIN_STEP,
     VISCOUS, N0) = (field_index(HuntCrossleyParameters, name)
                     for name in HuntCrossleyParameters.get_fields())

    def __init__(self, period, z0, n0=1.0, window=60, iterations=1, n_min=0.5,
                 n_max=3.0, max_surface_depth=0.05, min_position_excitation=1e-5,
                 min_samples=10, min_position_step=1e-6, viscous_damping=True, offset=0.0):
        super().__init__(period, z0[0], z0[1], offset)
        if int(window) != window or window < 5:
            raise ValueError(f"window must be an integer >= 5, got {window!r}")
        if int(iterations) != iterations or not 1 <= iterations <= 50:
            raise ValueError(f"iterations must be an integer in [1, 50], got {iterations!r}")
        if not 0.0 < n_min <= n0 <= n_max < math.inf:
            raise ValueError("need 0 < n_min <= n0 <= n_max (the Hunt-Crossley "
                             f"exponent), got {n_min!r}, {n0!r}, {n_max!r}")
        if not 0.0 < max_surface_depth < math.inf:
            raise ValueError(f"max_surface_depth must be > 0, got {max_surface_depth!r}")
        if not 0.0 <= min_position_excitation < math.inf:
            raise ValueError("min_position_excitation must be >= 0, got "
                             f"{min_position_excitation!r}")
        if int(min_samples) != min_samples or not 5 <= min_samples <= window:
            raise ValueError(f"min_samples must be an integer in [5, window], got {min_samples!r}")
        if not 0.0 <= min_position_step < math.inf:
            raise ValueError(f"min_position_step must be >= 0, got {min_position_step!r}")
        self._w = int(window)  # sizes the state: fixed at construction
        self.DeclareNumericParameter(BasicVector(vector(
            HuntCrossleyParameters, n_min=n_min, n_max=n_max,
            max_surface_depth=max_surface_depth,
            min_position_excitation=min_position_excitation, iterations=iterations,
            min_samples=min_samples, min_position_step=min_position_step,
            viscous_damping=bool(viscous_damping), n0=n0)))
        k0 = np.broadcast_to(np.asarray(z0[0], float), (3,))
        self._model = int(self.DeclareDiscreteState(np.column_stack(
            [k0, np.full((3, 1), n0), np.zeros((3, 3))]).reshape(-1)))
        self._window = int(self.DeclareDiscreteState(np.zeros(9 * self._w)))
        self._axes = int(self.DeclareDiscreteState(vector(
            HuntCrossleyAxes, sigma=1.0, mu=_MU0, samples=0.0, p_first=0.0)))
        self._counters = int(self.DeclareDiscreteState(
            np.zeros(len(HuntCrossleyCounters.get_fields()))))
        self._rejected = _REJECTED
        # _valid[c]: which window columns hold the last c samples (a constant).
        self._valid = (np.arange(self._w)[None, :]
                       >= self._w - np.arange(self._w + 1)[:, None]).astype(float)

    def model(self, context):
        """Per axis [k, n, lam, b, p_e] of the fit in the context (3 x 5)."""
        return context.get_discrete_state(self._model).value().reshape(3, 5).copy()

    # -- the periodic update -------------------------------------------------

    def _free_motion(self, context, discrete_state):
        axis = discrete_state.value(self._axes)
        if axis[_SAMPLES].any():  # contact lost: the windows start afresh
            a = axis.copy()
            a[_SAMPLES] = 0.0
            discrete_state.set_value(self._axes, a)

    def _contact_update(self, discrete_state, prm, est, started, cnt, f, x, fd):
        th = discrete_state.value(self._model).tolist()
        ax = discrete_state.value(self._axes).tolist()
        w = self._w
        win = discrete_state.value(self._window).reshape(3, 3, w)
        newest = win[:, _P_ROW, -1].tolist()  # the newest window entry's position
        p, v = x[:3], x[3:]
        max_depth, min_step = prm[self.MAX_DEPTH], prm[self.MIN_STEP]
        fit, appended = [False] * 3, []
        for i in range(3):
            if f[i] == 0.0:  # this axis is not touching its surface
                ax[_SAMPLES_X + i] = 0.0
                continue
            if ax[_SAMPLES_X + i] > 0.0 and abs(p[i] - newest[i]) < min_step:
                continue  # not moved: nothing new for the window (hold)
            appended.append(i)
            ax[_SAMPLES_X + i] = float(min(int(ax[_SAMPLES_X + i]) + 1, w))
            if started[i] == 0.0:  # first contact: theta0 with eq. (9)
                s = 1.0 if f[i] > 0.0 else -1.0
                k0, b0, n0 = est[K_X + i], est[B_X + i], prm[self.N0]
                x0 = s * (f[i] - b0 * v[i]) / k0  # the depth eq. (9) implies
                if not x0 > 0.0:
                    x0 = s * f[i] / k0
                x0 = min(x0, max_depth)
                if prm[self.VISCOUS] > 0.5:
                    th[_MODEL_AXIS[i]] = k0, n0, 0.0, b0, p[i] - s * x0
                else:
                    th[_MODEL_AXIS[i]] = k0, n0, b0 / x0 ** n0, 0.0, p[i] - s * x0
                ax[_SIGMA_X + i], ax[_MU_X + i], ax[_P_FIRST_X + i] = s, _MU0, p[i]
                est[PE_X + i], started[i] = p[i] - s * x0, 1.0
                continue
            fit[i] = ax[_SAMPLES_X + i] >= prm[self.MIN_SAMPLES]
        if appended:  # shift the window in place, newest last
            win = discrete_state.get_mutable_vector(
                self._window).get_mutable_value().reshape(3, 3, w)
            for i in appended:
                win[i, :, :-1] = win[i, :, 1:]
                win[i, :, -1] = f[i], p[i], v[i]  # the rows' order: F, p, p'
        if any(fit):
            before = list(th)
            self._fit(win, prm, th, ax, cnt, fit)
            for i in range(3):  # a fit stored: the axis has an estimate
                if th[_MODEL_AXIS[i]] != before[_MODEL_AXIS[i]]:
                    est[HAS_X + i] = 1.0
        for i in range(3):
            if f[i] == 0.0 or started[i] == 0.0:
                continue
            k, n, lam, b, pe = th[_MODEL_AXIS[i]]
            xi = max(ax[_SIGMA_X + i] * (p[i] - pe), _TINY_X)
            xn = xi ** n
            k_eff, b_eff = n * k * xn / xi, lam * xn + b  # dF/dp, dF/dp'
            if k_eff >= self.MIN_STIFFNESS and math.isfinite(k_eff + b_eff):
                est[K_X + i], est[B_X + i], est[PE_X + i] = k_eff, b_eff, pe
        # p_fd where the static force k x^n equals F_d (see docstring).
        virtual_desired_positions(est, fd)
        for i in range(3):
            if started[i] != 0.0:
                k, n, _, _, pe = th[_MODEL_AXIS[i]]
                s = ax[_SIGMA_X + i]
                est[PFD_X + i] = pe + s * (max(s * fd[i], 0.0) / k) ** (1.0 / n)
        discrete_state.set_value(self._model, np.array(th))
        discrete_state.set_value(self._axes, np.array(ax))
        return True

    def _fit(self, window, prm, th, ax, cnt, fit):
        """Levenberg-Marquardt steps on (n, p_e) with (k, lam, b) projected
        out (variable projection), for the axes in `fit`; updates th, ax
        (mu) and cnt in place. Positions are taken relative to the first
        contact position (penetration frame), which keeps the Gram sums well
        conditioned wherever the surface is."""
        w = self._w
        min_exc, max_depth = prm[self.MIN_EXCITATION], prm[self.MAX_DEPTH]
        axes, lo = [], []
        for i in range(3):
            if not fit[i]:
                continue
            sigma = ax[_SIGMA_X + i]
            pos = window[i, _P_ROW, w - int(ax[_SAMPLES_X + i]):] * sigma  # the axis's samples
            low = pos.min()
            if pos.max() - low < min_exc:
                cnt[_HELD] += 1.0  # too little motion in the window: hold
                continue
            axes.append(i)
            lo.append(float(low) - sigma * ax[_P_FIRST_X + i])
        if not axes:
            return
        # Arrays over the fitted axes only (a for axis index, j for position).
        sg = [ax[_SIGMA_X + i] for i in axes]
        origin = [ax[_SIGMA_X + i] * ax[_P_FIRST_X + i]
                  for i in axes]  # p_first, penetration frame
        s = np.array(sg)[:, None]
        data = window[axes]
        pc = data[:, _P_ROW] * s - np.array(origin)[:, None]
        vs = data[:, _V_ROW] * s
        if all(ax[_SAMPLES_X + i] == w for i in axes):
            m = valid = None  # full windows: nothing to mask
        else:
            m = self._valid[[int(ax[_SAMPLES_X + i]) for i in axes]]
            valid = m > 0.0
        n_min, n_max = prm[self.N_MIN], prm[self.N_MAX]
        viscous = prm[self.VISCOUS] > 0.5
        # The surface bracket relative to p_first: [-max_depth, min_i p_i).
        lower, upper = -max_depth, [low - 1e-9 for low in lo]
        n = [th[_MODEL_AXIS[i]][_N] for i in axes]
        pe = [min(max(sg[j] * th[_MODEL_AXIS[i]][_PE] - origin[j], lower), upper[j])
              for j, i in enumerate(axes)]
        mu = [ax[_MU_X + i] for i in axes]
        # Columns that do not depend on (n, p_e): x', F, p, 1, p x' (masked).
        cols = np.empty((len(axes), 11, w))
        if m is None:
            cols[:, 2] = vs
            cols[:, 7] = data[:, _F_ROW] * s
            cols[:, 8] = pc
            cols[:, 9] = 1.0
        else:
            cols[:, 2] = vs * m
            cols[:, 7] = data[:, _F_ROW] * s * m
            cols[:, 8] = pc * m
            cols[:, 9] = m
        cols[:, 10] = cols[:, 8] * vs
        light = cols[:, [0, 1, 2, 7]]

        def store(j, k, lam, b):
            th[_MODEL_AXIS[axes[j]]] = k, n[j], lam, b, sg[j] * (pe[j] + origin[j])

        iterations, it = int(prm[self.ITERATIONS]), -1
        while it + 1 < iterations:
            it += 1
            gram = self._gram(cols, pc, vs, valid, n, pe, full=True)
            sol, stepped = [None] * len(axes), []
            trial_n, trial_pe = list(n), list(pe)
            for j, g in enumerate(gram):
                sol[j] = _project(g, n[j], viscous)
                if it == 0:
                    # Restart candidate: the Kelvin-Voigt least-squares fit of
                    # the window, sigma F = k p + b p' + c (linear), i.e.
                    # n = 1 and p_e = -c / k; its cost follows from the Gram
                    # matrix's p and 1 columns (x = p - p_e for n = 1). It
                    # keeps the warm start from staying in a wrong basin
                    # (found early from few noisy samples); taken when it at
                    # least halves the cost, then stepped from.
                    cand = _kelvin_voigt_candidate(g, viscous, lower, upper[j])
                    if (cand is not None and n_min <= 1.0 <= n_max
                            and (sol[j] is None or cand[3] < 0.5 * sol[j][3])):
                        n[j], pe[j], mu[j], sol[j] = 1.0, cand[4], _MU0, None
                        store(j, *cand[:3])
                        cnt[_ACCEPTED] += 1.0
                        if iterations == it + 1:
                            iterations += 1  # one more pass, from the candidate
                        continue
                if sol[j] is None:
                    continue
                if sol[j][0] > 0.0:  # the linear parameters at the current (n, p_e)
                    store(j, *sol[j][:3])
                # (N + mu diag N) delta = g, N = J'J and g = J'r of the
                # projected problem (Kaufman's Jacobian), in closed form.
                n11, n12, n22, g1, g2 = sol[j][4:9]
                a11, a22 = n11 * (1.0 + mu[j]), n22 * (1.0 + mu[j])
                det = a11 * a22 - n12 * n12
                if not (det > 0.0 and n11 > 0.0 and n22 > 0.0):
                    continue
                trial_n[j] = min(max(n[j] + (a22 * g1 - n12 * g2) / det, n_min), n_max)
                trial_pe[j] = min(max(pe[j] + (a11 * g2 - n12 * g1) / det, lower), upper[j])
                stepped.append(j)
            if not stepped:
                break
            trial = self._gram(light, pc, vs, valid, trial_n, trial_pe, full=False)
            for j in stepped:
                new = _cost(trial[j], viscous)
                if new is not None and new[0] > 0.0 and new[3] < sol[j][3]:
                    n[j], pe[j] = trial_n[j], trial_pe[j]
                    store(j, *new[:3])
                    mu[j] = max(mu[j] * 0.3, _MU_MIN)
                    cnt[_ACCEPTED] += 1.0
                else:
                    mu[j] = min(mu[j] * 10.0, _MU_MAX)
                    cnt[_STEP_REJECTED] += 1.0
        for j, i in enumerate(axes):
            ax[_MU_X + i] = mu[j]

    def _gram(self, cols, pc, vs, valid, n, pe, full):
        """Per fitted axis the Gram matrix (nested lists) over the window of
        the columns, filling the ones that depend on (n, p_e) first:
        full: [x^n, x^n x', x', x^n ln x, x^n x' ln x, x^(n-1),
               x^(n-1) x', F, p, 1, p x'] (11);
        otherwise: [x^n, x^n x', x', F] (4); x = p - p_e > 0 (masked
        where `valid` is False, unless valid is None)."""
        xi = pc - np.array(pe)[:, None]
        if valid is not None:
            xi = np.where(valid, xi, 1.0)
        xi = np.maximum(xi, _TINY_X)
        lx = np.log(xi)
        xn = np.exp(np.array(n)[:, None] * lx)
        if valid is not None:
            xn *= valid
        cols[:, 0] = xn
        cols[:, 1] = xn * vs
        if full:
            cols[:, 3:5] = cols[:, 0:2] * lx[:, None]
            cols[:, 5:7] = cols[:, 0:2] / xi[:, None]
        return (cols @ cols.transpose(0, 2, 1)).tolist()


def _solve_linear(a, ab, ac, d, e, f, u0, u1, u2):
    """The solution of the symmetric 3x3 system [[a, ab, ac], [ab, d, e],
    [ac, e, f]] c = u, or None if it is (nearly) singular."""
    c00, c01, c02 = d * f - e * e, ac * e - ab * f, ab * e - ac * d  # adjugate
    c11, c12, c22 = a * f - ac * ac, ab * ac - a * e, a * d - ab * ab
    det = a * c00 + ab * c01 + ac * c02
    if not (a > 0.0 and d > 0.0 and f > 0.0 and det > 1e-13 * a * d * f):
        return None
    return ((c00 * u0 + c01 * u1 + c02 * u2) / det,
            (c01 * u0 + c11 * u1 + c12 * u2) / det,
            (c02 * u0 + c12 * u1 + c22 * u2) / det)


def _cost(g, viscous, phi=(0, 1, 2), f=3):
    """(k, lam, b, cost) of the linear least squares sigma F ~ k x^n +
    lam x^n x' + b x' from a Gram matrix g with the columns phi and f, or
    None if degenerate (b = 0 unless viscous)."""
    i, j, l = phi
    gi, gj, gl = g[i], g[j], g[l]
    if viscous:
        c = _solve_linear(gi[i], gi[j], gi[l], gj[j], gj[l], gl[l], gi[f], gj[f], gl[f])
    else:
        c = _solve_linear(gi[i], gi[j], 0.0, gj[j], 0.0, 1.0, gi[f], gj[f], 0.0)
    if c is None:
        return None
    k, lam, b = c
    return k, lam, b, max(g[f][f] - (k * gi[f] + lam * gj[f] + b * gl[f]), 0.0)


def _kelvin_voigt_candidate(g, viscous, lower, upper):
    """From the full Gram matrix (columns ..., 7 F, 8 p, 9 1, 10 p x'):
    the linear Kelvin-Voigt fit F = k p + b p' + c, p_e = -c / k (kept in
    [lower, upper]), and the Hunt-Crossley cost at n = 1 and that p_e,
    where x = p - p_e and x x' = p x' - p_e x'. Returns
    (k, lam, b, cost, p_e) or None."""
    gp, g1, gv = g[8], g[9], g[2]
    lin = _solve_linear(gp[8], gp[2], gp[9], gv[2], gv[9], g1[9], gp[7], gv[7], g1[7])
    if lin is None or not lin[0] > 0.0:
        return None
    pe = min(max(-lin[2] / lin[0], lower), upper)
    gq = g[10]
    xx = gp[8] - 2.0 * pe * gp[9] + pe * pe * g1[9]
    xq = gp[10] - pe * (gp[2] + g1[10]) + pe * pe * g1[2]
    xv = gp[2] - pe * g1[2]
    qq = gq[10] - 2.0 * pe * gq[2] + pe * pe * gv[2]
    qv = gq[2] - pe * gv[2]
    xf = gp[7] - pe * g1[7]
    qf = gq[7] - pe * gv[7]
    small = ((xx, xq, xv, xf), (xq, qq, qv, qf), (xv, qv, gv[2], gv[7]),
             (xf, qf, gv[7], g[7][7]))
    res = _cost(small, viscous)
    if res is None or not res[0] > 0.0:
        return None
    return res + (pe,)


def _project(g, n, viscous):
    """Variable projection for one axis from its Gram matrix g (see
    HuntCrossleyEstimator._gram): the least-squares linear parameters
    c = (k, lam, b) for the current (n, p_e) (b = 0 unless viscous), the
    cost, and the Gauss-Newton normal equations of the reduced problem in
    (n, p_e) with Kaufman's Jacobian J = -(I - Phi Phi^+) D, where
    D = d(prediction)/d(n, p_e) at fixed c: returns
    (k, lam, b, cost, N11, N12, N22, g1, g2) with N = J'J and g = -J'r, or
    None if the window cannot separate the linear parameters."""
    g0, g1, g2 = g[0], g[1], g[2]
    a, ab, ac, d, e, f = g0[0], g0[1], g0[2], g1[1], g1[2], g2[2]
    if not viscous:  # b is not a parameter: decouple it (b = 0)
        ac, e, f = 0.0, 0.0, 1.0
    c00, c01, c02 = d * f - e * e, ac * e - ab * f, ab * e - ac * d  # adjugate
    c11, c12, c22 = a * f - ac * ac, ab * ac - a * e, a * d - ab * ab
    det = a * c00 + ab * c01 + ac * c02
    if not (a > 0.0 and d > 0.0 and det > 1e-13 * a * d * f):
        return None

    def a_inv(u0, u1, u2):  # A^-1 u for the symmetric A = Phi' Phi
        return ((c00 * u0 + c01 * u1 + c02 * u2) / det,
                (c01 * u0 + c11 * u1 + c12 * u2) / det,
                (c02 * u0 + c12 * u1 + c22 * u2) / det)

    f0, f1, f2 = g0[7], g1[7], (g2[7] if viscous else 0.0)
    k, lam, b = a_inv(f0, f1, f2)
    cost = max(g[7][7] - (k * f0 + lam * f1 + b * f2), 0.0)
    # D1 = d pred / dn = k x^n ln x + lam x^n x' ln x;
    # D2 = d pred / dp_e = -n (k x^(n-1) + lam x^(n-1) x').
    g3, g4, g5, g6 = g[3], g[4], g[5], g[6]
    p1 = [k * g3[j] + lam * g4[j] for j in range(3)]  # Phi' D1
    p2 = [-n * (k * g5[j] + lam * g6[j]) for j in range(3)]  # Phi' D2
    if not viscous:
        p1[2] = p2[2] = 0.0
    d11 = k * k * g3[3] + 2.0 * k * lam * g3[4] + lam * lam * g4[4]
    d12 = -n * (k * k * g3[5] + k * lam * (g3[6] + g4[5]) + lam * lam * g4[6])
    d22 = n * n * (k * k * g5[5] + 2.0 * k * lam * g5[6] + lam * lam * g6[6])
    q1, q2 = a_inv(*p1), a_inv(*p2)
    n11 = d11 - (p1[0] * q1[0] + p1[1] * q1[1] + p1[2] * q1[2])
    n12 = d12 - (p1[0] * q2[0] + p1[1] * q2[1] + p1[2] * q2[2])
    n22 = d22 - (p2[0] * q2[0] + p2[1] * q2[1] + p2[2] * q2[2])
    # D' r with r = F - Phi c
    r1 = k * g3[7] + lam * g4[7] - (p1[0] * k + p1[1] * lam + p1[2] * b)
    r2 = -n * (k * g5[7] + lam * g6[7]) - (p2[0] * k + p2[1] * lam + p2[2] * b)
    return k, lam, b, cost, n11, n12, n22, r1, r2

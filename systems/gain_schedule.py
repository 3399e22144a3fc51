"""Gains of the hybrid controller's force branch scheduled on the estimated
environment (k, b), and the sampled-data stability conditions that bound them.

Pure functions of numbers, no Drake systems. One axis at a time; per-axis
values are the caller's loop.

In contact the force branch of eq. (4), F_c = F_d + k_p2 (F_d - F) - b_sem p',
acting on M x'' = F_c - F with F = k x + b x' (x the penetration), is the loop

    M x'' = (1 + k_p2) (F_d - k x - b x') - b_sem x'.                       (L)

Its stiffness is (1 + k_p2) k and its damping (1 + k_p2) b + b_sem; matching
them to M w^2 and 2 zeta w M gives the scheduled gains (`design_gains`). The
F_d feed-forward keeps the equilibrium x = F_d / k exact for any 1 + k_p2 > 0,
so 1 + k_p2 < 1 (k_p2 in (-1, 0)) is allowed: on a surface stiffer than
M w^2 the controller softens the loop.

Two sampled realisations of (L), at period T:

* "force" (HybridController period 0, the point mass): the plant samples
  F_c every step T and holds it; the plant integrates M x'' = F_c - k x - b x'
  exactly over the step (the environment acts continuously, only the
  controller is sampled). With `latency` 1 the command computed at t_n is
  applied from t_{n+1} (HybridController period > 0 driving a force plant).
* "speed" (HybridController period > 0 with a velocity-servoed robot, UR's
  speedl): the controller integrates p'' = (F_c - F) / M into a velocity
  command u, executed by an ideal servo, x[n+1] = x[n] + T u[n], the measured
  p' the velocity of the last period; b_sem either explicit or implicit (at
  the new command). `latency` 1: the command computed at t_n is executed over
  [t_{n+1}, t_{n+2}].

In the normalised terms

    a   = T^2 (1 + k_p2) k / M                          stiffness term
    c_x = T ((1 + k_p2) b + b_sem [if explicit]) / M    explicit damping term
    c_i = T b_sem / M [if implicit, speed mode only]    implicit damping term

the discrete characteristic polynomials (`characteristic_polynomial`; exact
for the speed mode, and for the force mode to first order in sqrt(k / M) T,
the "small-step reading": the whole loop force sampled and held, a double
integrator's zero-order hold [T^2 / 2M, T / M]) and their Jury conditions
(`jury_stable`) are:

  force, latency 0:  z^2 - (2 - a/2 - c_x) z + (1 + a/2 - c_x)
                     stable iff  c_x < 2  (damping)  and  a < 2 c_x  (stiffness)
  force, latency 1:  z^3 - 2 z^2 + (1 + c_x + a/2) z + (a/2 - c_x)
                     (a -> 0: (z - 1)(z^2 - z + c_x), stable iff c_x < 1)
  speed, latency 0:  (1 + c_i) z^2 - (2 + c_i - c_x - a) z + (1 - c_x)
                     stable iff  c_x < 2 + c_i  and  a + 2 c_x < 4 + 2 c_i
  speed, latency 1:  (1 + c_i) z^3 - (2 + c_i) z^2 + (1 + c_x + a) z - c_x
                     (c_x = 0: stable iff a < c_i, the stiffness term below
                     the implicit damping term; a -> 0: stable iff c_x < 1 + c_i)

`closed_loop_eigenvalues` returns the exact discrete eigenvalues (for the
force mode from the exact zero-order-hold matrices of the plant with the
environment acting continuously), which the conditions are tested against.
"""

import math

import numpy as np
from scipy.linalg import expm

MODES = ("force", "speed")
# The default target bandwidth is this fraction of the largest bandwidth the
# small-step stability conditions allow, per mode: a factor 2 margin for a
# force command; about 3 for the speed mode, whose velocity command passes
# through the robot's own servo (differential IK and joint control), which the
# discrete model leaves out. (On the UR10 plate at half the largest bandwidth,
# w T = 1, the first accepted estimate's gain switch overshot 150 N by 30 % at
# 1e4 N/m; at 0.35, 2.8 %; at 0.25 the loop before the first fit creeps too
# slowly to settle a 6e3 N/m plate within the run.)
BANDWIDTH_MARGIN = {"force": 0.5, "speed": 0.35}
# limit_gains keeps the stiffness and damping terms this far inside their
# stability bounds.
STABILITY_MARGIN = 0.8
# The damping term's bound per latency: what the conditions leave of it as the
# stiffness term a -> 0 (c_x < 2 at latency 0, c_x < 1 at latency 1, each
# + c_i in the speed mode).
DAMPING_BOUND = {0: 2.0, 1: 1.0}


def design_gains(k, b, mass, bandwidth, damping_ratio):
    """(k_p2, b_sem) giving loop (L) the stiffness M w^2 and damping 2 zeta w M:
    1 + k_p2 = M w^2 / k,  b_sem = 2 zeta w M - (1 + k_p2) b  (at least 0: the
    environment's own damping, scaled, may already exceed the target)."""
    one_plus_kp2 = mass * bandwidth ** 2 / k
    b_sem = max(0.0, 2.0 * damping_ratio * bandwidth * mass - one_plus_kp2 * b)
    return one_plus_kp2 - 1.0, b_sem


def loop_terms(k, b, mass, period, kp2, b_sem, implicit=False):
    """(a, c_x, c_i): the stiffness term T^2 (1 + k_p2) k / M, the explicit
    damping term T ((1 + k_p2) b [+ b_sem]) / M and the implicit damping term
    T b_sem / M (0 unless implicit)."""
    a = period ** 2 * (1.0 + kp2) * k / mass
    c_x = period * ((1.0 + kp2) * b + (0.0 if implicit else b_sem)) / mass
    c_i = period * b_sem / mass if implicit else 0.0
    return a, c_x, c_i


def characteristic_polynomial(a, c_x, c_i=0.0, latency=0, mode="force"):
    """Coefficients (highest power first) of the sampled loop's characteristic
    polynomial in the normalised terms (see the module's docstring)."""
    if latency not in (0, 1):
        raise ValueError(f"latency: must be 0 or 1 period (got {latency!r})")
    if mode == "force":  # c_i = 0: the force mode's damping is explicit
        if latency == 0:
            return [1.0, -(2.0 - a / 2.0 - c_x), 1.0 + a / 2.0 - c_x]
        return [1.0, -2.0, 1.0 + c_x + a / 2.0, a / 2.0 - c_x]
    if mode != "speed":
        raise ValueError(f"mode: must be one of {list(MODES)} (got {mode!r})")
    if latency == 0:
        return [1.0 + c_i, -(2.0 + c_i - c_x - a), 1.0 - c_x]
    return [1.0 + c_i, -(2.0 + c_i), 1.0 + c_x + a, -c_x]


def jury_stable(coefficients):
    """Jury's test: all roots of the polynomial (degree 2 or 3, highest power
    first, leading coefficient > 0) strictly inside the unit circle.
      degree 2, p = a2 z^2 + a1 z + a0:  |a0| < a2,  p(1) > 0,  p(-1) > 0;
      degree 3, p = a3 z^3 + ... + a0:   |a0| < a3,  p(1) > 0,  p(-1) < 0,
                                         |a0^2 - a3^2| > |a0 a2 - a3 a1|."""
    c = [float(x) for x in coefficients]
    p1, pm1 = sum(c), sum(x * (-1) ** (len(c) - 1 - i) for i, x in enumerate(c))
    if len(c) == 3:
        a2, _, a0 = c
        return abs(a0) < a2 and p1 > 0 and pm1 > 0
    if len(c) == 4:
        a3, a2, a1, a0 = c
        return (abs(a0) < a3 and p1 > 0 and pm1 < 0
                and abs(a0 ** 2 - a3 ** 2) > abs(a0 * a2 - a3 * a1))
    raise ValueError("jury_stable: degree 2 or 3 only")


def max_bandwidth(period, damping_ratio, mode="force", latency=0, implicit=False):
    """The largest w (rad/s) at which the designed loop (b = 0: the
    environment's damping is absorbed in b_sem) meets the conditions, with
    a = (w T)^2 and the damping term 2 zeta w T explicit (c_x) or implicit (c_i):
      force, latency 0:            2 zeta w T < 2 and (w T)^2 < 4 zeta w T:
                                   w T < min(1 / zeta, 4 zeta);
      speed explicit, latency 0:   2 zeta w T < 2 and (w T)^2 + 4 zeta w T < 4:
                                   w T < min(1 / zeta, 2 (sqrt(zeta^2 + 1) - zeta));
      speed implicit, latency 0:   (w T)^2 < 4 + 4 zeta w T:
                                   w T < 2 (zeta + sqrt(zeta^2 + 1));
      speed implicit, latency 1:   (w T)^2 < 2 zeta w T:  w T < 2 zeta;
      latency 1, explicit:         the cubic's Jury conditions, by bisection on w T.
    The force mode is always explicit (its b_sem acts on the sampled p')."""
    z, T = float(damping_ratio), float(period)
    implicit = implicit and mode == "speed"
    if mode == "force" and latency == 0:
        wt = min(1.0 / z, 4.0 * z)
    elif latency == 0 and not implicit:
        wt = min(1.0 / z, 2.0 * (math.sqrt(z * z + 1.0) - z))
    elif latency == 0:
        wt = 2.0 * (z + math.sqrt(z * z + 1.0))
    elif implicit:
        wt = 2.0 * z
    else:
        wt = _largest_stable(lambda x: characteristic_polynomial(
            x * x, 2.0 * z * x, 0.0, 1, mode), 4.0)
    return wt / T


def _largest_stable(polynomial, hi, iterations=60):
    """The largest x in (0, hi) with jury_stable(polynomial(x)), by bisection
    (stability assumed to hold below it)."""
    lo = 0.0
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if jury_stable(polynomial(mid)) else (lo, mid)
    return lo


def default_bandwidth(period, damping_ratio, mode="force", latency=0, implicit=False):
    """The target bandwidth when none is given: BANDWIDTH_MARGIN[mode] of
    max_bandwidth (half the largest stable one for a force command, 0.35 of
    it in the speed mode)."""
    return BANDWIDTH_MARGIN[mode] * max_bandwidth(period, damping_ratio, mode, latency,
                                                  implicit)


def limit_gains(k, b, mass, period, kp2, b_sem, mode="force", latency=0, implicit=False,
                margin=STABILITY_MARGIN):
    """(k_p2, b_sem) limited so that the conditions hold with the stiffness
    term taken 1 / margin times larger (the loop stays stable if the true k
    is up to 1 / margin times the one designed for):
      damping:   c_x <= margin 2 (the explicit damping term's bound at
                 latency 0; b_sem reduced);
      stiffness: jury_stable(characteristic_polynomial(a / margin, c_x, c_i)),
                 1 + k_p2 reduced (by bisection) until it holds.
    Where no 1 + k_p2 > 0 holds at that b_sem (the environment's damping
    (1 + k_p2) b alone past the bound, or b_sem past latency 1's), b_sem
    follows 1 + k_p2 instead: the whole damping term at margin times the
    latency's damping bound, c_x + c_i = margin DAMPING_BOUND[latency]
    (b_sem = margin D M / T - (1 + k_p2) b, so 1 + k_p2 <= margin D M / (T b)),
    and 1 + k_p2 is the largest that holds there."""
    T, M = float(period), float(mass)
    implicit = implicit and mode == "speed"
    a, c_x, c_i = loop_terms(k, b, M, T, kp2, b_sem, implicit)
    if not implicit and c_x > margin * DAMPING_BOUND[0]:  # damping term
        b_sem = max(0.0, margin * DAMPING_BOUND[0] * M / T - (1.0 + kp2) * b)

    def conditions(damping):
        """The polynomial of 1 + k_p2 with b_sem = damping(1 + k_p2)."""
        def polynomial(one_plus_kp2):
            a, c_x, c_i = loop_terms(k, b, M, T, one_plus_kp2 - 1.0, damping(one_plus_kp2),
                                     implicit)
            return characteristic_polynomial(a / margin, c_x, c_i, latency, mode)
        return polynomial

    fixed = conditions(lambda one_plus_kp2: b_sem)
    if jury_stable(fixed(1.0 + kp2)):  # stiffness term
        return kp2, b_sem
    one_plus_kp2 = _largest_stable(fixed, 1.0 + kp2)
    if one_plus_kp2 > 0.0:
        return one_plus_kp2 - 1.0, b_sem
    bound = margin * DAMPING_BOUND[latency] * M / T  # b_sem + (1 + k_p2) b at the bound

    def at_bound(one_plus_kp2):
        return max(0.0, bound - one_plus_kp2 * b)

    one_plus_kp2 = _largest_stable(conditions(at_bound),
                                   min(1.0 + kp2, bound / b) if b > 0 else 1.0 + kp2)
    return one_plus_kp2 - 1.0, at_bound(one_plus_kp2)


def force_bandwidth(bandwidth, k, b):
    """min(w, k / b): the contact force F = k x + b x' has a zero at s = -k / b,
    and a critically damped loop (double pole at -w) overshoots in F iff
    w > k / b (its step response is 1 - e^{-w t} (1 + w t (1 - w b / k)))."""
    return min(bandwidth, k / b) if b > 0 else bandwidth


def speed_limited_bandwidth(bandwidth, k, force_step, max_speed, damping_ratio):
    """min(w, v_max k / (|dF| w t_b(w, zeta))): the loop moves the probe by
    dx = dF / k for a force step dF, and its step response's peak speed is
    dx w^2 t_b(w, zeta) (the speed is w^2 dx times the impulse response,
    whose peak is braking_time), = dx w / e at zeta = 1. A bandwidth set for
    stiff surfaces would move a soft one metres per second; this keeps the
    peak at most max_speed. Off (w) when force_step is 0 or max_speed inf."""
    if not (force_step > 0 and math.isfinite(max_speed)):
        return bandwidth
    return min(bandwidth, max_speed * k / (abs(force_step) * braking_time(1.0, damping_ratio)))


def scheduled_gains(k_hat, b_hat, has_estimate, max_stiffness, mass, period,
                    damping_ratio, bandwidth, mode="force", latency=0, implicit=False,
                    force_step=0.0, max_speed=math.inf):
    """The force branch's (k_p2, b_sem) on one axis: designed for the estimate
    (k, b) once it is accepted (has_estimate, k finite and > 0), for the
    stiffest expected environment (max_stiffness, b = 0) before that, so that
    the impact itself is safe, at a bandwidth of at most that surface's own
    frequency sqrt(k_max / M): 1 + k_p2 <= 1, so the unknown environment
    damping, which enters the loop as (1 + k_p2) b, is not amplified, and
    b_sem = 2 zeta sqrt(M k_max) at most, the least damping that holds the
    stiffest surface; k above max_stiffness is taken as
    max_stiffness; with an estimate, at most speed_limited_bandwidth (a step
    of force_step moves the probe at most max_speed), then at the bandwidth
    force_bandwidth (no force overshoot from the environment's damping);
    then limited by the stability conditions."""
    ok = has_estimate and math.isfinite(k_hat) and k_hat > 0
    k = min(k_hat, max_stiffness) if ok else max_stiffness
    b = b_hat if ok and math.isfinite(b_hat) and b_hat > 0 else 0.0
    if not ok:  # the stiffest surface at its own frequency: 1 + k_p2 <= 1
        bandwidth = pre_estimate_bandwidth(bandwidth, max_stiffness, mass)
    else:
        bandwidth = speed_limited_bandwidth(bandwidth, k, force_step, max_speed, damping_ratio)
    kp2, b_sem = design_gains(k, b, mass, force_bandwidth(bandwidth, k, b), damping_ratio)
    return limit_gains(k, b, mass, period, kp2, b_sem, mode, latency, implicit)


def closed_loop_matrix(k, b, mass, period, kp2, b_sem, mode="force", latency=0,
                       implicit=False):
    """The exact discrete closed loop's state matrix (about the equilibrium).
    force: state [x, x'] (latency 0) or [x, x', F_c held] (latency 1),
      [x, x'][n+1] = Phi [x, x'][n] + Gamma F_c, with Phi, Gamma the exact
      zero-order hold of M x'' + b x' + k x = F_c, and
      F_c = -k_p2 k x - (k_p2 b + b_sem) x'.
    speed: state [x, u_prev, w] (latency 0: [x, u_prev]): u the executed
      velocity command, the measured p' the previous period's u, w (latency
      1) the command computed but not yet executed:
      u_new (1 + c_i) = u_prev + (T / M) (-(1 + k_p2) (k x + b p') - b_sem_explicit p')."""
    T, M = float(period), float(mass)
    if mode == "force":
        A = np.array([[0.0, 1.0, 0.0], [-k / M, -b / M, 1.0 / M], [0.0, 0.0, 0.0]])
        e = expm(A * T)
        phi, gamma = e[:2, :2], e[:2, 2:3]
        gain = np.array([[kp2 * k, kp2 * b + b_sem]])
        if latency == 0:
            return phi - gamma @ gain
        return np.block([[phi, gamma], [-gain, np.zeros((1, 1))]])
    if mode != "speed":
        raise ValueError(f"mode: must be one of {list(MODES)} (got {mode!r})")
    g = (1.0 + kp2) / M
    d_x = ((1.0 + kp2) * b + (0.0 if implicit else b_sem)) / M
    s = 1.0 / (1.0 + (T * b_sem / M if implicit else 0.0))
    if latency == 0:  # state [x, v]: v the command executed over the last period
        # u = s (v - T g k x - T d_x v);  x' = x + T u;  v' = u
        u = s * np.array([-T * g * k, 1.0 - T * d_x])
        return np.array([[1.0 + T * u[0], T * u[1]], u])
    # latency 1, state [x, v, w]: v executed over the last period, w next
    # u = s (w - T g k x - T d_x v) computed now; x' = x + T w; v' = w; w' = u
    return np.array([[1.0, 0.0, T],
                     [0.0, 0.0, 1.0],
                     [-s * T * g * k, -s * T * d_x, s]])


def closed_loop_eigenvalues(k, b, mass, period, kp2, b_sem, mode="force", latency=0,
                            implicit=False):
    """Eigenvalues of closed_loop_matrix: |z| < 1 for all of them iff the
    sampled contact loop is stable."""
    return np.linalg.eigvals(closed_loop_matrix(k, b, mass, period, kp2, b_sem, mode,
                                                latency, implicit))


def pre_estimate_bandwidth(bandwidth, max_stiffness, mass):
    """The loop's bandwidth before an estimate, on the stiffest surface:
    w_0 = min(w, sqrt(k_max / M)) (scheduled_gains)."""
    return min(bandwidth, math.sqrt(max_stiffness / mass))


def braking_time(bandwidth, damping_ratio):
    """x_max / v: how far (per unit initial speed) a loop M x'' + 2 zeta w M x'
    + M w^2 x = 0 started at x = 0 with speed v travels before it stops:
      zeta < 1:  e^{-zeta w t*} sin(w_d t*) / w_d,  w_d = w sqrt(1 - zeta^2),
                 t* = atan2(w_d, zeta w) / w_d;
      zeta = 1:  1 / (e w);
      zeta > 1:  (e^{-p1 t*} - e^{-p2 t*}) / (p2 - p1),
                 p1,2 = w (zeta -+ sqrt(zeta^2 - 1)),  t* = ln(p2 / p1) / (p2 - p1)."""
    w, z = float(bandwidth), float(damping_ratio)
    if abs(z - 1.0) < 1e-9:
        return 1.0 / (math.e * w)
    if z < 1.0:
        wd = w * math.sqrt(1.0 - z * z)
        t = math.atan2(wd, z * w) / wd
        return math.exp(-z * w * t) * math.sin(wd * t) / wd
    r = math.sqrt(z * z - 1.0)
    p1, p2 = w * (z - r), w * (z + r)
    t = math.log(p2 / p1) / (p2 - p1)
    return (math.exp(-p1 * t) - math.exp(-p2 * t)) / (p2 - p1)


def impact_force_bound(threshold, stiffness, speed, period, latency_time=0.0,
                       braking=0.0):
    """The largest force after the first sample that reads contact:
    F <= beta + k v (T + latency) [+ k v t_b]. The reading before it was at
    most beta; the surface is pressed at speed v for at most one sampling
    period and the latency before the controller's first force command acts
    (the bound at the first reading); then the loop brakes, and the probe
    travels v t_b further (t_b = braking_time of the loop before an
    estimate: the peak force)."""
    return threshold + stiffness * abs(speed) * (period + latency_time + braking)


def guarded_approach_speed(desired_force, threshold, max_stiffness, period,
                           latency_time=0.0, margin=0.1, braking=0.0):
    """The approach speed that keeps impact_force_bound at most (1 - margin) |F_d|
    on the stiffest expected surface:
    v_max = ((1 - margin) |F_d| - beta) / (k_max (T + latency + t_b)); 0 if
    (1 - margin) |F_d| <= beta (no approach speed satisfies the bound)."""
    head = (1.0 - margin) * abs(desired_force) - threshold
    return max(0.0, head) / (max_stiffness * (period + latency_time + braking))

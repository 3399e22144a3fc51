/* The cumulative mode's per-sample arithmetic (systems/impedance_fit.py:
 * cumulative_update with change_test, restarted, add_sample,
 * fit_held_damping, fit_k_alone, fit_quadratic, stiffness_variance,
 * lag_one_inflation, standard_errors, held_damping_standard_errors;
 * systems/bfgs.py: bfgs_minimize_quadratic), all three axes in one call.
 *
 * The Python functions are the reference: every expression here is theirs,
 * in the same order of operations, compiled without contraction or
 * reassociation (setup.py: -O2 -ffp-contract=off -fno-fast-math), so that
 * every result is the same double. Where Python would raise (a float
 * division by zero, math.sqrt of a negative number, x ** 2 overflowing,
 * int() of a non-finite float) the call raises the same exception and
 * changes nothing. x ** 2 calls the C library's pow, as Python does, and
 * math.hypot is Python's own where the C library's could decide a
 * comparison differently.
 *
 * fit_standard_errors and stiffness_variance (with a Fit) are the plane
 * estimator's (plane_impedance_estimator.h), which fits as the cumulative
 * mode does along its normal.
 *
 * The arithmetic (up to update) is also the compiled estimator's
 * (cumulative_impedance_estimator.h includes this file with
 * CUMULATIVE_ARITHMETIC_ONLY defined, leaving out this module's Python
 * interface): cumulative_init sets it up, cumulative_add_layouts publishes
 * its layouts.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <errno.h>
#include <math.h>

/* ESTIMATE (systems/impedance_fit.py): each quantity's x entry. */
enum { K_X = 0, B_X = 3, PE_X = 6, PFD_X = 9, HAS_X = 12, K_STD_X = 15, B_STD_X = 18,
       PE_STD_X = 21, EST_SIZE = 24 };
/* PARAMETERS. */
enum { DELTA1, DELTA2, EPSILON, MAX_ITERATIONS, MIN_DP, MIN_DV, MIN_DECORRELATION,
       NOISE_STD, MAX_K_ERROR, OUTLIER_THRESHOLD, MAX_OUTLIERS, ANCHOR_MEAN,
       REJECT_REPEATED, LOWPASS, CHANGE_SAMPLES, CHANGE_THRESHOLD, PRM_SIZE };
/* COUNTERS. */
enum { CONTACT_SAMPLES = 0, FITS = 3, ITERATIONS, REJECTED, OUTLIERS_IN_A_ROW, RESTARTS,
       CNT_SIZE };
/* STATISTICS, within an axis's statistics. */
enum { N, MEAN_F, MEAN_P, MEAN_V, S_FF, S_FP, S_FV, S_PP, S_PV, S_VV, TEST_SUM, TEST_COUNT,
       RESIDUAL_VARIANCE, LAST_F, LAST_P, LAST_V, L_FF, L_FP, L_FV, L_PP, L_PV, L_VV,
       STATS_SIZE };
#define H_SIZE 9 /* B^-1: (h11, h12, h22) per axis */

/* impedance_fit.py's constants (checked in cumulative_impedance_estimator.py). */
#define MIN_TEST_DOF 30.0
#define AWAITING_FIT (-1.0)
#define MIN_GATE_DOF 10.0
#define NESTED_CHI2 10.83
#define MAX_LAG_PRODUCT 0.98

static double py_nan;           /* math.nan */
static PyObject *py_hypot;      /* math.hypot */

/* The first exception Python would have raised; the call's results are
 * then discarded. */
typedef struct {
    PyObject *type;
    const char *message;
    int erange;
    double min_stiffness;
} Ctx;

static void fail(Ctx *x, PyObject *type, const char *message, int erange)
{
    if (x->type == NULL) {
        x->type = type;
        x->message = message;
        x->erange = erange;
    }
}

/* a / b for Python floats. */
static double dv(Ctx *x, double a, double b)
{
    if (b == 0.0) {
        fail(x, PyExc_ZeroDivisionError, "float division by zero", 0);
        return py_nan;
    }
    return a / b;
}

/* math.sqrt. */
static double sq(Ctx *x, double a)
{
    if (a < 0.0) {  /* (-inf too; NaN passes through) */
        fail(x, PyExc_ValueError, "math domain error", 0);
        return py_nan;
    }
    return sqrt(a);
}

/* a ** 2 for a Python float (CPython's float_pow with an exponent of 2.0). */
static double p2(Ctx *x, double a)
{
    if (isnan(a))
        return a;
    if (isinf(a))
        return HUGE_VAL;
    if (a == 0.0)
        return 0.0;
    a = fabs(a);
    if (a == 1.0)
        return 1.0;
    errno = 0;
    double r = pow(a, 2.0);
    if (isinf(r)) {
        fail(x, PyExc_OverflowError, NULL, 1);
        return r;
    }
    return r;
}

/* max(a, b) and min(a, b) of Python's builtins (the first of equals, NaN kept
 * in the first place). */
static inline double py_max(double a, double b) { return b > a ? b : a; }

/* math.hypot(a, b): Python's own where the C library's (within an ulp of it)
 * is not known to give the same result (the GIL taken for the call: a
 * compiled system's update may run without it). */
static double py_hypot2(Ctx *x, double a, double b)
{
    PyGILState_STATE gil = PyGILState_Ensure();
    PyObject *args[2];
    args[0] = PyFloat_FromDouble(a);
    args[1] = PyFloat_FromDouble(b);
    double r = py_nan;
    if (args[0] != NULL && args[1] != NULL) {
        PyObject *h = PyObject_Vectorcall(py_hypot, args, 2, NULL);
        if (h != NULL) {
            r = PyFloat_AsDouble(h);
            Py_DECREF(h);
        } else {
            PyErr_Clear();
        }
    } else {
        PyErr_Clear();
    }
    Py_XDECREF(args[0]);
    Py_XDECREF(args[1]);
    PyGILState_Release(gil);
    (void)x;
    return r;
}

/* bfgs_minimize_quadratic's curvature test ys > 1e-12 |y| |s| (eq. 20's
 * condition): decided on the C library's hypot when it is far from the
 * boundary (the two hypots differ by an ulp at most), else on Python's. */
static int curvature(Ctx *x, double ys, double y1, double y2, double sk, double sb)
{
    if (isfinite(y1) && isfinite(y2) && isfinite(sk) && isfinite(sb) && isfinite(ys)) {
        double t = 1e-12 * hypot(y1, y2) * hypot(sk, sb);
        if (isfinite(t) && fabs(ys - t) > 1e-9 * fabs(t) && t > 0.0)
            return ys > t;
    }
    double hy = py_hypot2(x, y1, y2);
    double hs = py_hypot2(x, sk, sb);
    return ys > 1e-12 * hy * hs;
}

/* A fit: z = (k, b), B^-1 = h, rho (has_rho 0: b held), J(z). */
typedef struct {
    double k, b, h[3], rho, j;
    int has_rho;
} Fit;

/* bfgs_minimize_quadratic: J(z) = z'A z - 2 g'z from z with B^-1 = h, the
 * Wolfe search (eqs. 21-22) and eq. (20); returns the iterations. */
static long bfgs_quadratic(Ctx *x, const double a[3], const double g[2], double *zk,
                           double *zb, double h[3], double delta1, double delta2,
                           double epsilon, long max_iterations, double s1, double s2,
                           double *j)
{
    double a11 = a[0], a12 = a[1], a22 = a[2], g1 = g[0], g2 = g[1];
    double k = *zk, b = *zb;
    double ak = a11 * k + a12 * b;
    double ab = a12 * k + a22 * b;
    double value = k * ak + b * ab - 2.0 * (g1 * k + g2 * b);
    double r1 = 2.0 * (ak - g1), r2 = 2.0 * (ab - g2); /* grad J */
    double eps2 = epsilon * epsilon;
    double inf = HUGE_VAL;
    long it = 0;
    while (it < max_iterations) {
        double q1 = p2(x, dv(x, r1, s1));
        double q2 = p2(x, dv(x, r2, s2));
        if (q1 + q2 <= eps2)
            break;
        double d1 = -(h[0] * r1 + h[1] * r2), d2 = -(h[1] * r1 + h[2] * r2); /* eq. (19) */
        double slope0 = d1 * r1 + d2 * r2;
        if (!(slope0 < 0.0)) { /* h lost its descent property: restart from I (scaled) */
            double t0 = dv(x, 1.0, s1 * s1);
            double t2 = dv(x, 1.0, s2 * s2);
            h[0] = t0;
            h[1] = 0.0;
            h[2] = t2;
            d1 = -h[0] * r1;
            d2 = -h[2] * r2;
            slope0 = d1 * r1 + d2 * r2;
        }
        /* The Wolfe line search (60 trials). */
        double lo = 0.0, hi = inf, gamma = 1.0;
        double kn = 0.0, bn = 0.0, vn = 0.0, n1 = 0.0, n2 = 0.0;
        int accepted = 0;
        for (int t = 0; t < 60; t++) {
            kn = k + gamma * d1;
            bn = b + gamma * d2;
            ak = a11 * kn + a12 * bn;
            ab = a12 * kn + a22 * bn;
            vn = kn * ak + bn * ab - 2.0 * (g1 * kn + g2 * bn);
            n1 = 2.0 * (ak - g1);
            n2 = 2.0 * (ab - g2);
            if (vn > value + delta1 * gamma * slope0) { /* eq. (21) fails: too long */
                hi = gamma;
            } else if (d1 * n1 + d2 * n2 < delta2 * slope0) { /* eq. (22) fails: too short */
                lo = gamma;
            } else {
                accepted = 1;
                break;
            }
            gamma = hi < inf ? 0.5 * (lo + hi) : 2.0 * lo;
        }
        if (!accepted)
            break; /* no step accepted */
        double sk = kn - k, sb = bn - b;
        double y1 = n1 - r1, y2 = n2 - r2;
        double ys = y1 * sk + y2 * sb;
        if (curvature(x, ys, y1, y2, sk, sb)) { /* eq. (20) */
            double h11 = h[0], h12 = h[1], h22 = h[2];
            double hy1 = h11 * y1 + h12 * y2;
            double hy2 = h12 * y1 + h22 * y2;
            double yhy = y1 * hy1 + y2 * hy2;
            double c = dv(x, 1.0 + dv(x, yhy, ys), ys);
            double u0 = h11 + c * sk * sk - dv(x, 2.0 * hy1 * sk, ys);
            double u1 = h12 + c * sk * sb - dv(x, hy1 * sb + sk * hy2, ys);
            double u2 = h22 + c * sb * sb - dv(x, 2.0 * hy2 * sb, ys);
            h[0] = u0;
            h[1] = u1;
            h[2] = u2;
        }
        k = kn;
        b = bn;
        value = vn;
        r1 = n1;
        r2 = n2;
        it++;
    }
    *zk = k;
    *zb = b;
    *j = value;
    return it;
}

/* fit_k_alone: k = (g1 - a12 b) / a11 with b held; 1 with the fit, 0 if
 * none (rejected: counted). */
static int fit_k_alone(Ctx *x, const double a[3], const double g[2], double c, double b,
                       const double h0[3], double *cnt, Fit *fit)
{
    double a11 = a[0], a12 = a[1], a22 = a[2], g1 = g[0], g2 = g[1];
    double k = dv(x, g1 - a12 * b, a11);
    if (!(k >= x->min_stiffness && isfinite(k))) {
        cnt[REJECTED] += 1.0;
        return 0;
    }
    double j_min = c - 2.0 * (g1 * k + g2 * b) + a11 * k * k + 2.0 * a12 * k * b
                   + a22 * b * b;
    fit->k = k;
    fit->b = b;
    fit->h[0] = h0[0];
    fit->h[1] = h0[1];
    fit->h[2] = h0[2];
    fit->has_rho = 0;
    fit->rho = py_nan;
    fit->j = py_max(j_min, 0.0);
    return 1;
}

/* fit_held_damping. */
static int fit_held_damping(Ctx *x, const double *prm, const double a[3], const double g[2],
                            double c, double b, const double h0[3], double *cnt, double n,
                            double dof, double noise2, Fit *fit)
{
    double a11 = a[0], a12 = a[1], a22 = a[2], g1 = g[0], g2 = g[1];
    double det = a11 * a22 - a12 * a12;
    if (!(a11 >= p2(x, prm[MIN_DP]) && det > 0.0 && n > dof))
        return 0;
    double max_k_err = prm[MAX_K_ERROR];
    double ks = dv(x, a22 * g1 - a12 * g2, det);
    double j_kb = py_max(c - dv(x, a22 * g1 * g1 - 2.0 * a12 * g1 * g2 + a11 * g2 * g2, det),
                         0.0);
    double sigma2 = py_max(dv(x, j_kb * n, n - dof), noise2);
    double lhs = dv(x, sigma2 * a22, n * det);
    if (lhs <= p2(x, max_k_err * ks))
        return 0; /* the fit of (k, b) can pass: it is the one to make */
    if (!fit_k_alone(x, a, g, c, b, h0, cnt, fit))
        return 0;
    if (n * (fit->j - j_kb) > NESTED_CHI2 * sigma2)
        return 0;
    double sigma2_k = py_max(dv(x, fit->j * n, n - dof + 1.0), noise2);
    lhs = dv(x, sigma2_k, n * a11);
    return lhs <= p2(x, max_k_err * fit->k);
}

/* fit_quadratic (gate: n, dof, noise2, max_k_err when use_gate); returns
 * 1 with a fit, else 0; *iterations the BFGS iterations. */
static int fit_quadratic(Ctx *x, const double *prm, const double a[3], const double g[2],
                         double c, double k0, double b0, const double h0[3], int fresh,
                         double *cnt, int use_gate, double n, double dof, double noise2,
                         double max_k_err, int first, Fit *fit, long *iterations)
{
    double a11 = a[0], a12 = a[1], a22 = a[2], g1 = g[0], g2 = g[1];
    *iterations = 0;
    if (a11 < p2(x, prm[MIN_DP]))
        return 0;
    double rho = a22 > 0.0 ? dv(x, a12, sq(x, a11 * a22)) : 1.0;
    if (a22 < p2(x, prm[MIN_DV]) || 1.0 - rho * rho < prm[MIN_DECORRELATION]) {
        if (!first)
            return 0;
        return fit_k_alone(x, a, g, c, b0, h0, cnt, fit);
    }
    if (use_gate) {
        double det = a11 * a22 - a12 * a12;
        double ks = dv(x, a22 * g1 - a12 * g2, det);
        double j_star = c - (g1 * ks + dv(x, a11 * g2 - a12 * g1, det) * g2);
        double sigma2 = py_max(noise2, n > dof ? dv(x, j_star * n, n - dof) : 0.0);
        double lhs = dv(x, sigma2, n * a11 * (1.0 - rho * rho));
        if (lhs > 4.0 * p2(x, max_k_err * ks)) {
            if (ks < 0.5 * x->min_stiffness) {
                cnt[REJECTED] += 1.0; /* as the fit, k below MIN_STIFFNESS, would be */
                return 0;
            }
            if (ks > 2.0 * x->min_stiffness)
                return 0;
        }
    }
    double s1 = sq(x, 2.0 * a11), s2 = sq(x, 2.0 * a22); /* unit-diagonal Hessian */
    double hi[3] = {h0[0], h0[1], h0[2]};
    double hu0 = hi[0] * s1 * s1, hu1 = hi[1] * s1 * s2, hu2 = hi[2] * s2 * s2;
    double tr = hu0 + hu2;
    if (fresh || !(hu0 > 0.0 && hu0 * hu2 - hu1 * hu1 > 0.0 /* B^-1 > 0 */
                   && tr < 1e3 && (hu0 * hu2 - p2(x, hu1)) > 1e-3 * tr)) {
        double t0 = dv(x, 1.0, s1 * s1);
        double t2 = dv(x, 1.0, s2 * s2);
        hi[0] = t0; /* B^0 = I, scaled */
        hi[1] = 0.0;
        hi[2] = t2;
    }
    double tol = 2.0 * prm[EPSILON] * sq(x, c) * (1.0 - fabs(rho));
    double m = prm[MAX_ITERATIONS]; /* int(): Python's truncation */
    long max_iterations;
    if (isnan(m)) {
        fail(x, PyExc_ValueError, "cannot convert float NaN to integer", 0);
        return 0;
    }
    if (isinf(m)) {
        fail(x, PyExc_OverflowError, "cannot convert float infinity to integer", 0);
        return 0;
    }
    max_iterations = m > 1e18 ? (long)1e18 : (m < -1e18 ? (long)-1e18 : (long)m);
    double zk = k0, zb = b0, j;
    long it = bfgs_quadratic(x, a, g, &zk, &zb, hi, prm[DELTA1], prm[DELTA2], tol,
                             max_iterations, s1, s2, &j);
    *iterations = it;
    if (!(zk >= x->min_stiffness && isfinite(zk) && isfinite(zb) && isfinite(hi[0])
          && isfinite(hi[1]) && isfinite(hi[2]))) {
        cnt[REJECTED] += 1.0;
        return 0;
    }
    fit->k = zk;
    fit->b = zb;
    fit->h[0] = hi[0];
    fit->h[1] = hi[1];
    fit->h[2] = hi[2];
    fit->rho = rho;
    fit->has_rho = 1;
    fit->j = py_max(c + j, 0.0);
    return 1;
}

static inline double clamp1(double r) { return r < -1.0 ? -1.0 : (r > 1.0 ? 1.0 : r); }
static inline double cap(double r) { return r > MAX_LAG_PRODUCT ? MAX_LAG_PRODUCT : r; }
static inline double at_least_1(double f) { return f > 1.0 ? f : 1.0; }

/* lag_one_inflation. */
static void lag_one_inflation(Ctx *x, double k, double b, const double *s, const double *lag,
                              double out[3])
{
    double sff = s[0], sfp = s[1], sfv = s[2], spp = s[3], spv = s[4], svv = s[5];
    double lff = lag[0], lfp = lag[1], lfv = lag[2], lpp = lag[3], lpv = lag[4],
           lvv = lag[5];
    double r0 = sff - 2.0 * (k * sfp + b * sfv) + k * k * spp + 2.0 * k * b * spv
                + b * b * svv;
    if (!(r0 > 0.0 && spp > 0.0 && svv > 0.0)) {
        out[0] = out[1] = out[2] = 1.0;
        return;
    }
    double rho_r = dv(x, lff - 2.0 * (k * lfp + b * lfv) + k * k * lpp + 2.0 * k * b * lpv
                      + b * b * lvv, r0);
    double bp = dv(x, spv, svv), bv = dv(x, spv, spp);
    double xp0 = spp - bp * spv, xv0 = svv - bv * spv;
    double rho_p = xp0 > 0.0 ? dv(x, lpp - 2.0 * bp * lpv + bp * bp * lvv, xp0) : 0.0;
    double rho_v = xv0 > 0.0 ? dv(x, lvv - 2.0 * bv * lpv + bv * bv * lpp, xv0) : 0.0;
    rho_p = clamp1(rho_p);
    rho_v = clamp1(rho_v);
    double pk = cap(rho_p * rho_r), pb = cap(rho_v * rho_r), pm = cap(rho_r);
    double fk = dv(x, 1.0 + pk, 1.0 - pk);
    double fb = dv(x, 1.0 + pb, 1.0 - pb);
    double fm = dv(x, 1.0 + pm, 1.0 - pm);
    out[0] = at_least_1(fk);
    out[1] = at_least_1(fb);
    out[2] = at_least_1(fm);
}

/* standard_errors. */
static void standard_errors(Ctx *x, double sigma2, double n, double a11, double a12,
                            double a22, double k, double depth, double v,
                            double anchor_samples, const double f[3], double out[3])
{
    double det = a11 * a22 - a12 * a12;
    if (!(n > 0 && det > 0 && k > 0)) {
        out[0] = out[1] = out[2] = py_nan;
        return;
    }
    double s = dv(x, sigma2, n * det);
    double fk = f[0], fb = f[1], fm = f[2];
    double vk = s * a22 * fk, vkb = -s * a12 * sq(x, fk * fb), vb = s * a11 * fb;
    double gk = dv(x, depth, k), gb = dv(x, v, k);
    double vpe = (dv(x, sigma2 * fm, anchor_samples * k * k) + gk * gk * vk
                  + 2.0 * gk * gb * vkb + gb * gb * vb);
    out[0] = sq(x, vk);
    out[1] = sq(x, vb);
    out[2] = sq(x, py_max(vpe, 0.0));
}

/* held_damping_standard_errors. */
static void held_damping_standard_errors(Ctx *x, double sigma2, double n, double a11,
                                         double k, double depth, double anchor_samples,
                                         const double f[3], double out[3])
{
    if (!(n > 0 && a11 > 0 && k > 0)) {
        out[0] = out[1] = out[2] = py_nan;
        return;
    }
    double vk = dv(x, sigma2, n * a11) * f[0];
    double gk = dv(x, depth, k);
    out[0] = sq(x, vk);
    out[1] = py_nan;
    out[2] = sq(x, dv(x, sigma2 * f[2], anchor_samples * k * k) + gk * gk * vk);
}

/* stiffness_variance: sigma^2 / (n a11 (1 - rho^2)), (1 - rho^2) left out for
 * a fit of k alone (b held). */
static inline double stiffness_variance(double sigma2, double n, double a11, const Fit *fit)
{
    return sigma2 / (n * a11 * (fit->has_rho ? 1.0 - fit->rho * fit->rho : 1.0));
}

/* fit_standard_errors: standard_errors, or held_damping_standard_errors for a
 * fit of k alone. */
static inline void fit_standard_errors(Ctx *x, const Fit *fit, double sigma2, double n,
                                       const double a[3], double k, double depth, double v,
                                       double anchor_samples, const double f[3],
                                       double out[3])
{
    if (fit->has_rho)
        standard_errors(x, sigma2, n, a[0], a[1], a[2], k, depth, v, anchor_samples, f, out);
    else
        held_damping_standard_errors(x, sigma2, n, a[0], k, depth, anchor_samples, f, out);
}

/* cumulative_update's loop over the axes; returns the BFGS iterations. */
static long update(Ctx *x, const double *prm, double *est, double *h, double *cnt,
                   double *stats, const double *f, const double *p, const double *v,
                   const int *touching)
{
    double noise2 = p2(x, prm[NOISE_STD]), max_k_err = prm[MAX_K_ERROR];
    double change_samples = prm[CHANGE_SAMPLES], change_threshold = prm[CHANGE_THRESHOLD];
    long total = 0;
    for (int i = 0; i < 3; i++) {
        double *st = stats + STATS_SIZE * i;
        double *hax = h + 3 * i;
        if (!touching[i]) {
            /* Contact lost: the statistics stay. */
            cnt[CONTACT_SAMPLES + i] = 0.0;
            continue;
        }
        int has = est[HAS_X + i] > 0.0;
        double fi = f[i], pi = p[i], vi = v[i];
        double n = st[N], mf = st[MEAN_F], mp = st[MEAN_P], mv = st[MEAN_V];
        double sff = st[S_FF], sfp = st[S_FP], sfv = st[S_FV], spp = st[S_PP],
               spv = st[S_PV], svv = st[S_VV];
        double test_sum = st[TEST_SUM], test_count = st[TEST_COUNT];
        double res_var = st[RESIDUAL_VARIANCE];
        double lf = st[LAST_F], lp = st[LAST_P], lv = st[LAST_V];
        double lff = st[L_FF], lfp = st[L_FP], lfv = st[L_FV], lpp = st[L_PP],
               lpv = st[L_PV], lvv = st[L_VV];
        /* (Not while a restart awaits its first gated fit.) */
        if (has && res_var >= 0.0 && n >= 3.0 + MIN_TEST_DOF) { /* the change test */
            /* The residual's predictive variance: sigma^2 (1 + 1/n + d'(n A)^-1 d). */
            double d1 = pi - mp, d2 = vi - mv;
            double det = spp * svv - spv * spv;
            double var = 0.0;
            if (det > 0.0) {
                double m = py_max(res_var, noise2);
                double lev = 1.0 + dv(x, 1.0, n);
                var = m * (lev + dv(x, svv * d1 * d1 - 2.0 * spv * d1 * d2 + spp * d2 * d2,
                                   det));
            }
            double e = fi - est[K_X + i] * (pi - est[PE_X + i]) - est[B_X + i] * vi;
            if (var > 0.0) {
                test_sum += dv(x, e * e, var);
                test_count += 1.0;
            }
            if (test_count >= change_samples) {
                if (test_sum > change_threshold) { /* restart */
                    n = mf = mp = mv = sff = sfp = sfv = spp = spv = svv = 0.0;
                    lff = lfp = lfv = lpp = lpv = lvv = 0.0;
                    res_var = AWAITING_FIT;
                    cnt[RESTARTS] += 1.0;
                }
                test_sum = test_count = 0.0;
            }
        }
        /* Welford: the means and the sums of products of deviations. */
        n += 1.0;
        double df = fi - mf, dp = pi - mp, dvl = vi - mv;
        mf = mf + dv(x, df, n);
        mp = mp + dv(x, dp, n);
        mv = mv + dv(x, dvl, n);
        double ef = fi - mf, ep = pi - mp, ev = vi - mv;
        sff += df * ef;
        sfp += df * ep;
        sfv += df * ev;
        spp += dp * ep;
        spv += dp * ev;
        svv += dvl * ev;
        if (n > 1.0) { /* the lag-one sums, about the current means */
            lf = lf - mf;
            lp = lp - mp;
            lv = lv - mv;
            lff += ef * lf;
            lfp += 0.5 * (ef * lp + ep * lf);
            lfv += 0.5 * (ef * lv + ev * lf);
            lpp += ep * lp;
            lpv += 0.5 * (ep * lv + ev * lp);
            lvv += ev * lv;
        }
        st[N] = n;
        st[MEAN_F] = mf;
        st[MEAN_P] = mp;
        st[MEAN_V] = mv;
        st[S_FF] = sff;
        st[S_FP] = sfp;
        st[S_FV] = sfv;
        st[S_PP] = spp;
        st[S_PV] = spv;
        st[S_VV] = svv;
        st[TEST_SUM] = test_sum;
        st[TEST_COUNT] = test_count;
        st[RESIDUAL_VARIANCE] = res_var;
        st[LAST_F] = fi;
        st[LAST_P] = pi;
        st[LAST_V] = vi;
        st[L_FF] = lff;
        st[L_FP] = lfp;
        st[L_FV] = lfv;
        st[L_PP] = lpp;
        st[L_PV] = lpv;
        st[L_VV] = lvv;
        cnt[CONTACT_SAMPLES + i] = n;
        if (n < 3.0)
            continue; /* fewer than three contact samples: nothing to fit yet */
        double c = dv(x, sff, n), g[2] = {dv(x, sfp, n), dv(x, sfv, n)};
        double a[3] = {dv(x, spp, n), dv(x, spv, n), dv(x, svv, n)};
        double a11 = a[0], a12 = a[1], a22 = a[2];
        Fit fit;
        int ok = 0;
        long it = 0;
        if (!has && (noise2 > 0.0 || n >= 3.0 + MIN_GATE_DOF))
            ok = fit_held_damping(x, prm, a, g, c, est[B_X + i], hax, cnt, n, 3.0, noise2,
                                  &fit);
        if (!ok)
            ok = fit_quadratic(x, prm, a, g, c, est[K_X + i], est[B_X + i], hax, !has, cnt,
                               !(has || noise2 == 0.0), n, 3.0, noise2, max_k_err, !has,
                               &fit, &it);
        total += it;
        if (!ok)
            continue; /* nothing to identify z from, or a fit rejected: hold */
        /* The residual variance with n - 3 degrees of freedom (n - 2 with b held). */
        double dof = fit.has_rho ? 3.0 : 2.0;
        double residual = n > dof ? dv(x, fit.j * n, n - dof) : py_nan;
        double sigma2 = n > dof ? py_max(residual, noise2)
                                : (noise2 != 0.0 ? noise2 : py_nan);
        if (!has || res_var < 0.0) { /* the first fit's gate, and a restart's */
            if (noise2 == 0.0 && n < 3.0 + MIN_GATE_DOF)
                continue;
            double lhs = dv(x, sigma2, n * a11 * (fit.has_rho ? 1.0 - fit.rho * fit.rho : 1.0));
            if (lhs > p2(x, max_k_err * fit.k))
                continue;
        }
        est[K_X + i] = fit.k;
        est[B_X + i] = fit.b;
        est[PE_X + i] = mp - dv(x, mf - fit.b * mv, fit.k); /* eq. (9) */
        est[HAS_X + i] = 1.0;
        double s6[6] = {sff, sfp, sfv, spp, spv, svv};
        double l6[6] = {lff, lfp, lfv, lpp, lpv, lvv};
        double inflation[3], se[3];
        lag_one_inflation(x, fit.k, fit.b, s6, l6, inflation);
        if (fit.has_rho)
            standard_errors(x, sigma2, n, a11, a12, a22, fit.k, mp - est[PE_X + i], mv, n,
                            inflation, se);
        else
            held_damping_standard_errors(x, sigma2, n, a11, fit.k, mp - est[PE_X + i], n,
                                         inflation, se);
        est[K_STD_X + i] = se[0];
        est[B_STD_X + i] = se[1];
        est[PE_STD_X + i] = se[2];
        st[RESIDUAL_VARIANCE] = n > dof ? residual : 0.0;
        hax[0] = fit.h[0];
        hax[1] = fit.h[1];
        hax[2] = fit.h[2];
        cnt[FITS] += 1.0;
    }
    return total;
}

/* math.nan and math.hypot, which the arithmetic uses (with the GIL held);
 * 0, or -1 with the Python error set. */
static int cumulative_init(void)
{
    PyObject *math = PyImport_ImportModule("math");
    if (math == NULL)
        return -1;
    PyObject *nan = PyObject_GetAttrString(math, "nan");
    PyObject *hypot_ = PyObject_GetAttrString(math, "hypot");
    Py_DECREF(math);
    if (nan == NULL || hypot_ == NULL) {
        Py_XDECREF(nan);
        Py_XDECREF(hypot_);
        return -1;
    }
    py_nan = PyFloat_AsDouble(nan);
    Py_DECREF(nan);
    Py_XDECREF(py_hypot);
    py_hypot = hypot_;
    return 0;
}

/* The layouts compiled in (the enums' orders) and the constants, as the
 * module m's ESTIMATE, PARAMETERS, COUNTERS, STATISTICS and CONSTANTS, for
 * the Python side to check against its views; 0, or -1 with the Python error
 * set. */
static int cumulative_add_layouts(PyObject *m)
{
    PyObject *layout[5] = {
        Py_BuildValue("(ssssssss)", "k", "b", "p_e", "p_fd", "has_estimate", "k_std", "b_std",
                      "p_e_std"),
        Py_BuildValue("(ssssssssssssssss)", "delta1", "delta2", "epsilon", "max_iterations",
                      "min_position_excitation", "min_velocity_excitation",
                      "min_decorrelation", "force_noise_std", "max_stiffness_error",
                      "outlier_threshold", "max_consecutive_outliers", "anchor_mean",
                      "reject_repeated_readings", "regressor_lowpass", "change_samples",
                      "change_threshold"),
        Py_BuildValue("(ssssssss)", "contact_samples_x", "contact_samples_y",
                      "contact_samples_z", "fits", "iterations", "rejected",
                      "outliers_in_a_row", "restarts"),
        Py_BuildValue("(ssssssssssssssssssssss)", "n", "mean_f", "mean_p", "mean_v", "s_ff",
                      "s_fp", "s_fv", "s_pp", "s_pv", "s_vv", "test_sum", "test_count",
                      "residual_variance", "last_f", "last_p", "last_v", "l_ff", "l_fp",
                      "l_fv", "l_pp", "l_pv", "l_vv"),
        Py_BuildValue("(ddddd)", MIN_TEST_DOF, MIN_GATE_DOF, NESTED_CHI2, MAX_LAG_PRODUCT,
                      AWAITING_FIT),
    };
    const char *names[5] = {"ESTIMATE", "PARAMETERS", "COUNTERS", "STATISTICS", "CONSTANTS"};
    for (int j = 0; j < 5; j++) {
        if (layout[j] == NULL || PyModule_AddObject(m, names[j], layout[j]) < 0) {
            for (int r = j; r < 5; r++)
                Py_XDECREF(layout[r]);
            return -1;
        }
    }
    return 0;
}

#ifndef CUMULATIVE_ARITHMETIC_ONLY

/* Read a list of floats (at least size of them). */
static int read_list(PyObject *list, const char *name, double *out, Py_ssize_t size)
{
    if (!PyList_Check(list) || PyList_GET_SIZE(list) < size) {
        PyErr_Format(PyExc_TypeError, "%s: a list of at least %zd floats", name, size);
        return -1;
    }
    for (Py_ssize_t j = 0; j < size; j++) {
        double d = PyFloat_AsDouble(PyList_GET_ITEM(list, j));
        if (d == -1.0 && PyErr_Occurred())
            return -1;
        out[j] = d;
    }
    return 0;
}

/* Write out[0:size] to the list, floats in place of its entries. */
static int write_list(PyObject *list, const double *values, Py_ssize_t size)
{
    for (Py_ssize_t j = 0; j < size; j++) {
        PyObject *old = PyList_GET_ITEM(list, j);
        if (PyFloat_CheckExact(old) && PyFloat_AS_DOUBLE(old) == values[j]
            && signbit(PyFloat_AS_DOUBLE(old)) == signbit(values[j]))
            continue; /* (the same value: keep the object) */
        PyObject *item = PyFloat_FromDouble(values[j]);
        if (item == NULL)
            return -1;
        PyList_SetItem(list, j, item);
    }
    return 0;
}

PyDoc_STRVAR(update_doc,
"update(prm, est, h, cnt, stats, f, p, v, touching, min_stiffness) -> iterations\n\n"
"systems.impedance_fit.cumulative_update's arithmetic, the same to the bit: prm\n"
"(PARAMETERS), est (ESTIMATE per axis), h (B^-1 per axis), cnt (COUNTERS)\n"
"and stats (STATISTICS per axis) are lists, est, h, cnt and stats updated in place;\n"
"f, p, v the sample's three axes; touching three truths. Returns the BFGS\n"
"iterations (the sum over the axes).");

static PyObject *py_update(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 10) {
        PyErr_SetString(PyExc_TypeError, "update takes 10 arguments");
        return NULL;
    }
    double prm[PRM_SIZE], est[EST_SIZE], h[H_SIZE], cnt[CNT_SIZE], stats[3 * STATS_SIZE];
    double f[3], p[3], v[3];
    int touching[3];
    if (read_list(args[0], "prm", prm, PRM_SIZE) || read_list(args[1], "est", est, EST_SIZE)
        || read_list(args[2], "h", h, H_SIZE) || read_list(args[3], "cnt", cnt, CNT_SIZE)
        || read_list(args[4], "stats", stats, 3 * STATS_SIZE)
        || read_list(args[5], "f", f, 3) || read_list(args[6], "p", p, 3)
        || read_list(args[7], "v", v, 3))
        return NULL;
    if (!PyList_Check(args[8]) || PyList_GET_SIZE(args[8]) < 3) {
        PyErr_SetString(PyExc_TypeError, "touching: a list of three truths");
        return NULL;
    }
    for (int j = 0; j < 3; j++) {
        int t = PyObject_IsTrue(PyList_GET_ITEM(args[8], j));
        if (t < 0)
            return NULL;
        touching[j] = t;
    }
    Ctx x = {NULL, NULL, 0, PyFloat_AsDouble(args[9])};
    if (x.min_stiffness == -1.0 && PyErr_Occurred())
        return NULL;
    long total = update(&x, prm, est, h, cnt, stats, f, p, v, touching);
    if (x.type != NULL) {
        if (x.erange) {
            errno = ERANGE;
            PyErr_SetFromErrno(x.type);
        } else {
            PyErr_SetString(x.type, x.message);
        }
        return NULL;
    }
    if (write_list(args[1], est, EST_SIZE) || write_list(args[2], h, H_SIZE)
        || write_list(args[3], cnt, CNT_SIZE) || write_list(args[4], stats, 3 * STATS_SIZE))
        return NULL;
    return PyLong_FromLong(total);
}

static PyMethodDef methods[] = {
    {"update", (PyCFunction)(void (*)(void))py_update, METH_FASTCALL, update_doc},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "systems._cumulative",
    "The cumulative mode's per-sample arithmetic of BfgsImpedanceEstimator, compiled.",
    -1, methods,
};

PyMODINIT_FUNC PyInit__cumulative(void)
{
    if (cumulative_init() < 0)
        return NULL;
    PyObject *m = PyModule_Create(&module);
    if (m == NULL)
        return NULL;
    if (cumulative_add_layouts(m) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}

#endif /* CUMULATIVE_ARITHMETIC_ONLY */

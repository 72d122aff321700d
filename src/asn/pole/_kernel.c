/* asn.pole._kernel: the pole experiment's runs in C, a CPython extension.

   Built by the package's build (setup.py, an optional extension: without a
   C compiler the package installs without it and the numpy lanes run).
   The same arithmetic as the numpy lanes of asn.experiments.pole.run_batch,
   in the same order; asn/pole/kernel.py says how, and the tests hold the two
   equal.  Compile with floating-point contraction off (no fused multiply-add),
   as setup.py does, or the trial lengths would part from numpy's.
   Ports no FORTH block. */

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <math.h>
#include <stdint.h>
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

/* k: the constants, in the order of asn.experiments.pole.constants() */
enum { G, MP, MT, HL, PM, FM, MUC, MUP, TAU, FT, FX, FA,
       XE0, XE1, XDE0, XDE1, TE0, TE1, TE2, TE3, TE4, TDE0, TDE1,
       ALPHA, DELTA, SIGMA, BETA, GAMMA, LAM, ALPHAQ, GAMMAQ, EPS, NK };

static int64_t slot(double v, const double *edges, int n)
{
    int64_t count = 0;
    for (int i = 0; i < n; i++) count += (v >= edges[i]);
    return count;
}

static int64_t box(const double *k, const double *s)
{
    if (s[0] < -k[FX] || s[0] > k[FX] || s[2] < -k[FA] || s[2] > k[FA]) return -1;
    return slot(s[0], k + XE0, 2) + 3 * slot(s[1], k + XDE0, 2)
         + 9 * slot(s[2], k + TE0, 5) + 54 * slot(s[3], k + TDE0, 2);
}

static void plant(const double *k, double *s, int action)
{
    double force = k[FM] * (double)action;
    double sin_t = sin(s[2]), cos_t = cos(s[2]);
    double cart_friction = k[MUC] * (double)((s[1] > 0) - (s[1] < 0));
    double push = (-force - k[PM] * s[3] * s[3] * sin_t + cart_friction) / k[MT];
    double hinge = k[MUP] * s[3] / k[PM];
    double inertia = k[HL] * (k[FT] - k[MP] * cos_t * cos_t / k[MT]);
    double theta_acc = (k[G] * sin_t + cos_t * push - hinge) / inertia;
    double swing = k[PM] * (s[3] * s[3] * sin_t - theta_acc * cos_t);
    double x_acc = (force + swing - cart_friction) / k[MT];
    double x = s[0] + k[TAU] * s[1], x_dot = s[1] + k[TAU] * x_acc;
    double theta = s[2] + k[TAU] * s[3], theta_dot = s[3] + k[TAU] * theta_acc;
    s[0] = x; s[1] = x_dot; s[2] = theta; s[3] = theta_dot;
}

/* A step's trial bookkeeping, c as in pole_run: count the step; at a failure
   record the trial's length, restart the cart at rest in start_box and forget
   the boxes seen; at the cap fill the trials left with it; then the next box. */
static void end_step(int64_t *c, int64_t *lengths, int64_t trials, int64_t cap, int64_t next_box,
                     int terminal, double *s, int64_t *seen, int64_t *flag)
{
    c[2] += 1;
    if (terminal) {
        lengths[c[1]] = c[2];
        c[1] += 1;
        c[2] = 0;
        s[0] = s[1] = s[2] = s[3] = 0.0;
        for (int64_t j = 0; j < c[4]; j++) flag[seen[j]] = 0;
        c[4] = 0;
    }
    if (c[2] >= cap) {
        for (int64_t t = c[1]; t < trials; t++) lengths[t] = cap;
        c[3] = 1;
    }
    if (c[1] >= trials) c[3] = 1;
    c[0] = next_box;
}

/* learner: 0 ase-ace, 1 ase, 2 q, 3 random.  c: box, trial, steps, done,
   and the count of boxes in `seen` (the boxes visited since the last failure:
   every other box has a zero trace, so the sums over boxes skip them and
   give the same numbers as the dense sums of the numpy lanes).
   Returns the rows of draws used; stops early when the run is over. */
static int64_t pole_run(int learner, const double *k, const double *draws, int64_t rows, int width,
              double *s, double *w, double *e, double *v, double *xbar, double *q,
              int64_t *c, int64_t *lengths, int64_t trials, int64_t cap, int64_t n, int64_t start_box,
              int64_t *seen, int64_t *flag)
{
    int64_t r;
    (void)n;
#if defined(__SSE2__)
    unsigned int csr = _mm_getcsr();
    _mm_setcsr(csr | 0x8040);         /* flush subnormal numbers to zero, for speed */
#endif
    for (r = 0; r < rows && !c[3]; r++) {
        const double *d = draws + r * width;
        int64_t b = c[0];
        int y;
        if (!flag[b]) { flag[b] = 1; seen[c[4]++] = b; }
        if (learner <= 1) {
            double act = w[b] + k[SIGMA] * d[0];
            y = act >= 0.0 ? 1 : -1;
            e[b] += (1.0 - k[DELTA]) * (double)y;
        } else if (learner == 2) {
            double q0 = q[2 * b], q1 = q[2 * b + 1];
            int explore = (d[0] < k[EPS]) || (q1 == q0);
            int right = explore ? (d[1] < 0.5) : (q1 > q0);
            y = right ? 1 : -1;
        } else {
            y = d[0] < 0.5 ? 1 : -1;
        }
        plant(k, s, y);
        int64_t nb = box(k, s);
        int terminal = nb < 0;
        double rf = terminal ? -1.0 : 0.0;
        if (learner == 0) {
            xbar[b] += 1.0 - k[LAM];
            double old_p = v[b];
            double p = terminal ? 0.0 : v[nb];
            double r_hat = rf + k[GAMMA] * p - old_p;
            double step_v = k[BETA] * r_hat, decay = terminal ? 0.0 : k[LAM];
            for (int64_t j = 0; j < c[4]; j++) v[seen[j]] += step_v * xbar[seen[j]];
            for (int64_t j = 0; j < c[4]; j++) xbar[seen[j]] *= decay;
            rf = r_hat;
        }
        if (learner <= 1) {
            double step_w = k[ALPHA] * rf, decay = terminal ? 0.0 : k[DELTA];
            for (int64_t j = 0; j < c[4]; j++) w[seen[j]] += step_w * e[seen[j]];
            for (int64_t j = 0; j < c[4]; j++) e[seen[j]] *= decay;
        } else if (learner == 2) {
            int64_t a = y > 0, ahead_box = terminal ? 0 : nb;
            double q0 = q[2 * ahead_box], q1 = q[2 * ahead_box + 1];
            double ahead = q0 >= q1 ? q0 : q1;
            double target = rf + k[GAMMAQ] * (terminal ? 0.0 : ahead);
            double old = q[2 * b + a];
            q[2 * b + a] = old + k[ALPHAQ] * (target - old);
        }
        end_step(c, lengths, trials, cap, terminal ? start_box : nb, terminal, s, seen, flag);
    }
#if defined(__SSE2__)
    _mm_setcsr(csr);
#endif
    return r;
}

/* == the fixed-point learners of asn.pole.fixed: 16-bit cells ============= */

static int16_t wrap(int64_t n) { return (int16_t)(uint16_t)(n & 0xFFFF); }

/* `*E` with d = er - (ea + eb) given as its case and power (asn.cells.scalar.scaling) */
static int16_t star_e(int64_t a, int64_t b, int kind, int64_t power)
{
    if (kind > 0) return wrap((a * b) / power);  /* C's division truncates toward zero */
    if (kind == 0) return wrap(a * b);
    return wrap(a * (int64_t)wrap(b * power));
}

/* fk: the cells and the *E cases of asn.pole.fixed, in the order of asn.experiments.pole.fixed_constants() */
enum { ONE_, DELTA_, BETA_, GAMMA_, LAM_, ALPHA_, FAIL_, ESTEP_, XBSTEP_, TONOISE_,
       AR_K, AR_P, DW_K, DW_P, ED_K, ED_P, GP_K, GP_P, BR_K, BR_P, DV_K, DV_P,
       XD_K, XD_P, NFK };

/* learner: 0 ase-ace, 1 ase; the rest as pole_run, the noise GAUSS cells. */
static int64_t pole_run_fixed(int learner, const double *k, const int64_t *fk, const int16_t *noise, int64_t rows,
                    double *s, int16_t *w, int16_t *e, int16_t *v, int16_t *xbar,
                    int64_t *c, int64_t *lengths, int64_t trials, int64_t cap, int64_t start_box,
                    int64_t *seen, int64_t *flag)
{
    int64_t r;
    for (r = 0; r < rows && !c[3]; r++) {
        int64_t b = c[0];
        if (!flag[b]) { flag[b] = 1; seen[c[4]++] = b; }
        int64_t act = (int64_t)w[b] * fk[TONOISE_] * fk[ONE_] + (int64_t)noise[r];
        int y = act >= 0 ? 1 : -1;
        e[b] = wrap((int64_t)e[b] + fk[ESTEP_] * y);
        plant(k, s, y);
        int64_t nb = box(k, s);
        int terminal = nb < 0;
        int64_t rf = terminal ? fk[FAIL_] : 0;
        if (learner == 0) {
            xbar[b] = wrap((int64_t)xbar[b] + fk[XBSTEP_]);
            int64_t old_p = v[b];
            int64_t p = terminal ? 0 : v[nb];
            int64_t r_hat = wrap(rf + star_e(fk[GAMMA_], p, fk[GP_K], fk[GP_P]) - old_p);
            int64_t br = star_e(fk[BETA_], r_hat, fk[BR_K], fk[BR_P]);
            for (int64_t j = 0; j < c[4]; j++) {
                int64_t i = seen[j];
                v[i] = wrap((int64_t)v[i] + star_e(br, xbar[i], fk[DV_K], fk[DV_P]));
                xbar[i] = terminal ? 0 : star_e(xbar[i], fk[LAM_], fk[XD_K], fk[XD_P]);
            }
            rf = r_hat;
        }
        int64_t ar = star_e(fk[ALPHA_], rf, fk[AR_K], fk[AR_P]);
        for (int64_t j = 0; j < c[4]; j++) {
            int64_t i = seen[j];
            w[i] = wrap((int64_t)w[i] + star_e(ar, e[i], fk[DW_K], fk[DW_P]));
            e[i] = terminal ? 0 : star_e(e[i], fk[DELTA_], fk[ED_K], fk[ED_P]);
        }
        end_step(c, lengths, trials, cap, terminal ? start_box : nb, terminal, s, seen, flag);
    }
    return r;
}


/* == the Python interface ================================================
   Each array is passed as its address (numpy's array.ctypes.data) by
   asn.experiments.pole, which owns the arrays, their types and their sizes;
   the loops run without the GIL, so threads run runs side by side. */

#define P(type, address) ((type)(uintptr_t)(address))

static PyObject *py_run(PyObject *self, PyObject *args)
{
    int learner, width;
    unsigned long long k, draws, s, w, e, v, xbar, q, c, lengths, seen, flag;
    long long rows, trials, cap, n, start_box, used;
    (void)self;
    if (!PyArg_ParseTuple(args, "iKKLiKKKKKKKKLLLLKK", &learner, &k, &draws, &rows, &width,
                          &s, &w, &e, &v, &xbar, &q, &c, &lengths, &trials, &cap, &n,
                          &start_box, &seen, &flag))
        return NULL;
    Py_BEGIN_ALLOW_THREADS
    used = pole_run(learner, P(const double *, k), P(const double *, draws), rows, width,
                    P(double *, s), P(double *, w), P(double *, e), P(double *, v),
                    P(double *, xbar), P(double *, q), P(int64_t *, c), P(int64_t *, lengths),
                    trials, cap, n, start_box, P(int64_t *, seen), P(int64_t *, flag));
    Py_END_ALLOW_THREADS
    return PyLong_FromLongLong(used);
}

static PyObject *py_run_fixed(PyObject *self, PyObject *args)
{
    int learner;
    unsigned long long k, fk, noise, s, w, e, v, xbar, c, lengths, seen, flag;
    long long rows, trials, cap, start_box, used;
    (void)self;
    if (!PyArg_ParseTuple(args, "iKKKLKKKKKKKLLLKK", &learner, &k, &fk, &noise, &rows, &s, &w,
                          &e, &v, &xbar, &c, &lengths, &trials, &cap, &start_box, &seen, &flag))
        return NULL;
    Py_BEGIN_ALLOW_THREADS
    used = pole_run_fixed(learner, P(const double *, k), P(const int64_t *, fk),
                          P(const int16_t *, noise), rows, P(double *, s), P(int16_t *, w),
                          P(int16_t *, e), P(int16_t *, v), P(int16_t *, xbar), P(int64_t *, c),
                          P(int64_t *, lengths), trials, cap, start_box, P(int64_t *, seen),
                          P(int64_t *, flag));
    Py_END_ALLOW_THREADS
    return PyLong_FromLongLong(used);
}

static PyMethodDef methods[] = {
    {"run", py_run, METH_VARARGS, "pole_run: one float run, a block of draws at a time"},
    {"run_fixed", py_run_fixed, METH_VARARGS,
     "pole_run_fixed: one fixed-point run, a block of GAUSS cells at a time"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "asn.pole._kernel",
    "The pole experiment's runs in C (see asn.pole.kernel).", -1, methods,
};

PyMODINIT_FUNC PyInit__kernel(void) { return PyModule_Create(&module); }

/* asn.batch._general: STEPS' loop body of the general lanes (block 317) in C,
   for a chunk of machines, k steps a call.  A CPython extension.

   Ports, for the configurations asn.batch.compiled.covers accepts, SENSE
   (block 313: the ramps of the position, of the goal with goal inputs, of
   the velocity with the velocity actuators, CLAMPed), CALC-ACT and CELLNC
   (block 305) with GAUSS and RANDOM (block 303), ACT in the four actuator
   modes and EVAL (block 313), REINF with the evaluation schedules every
   step, every K and at the goal, UPDATE-WS (block 306), TRACES (block 308)
   and what STEPS records; the same arithmetic as asn.batch.general's numpy
   words, in fixed point (16-bit cells that wrap at every + - *, star-slash
   toward zero) or in float64 (IEEE double, the numpy lane's operations in
   its order; built with -ffp-contract=off, so no fused multiply-add).  The
   tests hold the two lanes equal, array for array.

   Structure of arrays, machines innermost: the chunk's own rows (stride k)
   are stepped a block of BLOCK machines at a time, every step of the call
   before the next block, each word a loop over the block's machines (so it
   vectorises).  The same body is compiled for several instruction sets
   (GCC/Clang target attributes; one plain build elsewhere), chosen by name
   at run time as asn.cells._step1982's is.  Built by the package's build
   (setup.py, an optional extension: without a C compiler the numpy lanes
   run). */

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <stdint.h>
#include <string.h>

#if defined(_MSC_VER) && !defined(__clang__)
#define restrict __restrict
#endif

#if defined(__GNUC__) || defined(__clang__)
#define INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define INLINE __forceinline
#else
#define INLINE inline
#endif

typedef int16_t cell;

enum { BLOCK = 256, MAX_JOINTS = 8 };
enum { INCREMENT, VARIABLE, VELOCITY, ACCELERATION };
enum { EVERY_STEP, EVERY_K, AT_GOAL };
enum { RANGE = 100, GOAL_PAYOFF = 100, FAILURE_PAYOFF = -100 };

/* The configuration and the call, as asn.batch.compiled passes them. */
typedef struct {
    int64_t joints, inputs, k, n, every, lo, total, start;
    int64_t actuator, max_step, speed_limit, goal_inputs, evaluation, eval_every;
    int64_t goal_radius, step_cost;
} params_t;
enum { N_PARAMS = 16 };

/* The chunk's arrays, rows of k machines (cells int16 or float64, as the
   lane holds them); RND int64; C, STD, STEPSIZE and the goal cells in both;
   the recording's arrays (rows, total, joints) and (rows, total), or NULL. */
typedef struct {
    void *pos, *vel, *w, *x, *s, *y, *p, *pold, *r;
    cell *goal, *c, *std, *step;
    int64_t *rnd;
    void *rec_pos, *rec_p, *rec_r;
    double *rec_d2;
} arrays_t;
enum { N_ADDRESSES = 18 };

/* A block's scratch: the activations S + GAUSS and RND, per cell. */
typedef struct {
    cell q[MAX_JOINTS][BLOCK];
    double a[MAX_JOINTS][BLOCK];
    int32_t sum[BLOCK];
    uint16_t rnd[BLOCK];
} scratch_t;

#define CLAMP(v) ((v) < 0 ? 0 : (v) > 100 ? 100 : (v)) /* block 313's CLAMP */

/* np.clip's order: below lo is lo, then above hi is hi (NaN and -0.0 kept). */
static INLINE double clip(double v, double lo, double hi)
{
    double t = v < lo ? lo : v;
    return t > hi ? hi : t;
}

static INLINE cell clip_cell(cell v, cell lo, cell hi)
{
    cell t = v < lo ? lo : v;
    return t > hi ? hi : t;
}

/* DIST (eight `100 CHOOSE`, each after a RANDOM), RND moved. */
static INLINE cell dist_of(uint16_t *rnd)
{
    uint16_t r = *rnd;
    cell dist = 0;
    for (int d = 0; d < 8; d++) {
        r = (uint16_t)(r * 31421u + 6927u);
        dist = (cell)(dist + (cell)(((uint32_t)r * 100u) >> 16));
    }
    *rnd = r;
    return dist;
}

/* Is this step's payoff read (asn.core.evaluation.reads)? */
static INLINE int reads(const params_t *pr, int64_t t)
{
    if (pr->evaluation != EVERY_K) return 1;
    return (uint16_t)(pr->start + t) % (uint16_t)pr->eval_every == 0;
}

#define ROW(type, base, row) ((type *)(base) + (size_t)(row) * (size_t)k + m0)

/* -- fixed point ---------------------------------------------------------------- */

/* SENSE's two ramps of the cells `from` into rows 2i, 2i+1 of x:
   `p -100 75 star-slash 25 + CLAMP`, `p 100 75 star-slash 25 + CLAMP`
   (q in float32, exact: see asn.cells._step1982). */
static INLINE void fixed_ramps(cell *restrict x0, cell *restrict x1, const cell *restrict p,
                               int len)
{
    for (int m = 0; m < len; m++) {
        cell q = (cell)(int32_t)((float)p[m] * 100.0f / 75.0f);
        cell down = (cell)(25 - q), up = (cell)(q + 25);
        x0[m] = CLAMP(down);
        x1[m] = CLAMP(up);
    }
}

static INLINE void fixed_goal_inputs(const params_t *pr, const arrays_t *ar, int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints;
    for (int64_t i = 0; i < J; i++)
        fixed_ramps(ROW(cell, ar->x, 2 * J + 2 * i), ROW(cell, ar->x, 2 * J + 2 * i + 1),
                    ROW(cell, ar->goal, i), len);
}

static INLINE void fixed_sense(const params_t *pr, const arrays_t *ar, int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints;
    for (int64_t i = 0; i < J; i++)
        fixed_ramps(ROW(cell, ar->x, 2 * i), ROW(cell, ar->x, 2 * i + 1), ROW(cell, ar->pos, i),
                    len);
    if (pr->actuator != VELOCITY && pr->actuator != ACCELERATION) return;
    int64_t at = (pr->goal_inputs ? 4 : 2) * J;
    double limit = (double)pr->speed_limit;
    /* `v -+50 L star-slash 50 + CLAMP`; the quotient in float64 is exact: the
       product is, and the quotient (under 2^21) is at least 1/L from the next
       integer past its truncation, more than a float64 step there */
    for (int64_t i = 0; i < J; i++) {
        cell *restrict x0 = ROW(cell, ar->x, at + 2 * i);
        cell *restrict x1 = ROW(cell, ar->x, at + 2 * i + 1);
        const cell *restrict v = ROW(cell, ar->vel, i);
        for (int m = 0; m < len; m++) {
            cell q = (cell)(int32_t)((double)v[m] * 50.0 / limit);
            cell down = (cell)(50 - q), up = (cell)(q + 50);
            x0[m] = CLAMP(down);
            x1[m] = CLAMP(up);
        }
    }
}

/* CALC-ACT: S_j = the wrapped sum of `W X 100 star-slash` (float32, exact for
   inputs 0..100), GAUSS, the activation q = S + GAUSS and Y's sign. */
static INLINE void fixed_calc_act(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                                  int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints, N = pr->inputs;
    const cell *restrict std = ROW(cell, ar->std, 0);
    for (int64_t j = 0; j < J; j++) {
        int32_t *restrict sum = sc->sum;
        for (int m = 0; m < len; m++) sum[m] = 0;
        for (int64_t i = 0; i < N; i++) {
            const cell *restrict w = ROW(cell, ar->w, j * N + i), *restrict x = ROW(cell, ar->x, i);
            for (int m = 0; m < len; m++)
                sum[m] += (int32_t)((float)w[m] * (float)x[m] / 100.0f);
        }
        cell *restrict s = ROW(cell, ar->s, j), *restrict sg = ROW(cell, ar->y, j);
        cell *restrict q = sc->q[j];
        uint16_t *restrict rnd = sc->rnd;
        for (int m = 0; m < len; m++) {
            s[m] = (cell)sum[m];
            cell dist = dist_of(&rnd[m]);
            cell spread = (cell)(int32_t)((float)(cell)(dist - 400) * 122.0f / 100.0f);
            cell noise = (cell)(int32_t)((float)spread * (float)std[m] / 100.0f); /* GAUSS */
            cell a = (cell)(s[m] + noise);
            q[m] = a;
            sg[m] = (cell)((a > 0) - (a < 0)); /* Y / 1.00 */
        }
    }
}

/* ACT in the actuator's mode: the drive `Y 1 YEXP 0 0 *E STEPSIZE *` or
   `a s 100 star-slash`, then p and v as asn.core.actuators' table. */
static INLINE void fixed_act(const params_t *pr, const arrays_t *ar, const scratch_t *restrict sc,
                             int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints;
    const cell *restrict step = ROW(cell, ar->step, 0);
    cell most = (cell)pr->max_step, limit = (cell)pr->speed_limit;
    for (int64_t i = 0; i < J; i++) {
        cell *restrict pos = ROW(cell, ar->pos, i), *restrict vel = ROW(cell, ar->vel, i);
        const cell *restrict sg = ROW(cell, ar->y, i);
        const cell *restrict q = sc->q[i];
        switch (pr->actuator) {
        case INCREMENT:
            for (int m = 0; m < len; m++) pos[m] = (cell)(pos[m] + (cell)(sg[m] * step[m]));
            break;
        case VARIABLE: /* `a s 100 star-slash` in float64, exact as the velocity's ramps */
            for (int m = 0; m < len; m++) {
                cell d = (cell)(int32_t)((double)q[m] * (double)step[m] / 100.0);
                pos[m] = (cell)(pos[m] + clip_cell(d, (cell)-most, most));
            }
            break;
        case VELOCITY:
            for (int m = 0; m < len; m++) {
                vel[m] = clip_cell((cell)(sg[m] * step[m]), (cell)-limit, limit);
                pos[m] = (cell)(pos[m] + vel[m]);
            }
            break;
        default: /* ACCELERATION */
            for (int m = 0; m < len; m++) {
                cell v = (cell)(vel[m] + (cell)(sg[m] * step[m]));
                vel[m] = clip_cell(v, (cell)-limit, limit);
                pos[m] = (cell)(pos[m] + vel[m]);
            }
        }
    }
}

/* EVAL, REINF by the schedule, UPDATE-WS and TRACES. */
static INLINE void fixed_learn(const params_t *pr, const arrays_t *ar, int64_t m0, int len,
                               int reading)
{
    int64_t k = pr->k, J = pr->joints, N = pr->inputs;
    cell *restrict p = ROW(cell, ar->p, 0), *restrict pold = ROW(cell, ar->pold, 0);
    cell *restrict r = ROW(cell, ar->r, 0);
    for (int m = 0; m < len; m++) p[m] = 0;
    for (int64_t i = 0; i < J; i++) { /* P = the sum of e e *, wrapped */
        const cell *restrict pos = ROW(cell, ar->pos, i), *restrict goal = ROW(cell, ar->goal, i);
        for (int m = 0; m < len; m++) {
            cell e = (cell)(pos[m] - goal[m]);
            p[m] = (cell)(p[m] + (cell)(e * e));
        }
    }
    if (pr->evaluation == AT_GOAL) { /* +100 at the goal, -100 outside, else -STEP-COST */
        int32_t radius = (int32_t)pr->goal_radius;
        for (int m = 0; m < len; m++) r[m] = (cell)-pr->step_cost;
        for (int m = 0; m < len; m++) {
            int near = 1, out = 0;
            for (int64_t i = 0; i < J; i++) {
                int32_t at = ROW(cell, ar->pos, i)[m], e = at - ROW(cell, ar->goal, i)[m];
                near &= (e < 0 ? -e : e) <= radius;
                out |= (at < 0 ? -at : at) > RANGE;
            }
            r[m] = near ? GOAL_PAYOFF : out ? FAILURE_PAYOFF : r[m];
        }
    } else if (reading) {
        for (int m = 0; m < len; m++) r[m] = (cell)(pold[m] - p[m]);
    } else {
        for (int m = 0; m < len; m++) r[m] = 0;
    }
    /* UPDATE-WS: w_ji += ((x_i y_j 100 star-slash) R *) C 10000 star-slash, that is
       the update of u = x_i R * or of -u (the cell -32768 is its own negative). */
    const cell *restrict c = ROW(cell, ar->c, 0);
    for (int64_t i = 0; i < N; i++) {
        const cell *restrict x = ROW(cell, ar->x, i);
        for (int64_t j = 0; j < J; j++) {
            cell *restrict w = ROW(cell, ar->w, j * N + i);
            const cell *restrict sg = ROW(cell, ar->y, j);
            for (int m = 0; m < len; m++) {
                cell u = (cell)(x[m] * r[m]);
                cell v = (cell)((int32_t)u * c[m] / 10000);
                cell vn = u == -32768 ? v : (cell)(-v);
                cell dw = sg[m] > 0 ? v : sg[m] < 0 ? vn : 0;
                w[m] = (cell)(w[m] + dw);
            }
        }
    }
    if (reading)
        for (int m = 0; m < len; m++) pold[m] = p[m];
}

static INLINE void fixed_body(const params_t *pr, const arrays_t *ar, scratch_t *sc, int64_t m0,
                              int len, int64_t t)
{
    fixed_sense(pr, ar, m0, len);
    fixed_calc_act(pr, ar, sc, m0, len);
    fixed_act(pr, ar, sc, m0, len);
    fixed_learn(pr, ar, m0, len, reads(pr, t));
}

/* -- float64 --------------------------------------------------------------------- */

/* The float ramps clip(0.25 - p/75, 0, 1), clip(0.25 + p/75, 0, 1). */
static INLINE void float_ramps(double *restrict x0, double *restrict x1, const double *restrict p,
                               int len)
{
    for (int m = 0; m < len; m++) {
        double t = p[m] / 75.0;
        x0[m] = clip(0.25 - t, 0.0, 1.0);
        x1[m] = clip(0.25 + t, 0.0, 1.0);
    }
}

static INLINE void float_sense(const params_t *pr, const arrays_t *ar, int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints;
    for (int64_t i = 0; i < J; i++)
        float_ramps(ROW(double, ar->x, 2 * i), ROW(double, ar->x, 2 * i + 1),
                    ROW(double, ar->pos, i), len);
    if (pr->goal_inputs) {
        for (int64_t i = 0; i < J; i++) {
            double *restrict x0 = ROW(double, ar->x, 2 * J + 2 * i);
            double *restrict x1 = ROW(double, ar->x, 2 * J + 2 * i + 1);
            const cell *restrict g = ROW(cell, ar->goal, i);
            for (int m = 0; m < len; m++) {
                double t = (double)g[m] / 75.0;
                x0[m] = clip(0.25 - t, 0.0, 1.0);
                x1[m] = clip(0.25 + t, 0.0, 1.0);
            }
        }
    }
    if (pr->actuator != VELOCITY && pr->actuator != ACCELERATION) return;
    int64_t at = (pr->goal_inputs ? 4 : 2) * J;
    double twice = (double)(2 * pr->speed_limit);
    for (int64_t i = 0; i < J; i++) { /* clip(0.5 -+ v/(2L), 0, 1) */
        double *restrict x0 = ROW(double, ar->x, at + 2 * i);
        double *restrict x1 = ROW(double, ar->x, at + 2 * i + 1);
        const double *restrict v = ROW(double, ar->vel, i);
        for (int m = 0; m < len; m++) {
            double half = v[m] / twice;
            x0[m] = clip(0.5 - half, 0.0, 1.0);
            x1[m] = clip(0.5 + half, 0.0, 1.0);
        }
    }
}

/* S_j = sum_i w_ji x_i in index order; the activation S + (DIST - 400) 1.22 STD / 10^4. */
static INLINE void float_calc_act(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                                  int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints, N = pr->inputs;
    const cell *restrict std = ROW(cell, ar->std, 0);
    for (int64_t j = 0; j < J; j++) {
        double *restrict s = ROW(double, ar->s, j);
        {
            const double *restrict w = ROW(double, ar->w, j * N);
            const double *restrict x = ROW(double, ar->x, 0);
            for (int m = 0; m < len; m++) s[m] = w[m] * x[m];
        }
        for (int64_t i = 1; i < N; i++) {
            const double *restrict w = ROW(double, ar->w, j * N + i);
            const double *restrict x = ROW(double, ar->x, i);
            for (int m = 0; m < len; m++) s[m] = s[m] + w[m] * x[m];
        }
        double *restrict a = sc->a[j], *restrict y = ROW(double, ar->y, j);
        uint16_t *restrict rnd = sc->rnd;
        for (int m = 0; m < len; m++) {
            double dist = (double)((int64_t)dist_of(&rnd[m]) - 400);
            a[m] = s[m] + dist * 1.22 * (double)std[m] / 1e4;
            y[m] = a[m] > 0 ? 1.0 : a[m] < 0 ? -1.0 : a[m] == a[m] ? 0.0 : a[m]; /* np.sign */
        }
    }
}

static INLINE void float_act(const params_t *pr, const arrays_t *ar, const scratch_t *restrict sc,
                             int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints;
    const cell *restrict step = ROW(cell, ar->step, 0);
    double most = (double)pr->max_step, limit = (double)pr->speed_limit;
    for (int64_t i = 0; i < J; i++) {
        double *restrict pos = ROW(double, ar->pos, i), *restrict vel = ROW(double, ar->vel, i);
        const double *restrict y = ROW(double, ar->y, i), *restrict a = sc->a[i];
        switch (pr->actuator) {
        case INCREMENT:
            for (int m = 0; m < len; m++) pos[m] = pos[m] + y[m] * (double)step[m];
            break;
        case VARIABLE:
            for (int m = 0; m < len; m++)
                pos[m] = pos[m] + clip(a[m] * (double)step[m], -most, most);
            break;
        case VELOCITY:
            for (int m = 0; m < len; m++) {
                vel[m] = clip(y[m] * (double)step[m], -limit, limit);
                pos[m] = pos[m] + vel[m];
            }
            break;
        default: /* ACCELERATION */
            for (int m = 0; m < len; m++) {
                vel[m] = clip(vel[m] + y[m] * (double)step[m], -limit, limit);
                pos[m] = pos[m] + vel[m];
            }
        }
    }
}

static INLINE void float_learn(const params_t *pr, const arrays_t *ar, int64_t m0, int len,
                               int reading)
{
    int64_t k = pr->k, J = pr->joints, N = pr->inputs;
    double *restrict p = ROW(double, ar->p, 0), *restrict pold = ROW(double, ar->pold, 0);
    double *restrict r = ROW(double, ar->r, 0);
    for (int64_t i = 0; i < J; i++) { /* P = the sum of the squared errors, joint by joint */
        const double *restrict pos = ROW(double, ar->pos, i);
        const cell *restrict goal = ROW(cell, ar->goal, i);
        for (int m = 0; m < len; m++) {
            double e = pos[m] - (double)goal[m];
            p[m] = i == 0 ? e * e : p[m] + e * e;
        }
    }
    if (pr->evaluation == AT_GOAL) {
        double radius = (double)pr->goal_radius;
        double otherwise = (double)-pr->step_cost;
        for (int m = 0; m < len; m++) {
            int near = 1, out = 0;
            for (int64_t i = 0; i < J; i++) {
                double at = ROW(double, ar->pos, i)[m], e = at - (double)ROW(cell, ar->goal, i)[m];
                near &= (e < 0 ? -e : e) <= radius;
                out |= (at < 0 ? -at : at) > (double)RANGE;
            }
            r[m] = near ? (double)GOAL_PAYOFF : out ? (double)FAILURE_PAYOFF : otherwise;
        }
    } else if (reading) {
        for (int m = 0; m < len; m++) r[m] = pold[m] - p[m];
    } else {
        for (int m = 0; m < len; m++) r[m] = 0.0;
    }
    const cell *restrict c = ROW(cell, ar->c, 0); /* w += x y R (C / 10^4) */
    for (int64_t j = 0; j < J; j++) {
        const double *restrict y = ROW(double, ar->y, j);
        for (int64_t i = 0; i < N; i++) {
            double *restrict w = ROW(double, ar->w, j * N + i);
            const double *restrict x = ROW(double, ar->x, i);
            for (int m = 0; m < len; m++) w[m] = w[m] + x[m] * y[m] * r[m] * ((double)c[m] / 1e4);
        }
    }
    if (reading)
        for (int m = 0; m < len; m++) pold[m] = p[m];
}

static INLINE void float_body(const params_t *pr, const arrays_t *ar, scratch_t *sc, int64_t m0,
                              int len, int64_t t)
{
    float_sense(pr, ar, m0, len);
    float_calc_act(pr, ar, sc, m0, len);
    float_act(pr, ar, sc, m0, len);
    float_learn(pr, ar, m0, len, reads(pr, t));
}

/* -- the recording, the blocks, the instruction sets ------------------------------- */

/* Row `row` of the recording for a block's machines (chunk m0.., batch lo+m0..). */
static void record(const params_t *pr, const arrays_t *ar, int is_float, int64_t row, int64_t m0,
                   int len)
{
    int64_t k = pr->k, J = pr->joints, at = row * pr->total + pr->lo + m0;
    for (int m = 0; m < len; m++) {
        double d2 = 0.0; /* the unwrapped sum of squared errors, joint by joint */
        for (int64_t i = 0; i < J; i++) {
            double at_i = is_float ? ROW(double, ar->pos, i)[m] : (double)ROW(cell, ar->pos, i)[m];
            double e = at_i - (double)ROW(cell, ar->goal, i)[m];
            d2 = i == 0 ? e * e : d2 + e * e;
            if (ar->rec_pos && is_float) ((double *)ar->rec_pos)[J * (at + m) + i] = at_i;
            if (ar->rec_pos && !is_float) ((cell *)ar->rec_pos)[J * (at + m) + i] = (cell)at_i;
        }
        if (ar->rec_d2) ar->rec_d2[at + m] = d2;
        if (is_float) {
            if (ar->rec_p) ((double *)ar->rec_p)[at + m] = ROW(double, ar->p, 0)[m];
            if (ar->rec_r) ((double *)ar->rec_r)[at + m] = ROW(double, ar->r, 0)[m];
        } else {
            if (ar->rec_p) ((cell *)ar->rec_p)[at + m] = ROW(cell, ar->p, 0)[m];
            if (ar->rec_r) ((cell *)ar->rec_r)[at + m] = ROW(cell, ar->r, 0)[m];
        }
    }
}

/* n steps of every machine of the chunk, a block at a time. */
#define RUN(name, body, goal_setup)                                                           \
    static INLINE void name(const params_t *pr, const arrays_t *ar, scratch_t *sc, int is_float) \
    {                                                                                          \
        int recorded = ar->rec_pos || ar->rec_p || ar->rec_r || ar->rec_d2;                    \
        for (int64_t m0 = 0; m0 < pr->k; m0 += BLOCK) {                                        \
            int len = (int)(pr->k - m0 < BLOCK ? pr->k - m0 : BLOCK);                          \
            for (int m = 0; m < len; m++) sc->rnd[m] = (uint16_t)ar->rnd[m0 + m];              \
            if (pr->goal_inputs) goal_setup(pr, ar, m0, len);                                  \
            for (int64_t t = 1; t <= pr->n; t++) {                                             \
                body(pr, ar, sc, m0, len, t);                                                  \
                if (pr->every > 0 && t % pr->every == 0 && recorded)                           \
                    record(pr, ar, is_float, t / pr->every - 1, m0, len);                      \
            }                                                                                  \
            for (int m = 0; m < len; m++) ar->rnd[m0 + m] = (int64_t)sc->rnd[m];               \
        }                                                                                      \
    }

static INLINE void no_setup(const params_t *pr, const arrays_t *ar, int64_t m0, int len)
{
    (void)pr, (void)ar, (void)m0, (void)len;
}

RUN(run_fixed, fixed_body, fixed_goal_inputs)
RUN(run_float, float_body, no_setup)

#define KERNEL(name, attributes)                                                              \
    attributes static void name(const params_t *pr, const arrays_t *ar, scratch_t *sc, int f) \
    {                                                                                          \
        if (f)                                                                                 \
            run_float(pr, ar, sc, 1);                                                          \
        else                                                                                   \
            run_fixed(pr, ar, sc, 0);                                                          \
    }

#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#define DISPATCH 1
#if defined(__clang__)
#define WIDE "avx512f,avx512bw,avx512vl,avx512dq,avx2,bmi,bmi2"
#else
#define WIDE "avx512f,avx512bw,avx512vl,avx512dq,avx2,bmi,bmi2,prefer-vector-width=512"
#endif
KERNEL(kernel_avx512, __attribute__((target(WIDE))))
KERNEL(kernel_avx2, __attribute__((target("avx2,bmi,bmi2"))))
#else
#define DISPATCH 0
#endif
KERNEL(kernel_baseline, )

typedef void (*kernel_t)(const params_t *, const arrays_t *, scratch_t *, int);

static const char *const NAMES[] = {"baseline", "avx2", "avx512"};
enum { N_ISAS = 3 };

static kernel_t kernel_of(int isa)
{
#if DISPATCH
    if (isa == 2) return kernel_avx512;
    if (isa == 1) return kernel_avx2;
#endif
    (void)isa;
    return kernel_baseline;
}

static int cpu_has(int isa)
{
    if (isa == 0) return 1;
#if DISPATCH
    __builtin_cpu_init();
    if (isa == 1) return __builtin_cpu_supports("avx2");
    if (isa == 2)
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
               __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
#endif
    return 0;
}

/* The n int64s of a sequence into `to`; -1 with an exception set if it isn't one. */
static int int64s(PyObject *seq, int64_t *to, Py_ssize_t n, int unsigned_)
{
    PyObject *fast = PySequence_Fast(seq, "expected a sequence of integers");
    if (!fast) return -1;
    if (PySequence_Fast_GET_SIZE(fast) != n) {
        Py_DECREF(fast);
        PyErr_Format(PyExc_ValueError, "expected %zd integers", n);
        return -1;
    }
    for (Py_ssize_t i = 0; i < n; i++) {
        PyObject *item = PySequence_Fast_GET_ITEM(fast, i);
        to[i] = unsigned_ ? (int64_t)PyLong_AsUnsignedLongLong(item) : PyLong_AsLongLong(item);
        if (PyErr_Occurred()) {
            Py_DECREF(fast);
            return -1;
        }
    }
    Py_DECREF(fast);
    return 0;
}

#define P(type, address) ((type)(uintptr_t)(address))

static PyObject *py_run(PyObject *self, PyObject *args)
{
    const char *name;
    int is_float, isa;
    PyObject *params_seq, *addresses_seq;
    int64_t v[N_PARAMS], a[N_ADDRESSES];
    (void)self;
    if (!PyArg_ParseTuple(args, "spOO", &name, &is_float, &params_seq, &addresses_seq)) return NULL;
    for (isa = 0; isa < N_ISAS && strcmp(name, NAMES[isa]) != 0; isa++) continue;
    if (isa == N_ISAS || !cpu_has(isa)) {
        PyErr_Format(PyExc_ValueError, "instruction set %s is not available here", name);
        return NULL;
    }
    if (int64s(params_seq, v, N_PARAMS, 0) < 0 || int64s(addresses_seq, a, N_ADDRESSES, 1) < 0)
        return NULL;
    params_t pr = {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7],
                   v[8], v[9], v[10], v[11], v[12], v[13], v[14], v[15]};
    if (pr.joints < 1 || pr.joints > MAX_JOINTS || pr.inputs < 1 || pr.k < 0 || pr.n < 0 ||
        pr.every < 0 || pr.actuator < 0 || pr.actuator > ACCELERATION || pr.evaluation < 0 ||
        pr.evaluation > AT_GOAL || pr.speed_limit < 1 || pr.eval_every < 1) {
        PyErr_SetString(PyExc_ValueError, "a parameter of the general step is out of range");
        return NULL;
    }
    arrays_t ar = {
        P(void *, a[0]),  P(void *, a[1]),  P(void *, a[2]),  P(void *, a[3]),  P(void *, a[4]),
        P(void *, a[5]),  P(void *, a[6]),  P(void *, a[7]),  P(void *, a[8]),  P(cell *, a[9]),
        P(cell *, a[10]), P(cell *, a[11]), P(cell *, a[12]), P(int64_t *, a[13]),
        P(void *, a[14]), P(void *, a[15]), P(void *, a[16]), P(double *, a[17]),
    };
    scratch_t *sc = PyMem_RawMalloc(sizeof *sc);
    if (!sc) return PyErr_NoMemory();
    Py_BEGIN_ALLOW_THREADS
    kernel_of(isa)(&pr, &ar, sc, is_float);
    Py_END_ALLOW_THREADS
    PyMem_RawFree(sc);
    Py_RETURN_NONE;
}

static PyObject *py_isas(PyObject *self, PyObject *unused)
{
    (void)self, (void)unused;
    PyObject *names = PyList_New(0);
    if (!names) return NULL;
    for (int isa = 0; isa < N_ISAS; isa++) {
        if (!cpu_has(isa)) continue;
        PyObject *name = PyUnicode_FromString(NAMES[isa]);
        if (!name || PyList_Append(names, name) < 0) {
            Py_XDECREF(name);
            Py_DECREF(names);
            return NULL;
        }
        Py_DECREF(name);
    }
    return names;
}

static PyMethodDef methods[] = {
    {"run", py_run, METH_VARARGS,
     "run(isa_name, is_float, params, addresses): n steps of a chunk of a general lane"},
    {"isas", py_isas, METH_NOARGS,
     "isas(): the instruction sets built here that this CPU has, narrowest first"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "asn.batch._general",
    "The general lanes' step in C (see asn.batch.compiled).", -1, methods,
};

PyMODINIT_FUNC PyInit__general(void) { return PyModule_Create(&module); }

/* asn.batch._general: STEPS' loop body of the general lanes (block 317) in C,
   for a chunk of machines, k steps a call.  A CPython extension.

   Ports, for the configurations asn.batch.compiled.covers accepts, SENSE
   (block 313: the ramps, boxes, tiles or the box table of the position, of
   the goal with goal inputs, the ramps of the velocity with the velocity
   actuators, CLAMPed), CALC-ACT and CELLNC (block 305) with GAUSS and
   RANDOM (block 303), of the hidden layer first where there is one
   (asn.core.layers), ACT in the four actuator modes, the obstacle and EVAL
   (block 313), REINF with the evaluation schedules every step, every K and
   at the goal and the critics (BSA83's ACE; the payoff critic on X or its
   own coding), UPDATE-WS (block 306) or its eligibility traces, TRACES
   (block 308) and what STEPS records; the same arithmetic as
   asn.batch.general's and asn.batch.evaluation's numpy words, in fixed
   point (16-bit cells that wrap at every + - *, star-slash toward zero) or
   in float64 (IEEE double, the numpy lane's operations in its order; built
   with -ffp-contract=off, so no fused multiply-add).  The tests hold the
   two lanes equal, array for array.

   Structure of arrays, machines innermost: the chunk's own rows (stride k)
   are stepped a block of BLOCK machines at a time, every step of the call
   before the next block, each word a loop over the block's machines (so it
   vectorises).  In fixed point a coarse code with many inputs (the box
   table) keeps its X as the list of rows that may be non-zero too (the
   sums and UPDATE-WS skip the zeros, whose terms are 0).  The same body is compiled for several instruction sets
   (GCC/Clang target attributes; one plain build elsewhere), chosen by name
   at run time as asn.cells._step1982's is.  Built by the package's build
   (setup.py, an optional extension: without a C compiler the numpy lanes
   run). */

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <math.h>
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

enum { BLOCK = 256, MAX_JOINTS = 8, MAX_HIDDEN = 32 };
enum { INCREMENT, VARIABLE, VELOCITY, ACCELERATION };
enum { EVERY_STEP, EVERY_K, AT_GOAL };
enum { RAMPS, TILES, BOX_TABLE, QUADRATIC, INPUTS = -1 };
enum { NO_CRITIC, ACE, PAYOFF };
enum { RANGE = 100, GOAL_PAYOFF = 100, FAILURE_PAYOFF = -100, ON = 100 };
enum { TABLE_BOX = 10, TABLE_SIDE = 22 };

/* The configuration and the call, as asn.batch.compiled passes them: `inputs`
   the encoded inputs X (the hidden layer's with `hidden`), `position_inputs`
   the position's part of them; the encoder (boxes are one tiling); the
   obstacle's box, lo and hi per joint, with `obstacle`; the critic (the
   ACE or the payoff critic) with its beta, gamma and lambda in hundredths,
   the payoff critic's coding (INPUTS: the ASN's X) and its size; `trace`
   the ASN's eligibility decay delta in hundredths (0: none). */
typedef struct {
    int64_t joints, inputs, k, n, every, lo, total, start;
    int64_t actuator, max_step, speed_limit, goal_inputs, evaluation, eval_every;
    int64_t goal_radius, step_cost;
    int64_t encoder, position_inputs, tilings, tiles, hidden, obstacle;
    int64_t critic, beta, gamma, lambda;
    int64_t coding, coding_tilings, coding_tiles, critic_inputs, trace;
    int64_t box[2 * MAX_JOINTS];
} params_t;
enum { N_PARAMS = 31 + 2 * MAX_JOINTS };

/* An encoder and its size (boxes are one tiling of `tiles`). */
typedef struct {
    int64_t encoder, tilings, tiles;
} code_t;
_Static_assert(sizeof(params_t) == N_PARAMS * sizeof(int64_t), "params_t is int64s");

/* The chunk's arrays, rows of k machines (cells int16 or float64, as the
   lane holds them); RND int64; C, STD, STEPSIZE and the goal cells in both;
   the hidden layer's and the critic's (NULL where unused); the recording's
   arrays (rows, total, joints) and (rows, total), or NULL. */
typedef struct {
    void *pos, *vel, *w, *x, *s, *y, *p, *pold, *r;
    cell *goal, *c, *std, *step;
    int64_t *rnd;
    void *hw, *hx, *hs, *hy, *cv, *cxbar, *trace_e, *trace_he;
    void *rec_pos, *rec_p, *rec_r;
    double *rec_d2;
} arrays_t;
enum { N_ADDRESSES = 26 };

/* A block's scratch: the activations S + GAUSS, RND, the positions before
   ACT (the obstacle's), sums; `next` the critic's inputs of the position
   ACT has left (rows of `width` machines), allocated by the call. */
typedef struct {
    cell q[MAX_JOINTS][BLOCK];
    double a[MAX_JOINTS][BLOCK];
    cell start_cell[MAX_JOINTS][BLOCK];
    double start_float[MAX_JOINTS][BLOCK];
    double goal_float[MAX_JOINTS][BLOCK];
    int32_t sum[BLOCK], sum2[BLOCK], index[BLOCK];
    double dsum[BLOCK], dsum2[BLOCK];
    uint16_t rnd[BLOCK];
    void *next;
    int64_t width;
    /* A coarse code's X in fixed point (tiles, the box table), as the rows
       that may be non-zero and their values, `count` a machine, machine
       innermost (row a of machine m at a * BLOCK + m); the next inputs' too. */
    int sparse;
    int64_t count;
    int32_t *rows, *next_rows;
    cell *vals, *next_vals;
} scratch_t;

/* Where an encoder writes: row i of X at base + i * stride + offset. */
typedef struct {
    void *base;
    int64_t stride, offset;
} view_t;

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

static INLINE int32_t clip_int(int32_t v, int32_t lo, int32_t hi)
{
    int32_t t = v < lo ? lo : v;
    return t > hi ? hi : t;
}

/* Python's a // d for the coarse codes' |a| < 2^31 and 0 < d <= 20,000, by
   a float64 quotient (it vectorises, as an integer division does not): the
   quotient, under 2^22 in size, is correctly rounded, and where it is no
   integer it is at least 1/d from one, far more than a float64 step there,
   so its floor is the integer quotient's. */
static INLINE int32_t floor_div(int32_t a, double d)
{
    double q = (double)a / d;
    int32_t t = (int32_t)q; /* toward zero */
    return t - ((double)t > q);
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
#define VROW(type, v, row) ((type *)(v).base + (size_t)(row) * (size_t)(v).stride + (v).offset)

static INLINE int has_velocity(const params_t *pr)
{
    return pr->actuator == VELOCITY || pr->actuator == ACCELERATION;
}

/* The rows of the box table of `joints` joints (asn.core.encoders). */
static INLINE int64_t table_rows(int64_t joints)
{
    int64_t boxes = 1;
    for (int64_t i = 0; i < joints; i++) boxes *= TABLE_SIDE;
    return joints * ((boxes + joints - 1) / joints);
}

/* -- fixed point ---------------------------------------------------------------- */

/* SENSE's two ramps of the cells `from` into x0, x1:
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

/* The position encoder's inputs of the cells of each joint (`from`, rows
   of stride k) into rows row0.. of `to`: the ramps; tiles (CMAC, boxes one
   tiling: the tile ((p + 100) n T - 200 t) // (200 T) held in 0..n-1 on,
   100 // T); or the box table (one input of 1.00 per conjunctive box). */
static INLINE void fixed_code(const params_t *pr, code_t code, scratch_t *restrict sc, view_t to,
                              int64_t row0, const cell *from, int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints;
    int32_t *restrict index = sc->index;
    if (code.encoder == QUADRATIC) { /* u u 10 / (u >= 0 squared), u, 1.00; u held in -100..100 */
        for (int64_t i = 0; i < J; i++) {
            const cell *restrict p = ROW(cell, from, i);
            cell *restrict x0 = VROW(cell, to, row0 + 3 * i);
            cell *restrict x1 = VROW(cell, to, row0 + 3 * i + 1);
            cell *restrict x2 = VROW(cell, to, row0 + 3 * i + 2);
            for (int m = 0; m < len; m++) {
                int32_t u = p[m] < -RANGE ? -RANGE : p[m] > RANGE ? RANGE : p[m];
                x0[m] = (cell)(u * u / 10);
                x1[m] = (cell)u;
                x2[m] = ON;
            }
        }
    } else if (code.encoder == RAMPS) {
        for (int64_t i = 0; i < J; i++)
            fixed_ramps(VROW(cell, to, row0 + 2 * i), VROW(cell, to, row0 + 2 * i + 1),
                        ROW(cell, from, i), len);
    } else if (code.encoder == TILES) {
        int64_t T = code.tilings, n = code.tiles;
        cell on = (cell)(ON / T);
        int32_t wide = (int32_t)(n * T), last = (int32_t)(n - 1);
        double span = (double)(2 * RANGE * T);
        for (int64_t i = 0; i < J; i++) {
            const cell *restrict p = ROW(cell, from, i);
            for (int64_t t = 0; t < T; t++) {
                int32_t shift = (int32_t)(2 * RANGE * t);
                for (int m = 0; m < len; m++) {
                    int32_t at = ((int32_t)p[m] + RANGE) * wide - shift;
                    index[m] = clip_int(floor_div(at, span), 0, last);
                }
                for (int64_t slot = 0; slot < n; slot++) {
                    cell *restrict x = VROW(cell, to, row0 + (i * T + t) * n + slot);
                    for (int m = 0; m < len; m++) x[m] = index[m] == slot ? on : 0;
                }
            }
        }
    } else { /* BOX_TABLE */
        for (int m = 0; m < len; m++) index[m] = 0;
        for (int64_t i = 0; i < J; i++) {
            const cell *restrict p = ROW(cell, from, i);
            for (int m = 0; m < len; m++) {
                int32_t b = floor_div((int32_t)p[m] + RANGE + TABLE_BOX / 2, (double)TABLE_BOX);
                index[m] = index[m] * TABLE_SIDE + clip_int(b, 0, TABLE_SIDE - 1);
            }
        }
        int64_t rows = table_rows(J);
        for (int64_t slot = 0; slot < rows; slot++) {
            cell *restrict x = VROW(cell, to, row0 + slot);
            for (int m = 0; m < len; m++) x[m] = index[m] == slot ? ON : 0;
        }
    }
}

/* SENSE: X of the position, the goal (goal inputs) and the velocity ramps
   `v -+50 L star-slash 50 + CLAMP` (the quotient in float64 is exact: the
   product is, and the quotient, under 2^21, is at least 1/L from the next
   integer past its truncation, more than a float64 step there). */
static INLINE void fixed_sense(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                               view_t to, int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints, P = pr->position_inputs;
    code_t code = {pr->encoder, pr->tilings, pr->tiles};
    fixed_code(pr, code, sc, to, 0, ar->pos, m0, len);
    if (pr->goal_inputs) fixed_code(pr, code, sc, to, P, ar->goal, m0, len);
    if (!has_velocity(pr)) return;
    int64_t at = pr->goal_inputs ? 2 * P : P;
    double limit = (double)pr->speed_limit;
    for (int64_t i = 0; i < J; i++) {
        cell *restrict x0 = VROW(cell, to, at + 2 * i);
        cell *restrict x1 = VROW(cell, to, at + 2 * i + 1);
        const cell *restrict v = ROW(cell, ar->vel, i);
        for (int m = 0; m < len; m++) {
            cell q = (cell)(int32_t)((double)v[m] * 50.0 / limit);
            cell down = (cell)(50 - q), up = (cell)(q + 50);
            x0[m] = CLAMP(down);
            x1[m] = CLAMP(up);
        }
    }
}

/* The rows of X that a coarse code may set (the tiles on, the box table's
   box, every velocity ramp) for the position, goal and velocity: `count`. */
static INLINE int64_t listed_rows(const params_t *pr)
{
    int64_t part = pr->encoder == TILES ? pr->joints * pr->tilings : 1;
    return part * (pr->goal_inputs ? 2 : 1) + (has_velocity(pr) ? 2 * pr->joints : 0);
}

/* One part's rows and values of a coarse code (fixed_code's), from list row a on. */
static INLINE int64_t fixed_list_part(const params_t *pr, scratch_t *restrict sc, int32_t *rows,
                                      cell *vals, int64_t a, int64_t row0, const cell *from,
                                      int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints;
    int32_t *restrict index = sc->index;
    if (pr->encoder == TILES) {
        int64_t T = pr->tilings, n = pr->tiles;
        cell on = (cell)(ON / T);
        int32_t wide = (int32_t)(n * T), last = (int32_t)(n - 1);
        double span = (double)(2 * RANGE * T);
        for (int64_t i = 0; i < J; i++) {
            const cell *restrict p = ROW(cell, from, i);
            for (int64_t t = 0; t < T; t++, a++) {
                int64_t base = row0 + (i * T + t) * n;
                int32_t shift = (int32_t)(2 * RANGE * t);
                for (int m = 0; m < len; m++) {
                    int32_t at = ((int32_t)p[m] + RANGE) * wide - shift;
                    int32_t tile = clip_int(floor_div(at, span), 0, last);
                    rows[a * BLOCK + m] = (int32_t)(base + tile);
                    vals[a * BLOCK + m] = on;
                }
            }
        }
        return a;
    }
    for (int m = 0; m < len; m++) index[m] = 0; /* BOX_TABLE */
    for (int64_t i = 0; i < J; i++) {
        const cell *restrict p = ROW(cell, from, i);
        for (int m = 0; m < len; m++) {
            int32_t b = floor_div((int32_t)p[m] + RANGE + TABLE_BOX / 2, (double)TABLE_BOX);
            index[m] = index[m] * TABLE_SIDE + clip_int(b, 0, TABLE_SIDE - 1);
        }
    }
    for (int m = 0; m < len; m++) {
        rows[a * BLOCK + m] = (int32_t)(row0 + index[m]);
        vals[a * BLOCK + m] = ON;
    }
    return a + 1;
}

/* SENSE of a coarse code as a list: the rows X may have non-zero and their values. */
static INLINE void fixed_list(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                              int32_t *rows, cell *vals, int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints, P = pr->position_inputs;
    int64_t a = fixed_list_part(pr, sc, rows, vals, 0, 0, ar->pos, m0, len);
    if (pr->goal_inputs) a = fixed_list_part(pr, sc, rows, vals, a, P, ar->goal, m0, len);
    if (!has_velocity(pr)) return;
    int64_t at = pr->goal_inputs ? 2 * P : P;
    double limit = (double)pr->speed_limit;
    for (int64_t i = 0; i < J; i++, a += 2) {
        const cell *restrict v = ROW(cell, ar->vel, i);
        for (int m = 0; m < len; m++) {
            cell q = (cell)(int32_t)((double)v[m] * 50.0 / limit);
            cell down = (cell)(50 - q), up = (cell)(q + 50);
            rows[a * BLOCK + m] = (int32_t)(at + 2 * i);
            vals[a * BLOCK + m] = CLAMP(down);
            rows[(a + 1) * BLOCK + m] = (int32_t)(at + 2 * i + 1);
            vals[(a + 1) * BLOCK + m] = CLAMP(up);
        }
    }
}

/* SENSE of a coarse code after the block's first step: the last step's rows
   of X to 0, then this step's set (the rows of a part never meet). */
static INLINE void fixed_sense_listed(const params_t *pr, const arrays_t *ar,
                                      scratch_t *restrict sc, cell *x_base, int64_t m0, int len)
{
    int64_t k = pr->k, count = sc->count;
    for (int64_t a = 0; a < count; a++)
        for (int m = 0; m < len; m++) x_base[(size_t)sc->rows[a * BLOCK + m] * k + m0 + m] = 0;
    fixed_list(pr, ar, sc, sc->rows, sc->vals, m0, len);
    for (int64_t a = 0; a < count; a++)
        for (int m = 0; m < len; m++)
            x_base[(size_t)sc->rows[a * BLOCK + m] * k + m0 + m] = sc->vals[a * BLOCK + m];
}

/* One layer's CALC-ACT: S_j = the wrapped sum of `W X 100 star-slash` over its
   N inputs (float32, exact for inputs 0..100 and -+1.00), GAUSS, the
   activation S + GAUSS (into q where given) and Y = its sign times `scale`. */
static INLINE void fixed_layer(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                               const cell *w_base, const cell *x_base, cell *s_base, cell *y_base,
                               int64_t rows, int64_t N, cell scale, int keep, int listed,
                               int64_t m0, int len)
{
    int64_t k = pr->k;
    const cell *restrict std = ROW(cell, ar->std, 0);
    for (int64_t j = 0; j < rows; j++) {
        int32_t *restrict sum = sc->sum;
        for (int m = 0; m < len; m++) sum[m] = 0;
        if (listed) { /* X is 0 off the listed rows, and so is each term */
            const cell *restrict w = ROW(cell, w_base, j * N);
            for (int64_t a = 0; a < sc->count; a++)
                for (int m = 0; m < len; m++) {
                    size_t row = (size_t)sc->rows[a * BLOCK + m] * (size_t)k;
                    sum[m] += (int32_t)((float)w[row + m] * (float)sc->vals[a * BLOCK + m] / 100.0f);
                }
        } else {
            for (int64_t i = 0; i < N; i++) {
                const cell *restrict w = ROW(cell, w_base, j * N + i);
                const cell *restrict x = ROW(cell, x_base, i);
                for (int m = 0; m < len; m++)
                    sum[m] += (int32_t)((float)w[m] * (float)x[m] / 100.0f);
            }
        }
        cell *restrict s = ROW(cell, s_base, j), *restrict sg = ROW(cell, y_base, j);
        uint16_t *restrict rnd = sc->rnd;
        for (int m = 0; m < len; m++) {
            s[m] = (cell)sum[m];
            cell dist = dist_of(&rnd[m]);
            cell spread = (cell)(int32_t)((float)(cell)(dist - 400) * 122.0f / 100.0f);
            cell noise = (cell)(int32_t)((float)spread * (float)std[m] / 100.0f); /* GAUSS */
            cell a = (cell)(s[m] + noise);
            if (keep) sc->q[j][m] = a;
            sg[m] = (cell)(((a > 0) - (a < 0)) * scale);
        }
    }
}

/* CALC-ACT: the hidden elements (their Y, -+1.00, the output layer's X), then
   the output cells, whose Y is kept as its sign. */
static INLINE void fixed_calc_act(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                                  int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints, H = pr->hidden;
    if (H) {
        fixed_layer(pr, ar, sc, ar->hw, ar->hx, ar->hs, ar->hy, H, pr->inputs, ON, 0, sc->sparse,
                    m0, len);
        for (int64_t h = 0; h < H; h++) memcpy(ROW(cell, ar->x, h), ROW(cell, ar->hy, h), 2 * len);
    }
    fixed_layer(pr, ar, sc, ar->w, ar->x, ar->s, ar->y, J, H ? H : pr->inputs, 1, 1,
                sc->sparse && !H, m0, len);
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

/* The obstacle (asn.core.actuators.block), joint by joint: joint i goes to
   its new place unless the arm, the joints before it moved (or stopped) and
   those after it still at the start, would be inside the box (bounds
   included); a joint so stopped stays, with velocity 0. */
#define BLOCK_BODY(type, start, pos_row, vel_row)                                           \
    for (int m = 0; m < len; m++) {                                                          \
        type now[MAX_JOINTS];                                                                \
        for (int64_t i = 0; i < J; i++) now[i] = start[i][m];                               \
        for (int64_t i = 0; i < J; i++) {                                                    \
            int inside = 1;                                                                  \
            for (int64_t j = 0; j < J; j++) {                                                \
                type value = j == i ? pos_row(i)[m] : now[j];                                \
                inside &= ((type)pr->box[2 * j] <= value) & (value <= (type)pr->box[2 * j + 1]); \
            }                                                                                \
            if (inside)                                                                      \
                vel_row(i)[m] = 0;                                                           \
            else                                                                             \
                now[i] = pos_row(i)[m];                                                      \
        }                                                                                    \
        for (int64_t i = 0; i < J; i++) pos_row(i)[m] = now[i];                             \
    }

static INLINE void fixed_obstacle(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                                  int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints;
#define FIXED_POS(i) ROW(cell, ar->pos, i)
#define FIXED_VEL(i) ROW(cell, ar->vel, i)
    BLOCK_BODY(cell, sc->start_cell, FIXED_POS, FIXED_VEL)
}

/* UPDATE-WS of one layer: w_ji += ((x_i y_j 100 star-slash) R *) C 10000 star-slash,
   that is the update of u = x_i R * or of -u by Y's sign (the cell -32768 is
   its own negative). */
#define UPDATE_CELL(w, x, sg, m)                                                            \
    do {                                                                                     \
        cell u = (cell)((x) * r[m]);                                                         \
        cell v = (cell)((int32_t)u * c[m] / 10000);                                          \
        cell vn = u == -32768 ? v : (cell)(-v);                                              \
        cell dw = (sg) > 0 ? v : (sg) < 0 ? vn : 0;                                          \
        (w) = (cell)((w) + dw);                                                              \
    } while (0)

static INLINE void fixed_update(const params_t *pr, const arrays_t *ar, const scratch_t *sc,
                                cell *w_base, const cell *x_base, const cell *y_base,
                                int64_t rows, int64_t N, int listed, int64_t m0, int len)
{
    int64_t k = pr->k;
    const cell *restrict c = ROW(cell, ar->c, 0), *restrict r = ROW(cell, ar->r, 0);
    if (listed) { /* x 0 is u 0: no change off the listed rows */
        for (int64_t j = 0; j < rows; j++) {
            cell *restrict w = ROW(cell, w_base, j * N);
            const cell *restrict sg = ROW(cell, y_base, j);
            for (int64_t a = 0; a < sc->count; a++)
                for (int m = 0; m < len; m++) {
                    size_t row = (size_t)sc->rows[a * BLOCK + m] * (size_t)k;
                    UPDATE_CELL(w[row + m], sc->vals[a * BLOCK + m], sg[m], m);
                }
        }
        return;
    }
    for (int64_t i = 0; i < N; i++) {
        const cell *restrict x = ROW(cell, x_base, i);
        for (int64_t j = 0; j < rows; j++) {
            cell *restrict w = ROW(cell, w_base, j * N + i);
            const cell *restrict sg = ROW(cell, y_base, j);
            for (int m = 0; m < len; m++) {
                cell u = (cell)(x[m] * r[m]);
                cell v = (cell)((int32_t)u * c[m] / 10000);
                cell vn = u == -32768 ? v : (cell)(-v);
                cell dw = sg[m] > 0 ? v : sg[m] < 0 ? vn : 0;
                w[m] = (cell)(w[m] + dw);
            }
        }
    }
}

/* BSA83's ACE in cells (asn.batch.evaluation.criticize): xbar += (100 - lambda) x,
   p = the wrapped sum of `v x 100 star-slash` of X and of the next inputs,
   R_hat = R + `p gamma 100 star-slash` - p(X); v += `xbar beta 100 star-slash`
   R_hat 10000 star-slash; xbar = `xbar lambda 100 star-slash`. R becomes R_hat. */
static INLINE void fixed_critic(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                                int64_t m0, int len)
{
    int64_t k = pr->k, N = pr->inputs;
    const void *x_base = pr->hidden ? ar->hx : ar->x;
    int32_t *restrict old_p = sc->sum, *restrict p = sc->sum2;
    cell fresh = (cell)(100 - pr->lambda);
    for (int m = 0; m < len; m++) old_p[m] = p[m] = 0;
    if (sc->sparse) { /* X and the next inputs 0 off their listed rows */
        const cell *v0 = ROW(cell, ar->cv, 0);
        cell *xbar0 = ROW(cell, ar->cxbar, 0);
        fixed_list(pr, ar, sc, sc->next_rows, sc->next_vals, m0, len);
        for (int64_t a = 0; a < sc->count; a++)
            for (int m = 0; m < len; m++) {
                size_t row = (size_t)sc->rows[a * BLOCK + m] * (size_t)k;
                cell x = sc->vals[a * BLOCK + m];
                xbar0[row + m] = (cell)(xbar0[row + m] + (cell)(fresh * x));
                old_p[m] += (cell)((int32_t)v0[row + m] * x / 100);
                row = (size_t)sc->next_rows[a * BLOCK + m] * (size_t)k;
                p[m] += (cell)((int32_t)v0[row + m] * sc->next_vals[a * BLOCK + m] / 100);
            }
    }
    view_t next = {sc->next, sc->width, 0};
    if (!sc->sparse) fixed_sense(pr, ar, sc, next, m0, len);
    for (int64_t i = 0; !sc->sparse && i < N; i++) {
        const cell *restrict x = ROW(cell, x_base, i), *restrict xn = VROW(cell, next, i);
        const cell *restrict v = ROW(cell, ar->cv, i);
        cell *restrict xbar = ROW(cell, ar->cxbar, i);
        for (int m = 0; m < len; m++) {
            xbar[m] = (cell)(xbar[m] + (cell)(fresh * x[m]));
            old_p[m] += (cell)((int32_t)v[m] * x[m] / 100);
            p[m] += (cell)((int32_t)v[m] * xn[m] / 100);
        }
    }
    cell *restrict r = ROW(cell, ar->r, 0);
    for (int m = 0; m < len; m++) {
        cell ahead = (cell)((int32_t)(cell)p[m] * (int32_t)pr->gamma / 100);
        r[m] = (cell)((cell)(r[m] + ahead) - (cell)old_p[m]);
    }
    for (int64_t i = 0; i < N; i++) {
        cell *restrict v = ROW(cell, ar->cv, i), *restrict xbar = ROW(cell, ar->cxbar, i);
        for (int m = 0; m < len; m++) {
            cell scaled = (cell)((int32_t)xbar[m] * (int32_t)pr->beta / 100);
            v[m] = (cell)(v[m] + (cell)((int32_t)scaled * r[m] / 10000));
            xbar[m] = (cell)((int32_t)xbar[m] * (int32_t)pr->lambda / 100);
        }
    }
}

/* The payoff critic in cells (asn.batch.evaluation.stand_in), on the inputs of
   the position ACT has left (its own coding's, or X's): P_hat = the wrapped
   sum of `v x 100 star-slash`; between readings R = POLD - P_hat and POLD =
   P_hat; at a reading v += `step x norm star-slash`, step = `(P - P_hat)
   beta 100 star-slash`, norm the wrapped sum of `x x 100 star-slash` (at least 1). */
static INLINE void fixed_payoff(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                                int64_t m0, int len, int reading)
{
    int64_t k = pr->k, N = pr->critic_inputs;
    view_t x = {sc->next, sc->width, 0};
    if (pr->coding == INPUTS) {
        fixed_sense(pr, ar, sc, x, m0, len);
    } else {
        code_t code = {pr->coding, pr->coding_tilings, pr->coding_tiles};
        fixed_code(pr, code, sc, x, 0, ar->pos, m0, len);
    }
    int32_t *restrict estimate = sc->sum, *restrict norm = sc->sum2;
    for (int m = 0; m < len; m++) estimate[m] = norm[m] = 0;
    for (int64_t i = 0; i < N; i++) {
        const cell *restrict v = ROW(cell, ar->cv, i), *restrict xi = VROW(cell, x, i);
        for (int m = 0; m < len; m++) {
            estimate[m] += (cell)((int32_t)v[m] * xi[m] / 100);
            norm[m] += (cell)((int32_t)xi[m] * xi[m] / 100);
        }
    }
    cell *restrict r = ROW(cell, ar->r, 0), *restrict pold = ROW(cell, ar->pold, 0);
    const cell *restrict p = ROW(cell, ar->p, 0);
    if (!reading) {
        for (int m = 0; m < len; m++) {
            r[m] = (cell)(pold[m] - (cell)estimate[m]);
            pold[m] = (cell)estimate[m];
        }
        return;
    }
    for (int m = 0; m < len; m++) {
        cell error = (cell)(p[m] - (cell)estimate[m]);
        estimate[m] = (cell)((int32_t)error * (int32_t)pr->beta / 100); /* the step */
        norm[m] = (cell)norm[m] < 1 ? 1 : (cell)norm[m];
    }
    for (int64_t i = 0; i < N; i++) {
        cell *restrict v = ROW(cell, ar->cv, i);
        const cell *restrict xi = VROW(cell, x, i);
        for (int m = 0; m < len; m++) v[m] = (cell)(v[m] + (cell)(estimate[m] * xi[m] / norm[m]));
    }
}

/* One layer's UPDATE-WS with traces in cells (asn.batch.evaluation.trace_update):
   e = `e delta 100 star-slash` + `x y (100 - delta) 100 star-slash` (y in
   hundredths: the signs times `scale`), w += `e R 100 star-slash C 10000 star-slash`. */
static INLINE void fixed_traces(const params_t *pr, const arrays_t *ar, cell *e_base,
                                cell *w_base, const cell *x_base, const cell *y_base, int32_t scale,
                                int64_t rows, int64_t N, int64_t m0, int len)
{
    int64_t k = pr->k;
    int32_t delta = (int32_t)pr->trace;
    const cell *restrict c = ROW(cell, ar->c, 0), *restrict r = ROW(cell, ar->r, 0);
    for (int64_t j = 0; j < rows; j++) {
        const cell *restrict y = ROW(cell, y_base, j);
        for (int64_t i = 0; i < N; i++) {
            const cell *restrict x = ROW(cell, x_base, i);
            cell *restrict e = ROW(cell, e_base, j * N + i), *restrict w = ROW(cell, w_base, j * N + i);
            for (int m = 0; m < len; m++) {
                int32_t xy = (int32_t)x[m] * ((int32_t)y[m] * scale);
                cell fresh = (cell)(xy * (100 - delta) / 100);
                e[m] = (cell)((cell)((int32_t)e[m] * delta / 100) + fresh);
                cell change = (cell)((int32_t)e[m] * r[m] / 100);
                w[m] = (cell)(w[m] + (cell)((int32_t)change * c[m] / 10000));
            }
        }
    }
}

/* EVAL, REINF by the schedule (and the critic), both layers' UPDATE-WS, TRACES. */
static INLINE void fixed_learn(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                               int64_t m0, int len, int reading)
{
    int64_t k = pr->k, J = pr->joints, H = pr->hidden;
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
    if (pr->critic == ACE) fixed_critic(pr, ar, sc, m0, len);
    if (pr->critic == PAYOFF) fixed_payoff(pr, ar, sc, m0, len, reading);
    int64_t outputs = H ? H : pr->inputs;
    if (pr->trace) { /* each layer by its own traces */
        if (H) fixed_traces(pr, ar, ar->trace_he, ar->hw, ar->hx, ar->hy, 1, H, pr->inputs, m0, len);
        fixed_traces(pr, ar, ar->trace_e, ar->w, ar->x, ar->y, ON, J, outputs, m0, len);
    } else {
        if (H) fixed_update(pr, ar, sc, ar->hw, ar->hx, ar->hy, H, pr->inputs, sc->sparse, m0, len);
        fixed_update(pr, ar, sc, ar->w, ar->x, ar->y, J, outputs, sc->sparse && !H, m0, len);
    }
    if (reading)
        for (int m = 0; m < len; m++) pold[m] = p[m];
}

static INLINE void fixed_body(const params_t *pr, const arrays_t *ar, scratch_t *sc, int64_t m0,
                              int len, int64_t t)
{
    int64_t k = pr->k, J = pr->joints;
    view_t x = {pr->hidden ? ar->hx : ar->x, k, m0};
    if (sc->sparse && t > 1) {
        fixed_sense_listed(pr, ar, sc, x.base, m0, len);
    } else {
        fixed_sense(pr, ar, sc, x, m0, len);
        if (sc->sparse) fixed_list(pr, ar, sc, sc->rows, sc->vals, m0, len);
    }
    fixed_calc_act(pr, ar, sc, m0, len);
    if (pr->obstacle)
        for (int64_t i = 0; i < J; i++) memcpy(sc->start_cell[i], ROW(cell, ar->pos, i), 2 * len);
    fixed_act(pr, ar, sc, m0, len);
    if (pr->obstacle) fixed_obstacle(pr, ar, sc, m0, len);
    fixed_learn(pr, ar, sc, m0, len, reads(pr, t));
}

/* -- float64 --------------------------------------------------------------------- */

/* The float encoder's inputs of each joint's value (`from[i]`, len machines)
   into rows row0.. of `to`: the ramps clip(0.25 -+ p/75, 0, 1), or tiles
   (the tile floor(((p + 100) n T - 200 t) / (200 T)) held in 0..n-1 on, 1/T). */
static INLINE void float_code(const params_t *pr, code_t code, view_t to, int64_t row0,
                              const double *const *from, int len)
{
    int64_t J = pr->joints;
    for (int64_t i = 0; i < J; i++) {
        const double *restrict p = from[i];
        if (code.encoder == QUADRATIC) { /* u u / 1000, u / 100, 1.0; u = clip(p, -100, 100) */
            double *restrict x0 = VROW(double, to, row0 + 3 * i);
            double *restrict x1 = VROW(double, to, row0 + 3 * i + 1);
            double *restrict x2 = VROW(double, to, row0 + 3 * i + 2);
            for (int m = 0; m < len; m++) {
                double u = clip(p[m], -(double)RANGE, (double)RANGE);
                x0[m] = u * u / 1000.0;
                x1[m] = u / 100.0;
                x2[m] = 1.0;
            }
            continue;
        }
        if (code.encoder == RAMPS) {
            double *restrict x0 = VROW(double, to, row0 + 2 * i);
            double *restrict x1 = VROW(double, to, row0 + 2 * i + 1);
            for (int m = 0; m < len; m++) {
                double t = p[m] / 75.0;
                x0[m] = clip(0.25 - t, 0.0, 1.0);
                x1[m] = clip(0.25 + t, 0.0, 1.0);
            }
            continue;
        }
        int64_t T = code.tilings, n = code.tiles;
        double on = 1.0 / (double)T, wide = (double)(n * T), span = (double)(2 * RANGE * T);
        for (int64_t t = 0; t < T; t++) {
            double shift = (double)(2 * RANGE * t);
            for (int64_t slot = 0; slot < n; slot++) {
                double *restrict x = VROW(double, to, row0 + (i * T + t) * n + slot);
                for (int m = 0; m < len; m++) {
                    double at = clip(floor(((p[m] + (double)RANGE) * wide - shift) / span), 0.0,
                                     (double)(n - 1));
                    x[m] = at == (double)slot ? on : 0.0;
                }
            }
        }
    }
}

static INLINE void float_sense(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                               view_t to, int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints, P = pr->position_inputs;
    const double *from[MAX_JOINTS];
    for (int64_t i = 0; i < J; i++) from[i] = ROW(double, ar->pos, i);
    code_t code = {pr->encoder, pr->tilings, pr->tiles};
    float_code(pr, code, to, 0, from, len);
    if (pr->goal_inputs) {
        for (int64_t i = 0; i < J; i++) {
            const cell *restrict g = ROW(cell, ar->goal, i);
            for (int m = 0; m < len; m++) sc->goal_float[i][m] = (double)g[m];
            from[i] = sc->goal_float[i];
        }
        float_code(pr, code, to, P, from, len);
    }
    if (!has_velocity(pr)) return;
    int64_t at = pr->goal_inputs ? 2 * P : P;
    double twice = (double)(2 * pr->speed_limit);
    for (int64_t i = 0; i < J; i++) { /* clip(0.5 -+ v/(2L), 0, 1) */
        double *restrict x0 = VROW(double, to, at + 2 * i);
        double *restrict x1 = VROW(double, to, at + 2 * i + 1);
        const double *restrict v = ROW(double, ar->vel, i);
        for (int m = 0; m < len; m++) {
            double half = v[m] / twice;
            x0[m] = clip(0.5 - half, 0.0, 1.0);
            x1[m] = clip(0.5 + half, 0.0, 1.0);
        }
    }
}

/* One layer: S_j = sum_i w_ji x_i in index order, the activation S + (DIST -
   400) 1.22 STD / 10^4 (kept in a where asked), Y its sign. */
static INLINE void float_layer(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                               const double *w_base, const double *x_base, double *s_base,
                               double *y_base, int64_t rows, int64_t N, int keep, int64_t m0,
                               int len)
{
    int64_t k = pr->k;
    const cell *restrict std = ROW(cell, ar->std, 0);
    for (int64_t j = 0; j < rows; j++) {
        double *restrict s = ROW(double, s_base, j);
        {
            const double *restrict w = ROW(double, w_base, j * N);
            const double *restrict x = ROW(double, x_base, 0);
            for (int m = 0; m < len; m++) s[m] = w[m] * x[m];
        }
        for (int64_t i = 1; i < N; i++) {
            const double *restrict w = ROW(double, w_base, j * N + i);
            const double *restrict x = ROW(double, x_base, i);
            for (int m = 0; m < len; m++) s[m] = s[m] + w[m] * x[m];
        }
        double *restrict y = ROW(double, y_base, j);
        uint16_t *restrict rnd = sc->rnd;
        for (int m = 0; m < len; m++) {
            double dist = (double)((int64_t)dist_of(&rnd[m]) - 400);
            double a = s[m] + dist * 1.22 * (double)std[m] / 1e4;
            if (keep) sc->a[j][m] = a;
            y[m] = a > 0 ? 1.0 : a < 0 ? -1.0 : a == a ? 0.0 : a; /* np.sign */
        }
    }
}

static INLINE void float_calc_act(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                                  int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints, H = pr->hidden;
    if (H) {
        float_layer(pr, ar, sc, ar->hw, ar->hx, ar->hs, ar->hy, H, pr->inputs, 0, m0, len);
        for (int64_t h = 0; h < H; h++)
            memcpy(ROW(double, ar->x, h), ROW(double, ar->hy, h), sizeof(double) * len);
    }
    float_layer(pr, ar, sc, ar->w, ar->x, ar->s, ar->y, J, H ? H : pr->inputs, 1, m0, len);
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

static INLINE void float_obstacle(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                                  int64_t m0, int len)
{
    int64_t k = pr->k, J = pr->joints;
#define FLOAT_POS(i) ROW(double, ar->pos, i)
#define FLOAT_VEL(i) ROW(double, ar->vel, i)
    BLOCK_BODY(double, sc->start_float, FLOAT_POS, FLOAT_VEL)
}

/* w += x y R (C / 10^4), one layer. */
static INLINE void float_update(const params_t *pr, const arrays_t *ar, double *w_base,
                                const double *x_base, const double *y_base, int64_t rows,
                                int64_t N, int64_t m0, int len)
{
    int64_t k = pr->k;
    const cell *restrict c = ROW(cell, ar->c, 0);
    const double *restrict r = ROW(double, ar->r, 0);
    for (int64_t j = 0; j < rows; j++) {
        const double *restrict y = ROW(double, y_base, j);
        for (int64_t i = 0; i < N; i++) {
            double *restrict w = ROW(double, w_base, j * N + i);
            const double *restrict x = ROW(double, x_base, i);
            for (int m = 0; m < len; m++) w[m] = w[m] + x[m] * y[m] * r[m] * ((double)c[m] / 1e4);
        }
    }
}

/* The ACE in float64, in asn.batch.evaluation.float_criticize's order. */
static INLINE void float_critic(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                                int64_t m0, int len)
{
    int64_t k = pr->k, N = pr->inputs;
    double beta = (double)pr->beta / 100.0, gamma = (double)pr->gamma / 100.0;
    double lambda = (double)pr->lambda / 100.0;
    const void *x_base = pr->hidden ? ar->hx : ar->x;
    view_t next = {sc->next, sc->width, 0};
    float_sense(pr, ar, sc, next, m0, len);
    double *restrict old_p = sc->dsum, *restrict p = sc->dsum2;
    for (int64_t i = 0; i < N; i++) {
        const double *restrict x = ROW(double, x_base, i), *restrict xn = VROW(double, next, i);
        const double *restrict v = ROW(double, ar->cv, i);
        double *restrict xbar = ROW(double, ar->cxbar, i);
        for (int m = 0; m < len; m++) {
            xbar[m] = xbar[m] + (1.0 - lambda) * x[m];
            old_p[m] = i == 0 ? v[m] * x[m] : old_p[m] + v[m] * x[m];
            p[m] = i == 0 ? v[m] * xn[m] : p[m] + v[m] * xn[m];
        }
    }
    double *restrict r = ROW(double, ar->r, 0);
    for (int m = 0; m < len; m++) r[m] = r[m] + gamma * p[m] - old_p[m];
    for (int64_t i = 0; i < N; i++) {
        double *restrict v = ROW(double, ar->cv, i), *restrict xbar = ROW(double, ar->cxbar, i);
        for (int m = 0; m < len; m++) {
            v[m] = v[m] + beta * r[m] * xbar[m];
            xbar[m] = xbar[m] * lambda;
        }
    }
}

/* The payoff critic in float64 (asn.batch.evaluation.float_stand_in). */
static INLINE void float_payoff(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                                int64_t m0, int len, int reading)
{
    int64_t k = pr->k, J = pr->joints, N = pr->critic_inputs;
    view_t x = {sc->next, sc->width, 0};
    if (pr->coding == INPUTS) {
        float_sense(pr, ar, sc, x, m0, len);
    } else {
        code_t code = {pr->coding, pr->coding_tilings, pr->coding_tiles};
        const double *from[MAX_JOINTS];
        for (int64_t i = 0; i < J; i++) from[i] = ROW(double, ar->pos, i);
        float_code(pr, code, x, 0, from, len);
    }
    double *restrict estimate = sc->dsum, *restrict norm = sc->dsum2;
    for (int64_t i = 0; i < N; i++) {
        const double *restrict v = ROW(double, ar->cv, i), *restrict xi = VROW(double, x, i);
        for (int m = 0; m < len; m++) {
            estimate[m] = i == 0 ? v[m] * xi[m] : estimate[m] + v[m] * xi[m];
            norm[m] = i == 0 ? xi[m] * xi[m] : norm[m] + xi[m] * xi[m];
        }
    }
    double *restrict r = ROW(double, ar->r, 0), *restrict pold = ROW(double, ar->pold, 0);
    const double *restrict p = ROW(double, ar->p, 0);
    if (!reading) {
        for (int m = 0; m < len; m++) {
            r[m] = pold[m] - estimate[m];
            pold[m] = estimate[m];
        }
        return;
    }
    double beta = (double)pr->beta / 100.0;
    for (int m = 0; m < len; m++) estimate[m] = beta * (p[m] - estimate[m]) / norm[m];
    for (int64_t i = 0; i < N; i++) {
        double *restrict v = ROW(double, ar->cv, i);
        const double *restrict xi = VROW(double, x, i);
        for (int m = 0; m < len; m++) v[m] = v[m] + estimate[m] * xi[m];
    }
}

/* One layer's UPDATE-WS with traces in float64: e = d e + (1 - d) (x y); w += e R C. */
static INLINE void float_traces(const params_t *pr, const arrays_t *ar, double *e_base,
                                double *w_base, const double *x_base, const double *y_base,
                                int64_t rows, int64_t N, int64_t m0, int len)
{
    int64_t k = pr->k;
    double d = (double)pr->trace / 100.0;
    const cell *restrict c = ROW(cell, ar->c, 0);
    const double *restrict r = ROW(double, ar->r, 0);
    for (int64_t j = 0; j < rows; j++) {
        const double *restrict y = ROW(double, y_base, j);
        for (int64_t i = 0; i < N; i++) {
            const double *restrict x = ROW(double, x_base, i);
            double *restrict e = ROW(double, e_base, j * N + i);
            double *restrict w = ROW(double, w_base, j * N + i);
            for (int m = 0; m < len; m++) {
                e[m] = d * e[m] + (1.0 - d) * (x[m] * y[m]);
                w[m] = w[m] + e[m] * r[m] * ((double)c[m] / 1e4);
            }
        }
    }
}

static INLINE void float_learn(const params_t *pr, const arrays_t *ar, scratch_t *restrict sc,
                               int64_t m0, int len, int reading)
{
    int64_t k = pr->k, J = pr->joints, H = pr->hidden;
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
    if (pr->critic == ACE) float_critic(pr, ar, sc, m0, len);
    if (pr->critic == PAYOFF) float_payoff(pr, ar, sc, m0, len, reading);
    if (pr->trace) { /* each layer by its own traces */
        if (H) float_traces(pr, ar, ar->trace_he, ar->hw, ar->hx, ar->hy, H, pr->inputs, m0, len);
        float_traces(pr, ar, ar->trace_e, ar->w, ar->x, ar->y, J, H ? H : pr->inputs, m0, len);
    } else {
        if (H) float_update(pr, ar, ar->hw, ar->hx, ar->hy, H, pr->inputs, m0, len);
        float_update(pr, ar, ar->w, ar->x, ar->y, J, H ? H : pr->inputs, m0, len);
    }
    if (reading)
        for (int m = 0; m < len; m++) pold[m] = p[m];
}

static INLINE void float_body(const params_t *pr, const arrays_t *ar, scratch_t *sc, int64_t m0,
                              int len, int64_t t)
{
    int64_t k = pr->k, J = pr->joints;
    view_t x = {pr->hidden ? ar->hx : ar->x, k, m0};
    float_sense(pr, ar, sc, x, m0, len);
    float_calc_act(pr, ar, sc, m0, len);
    if (pr->obstacle)
        for (int64_t i = 0; i < J; i++)
            memcpy(sc->start_float[i], ROW(double, ar->pos, i), sizeof(double) * len);
    float_act(pr, ar, sc, m0, len);
    if (pr->obstacle) float_obstacle(pr, ar, sc, m0, len);
    float_learn(pr, ar, sc, m0, len, reads(pr, t));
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
#define RUN(name, body)                                                                        \
    static INLINE void name(const params_t *pr, const arrays_t *ar, scratch_t *sc, int is_float) \
    {                                                                                          \
        int recorded = ar->rec_pos || ar->rec_p || ar->rec_r || ar->rec_d2;                    \
        for (int64_t m0 = 0; m0 < pr->k; m0 += BLOCK) {                                        \
            int len = (int)(pr->k - m0 < BLOCK ? pr->k - m0 : BLOCK);                          \
            for (int m = 0; m < len; m++) sc->rnd[m] = (uint16_t)ar->rnd[m0 + m];              \
            for (int64_t t = 1; t <= pr->n; t++) {                                             \
                body(pr, ar, sc, m0, len, t);                                                  \
                if (pr->every > 0 && t % pr->every == 0 && recorded)                           \
                    record(pr, ar, is_float, t / pr->every - 1, m0, len);                      \
            }                                                                                  \
            for (int m = 0; m < len; m++) ar->rnd[m0 + m] = (int64_t)sc->rnd[m];               \
        }                                                                                      \
    }

RUN(run_fixed, fixed_body)
RUN(run_float, float_body)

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
    params_t pr;
    memcpy(&pr, v, sizeof pr);
    if (pr.joints < 1 || pr.joints > MAX_JOINTS || pr.inputs < 1 || pr.k < 0 || pr.n < 0 ||
        pr.every < 0 || pr.actuator < 0 || pr.actuator > ACCELERATION || pr.evaluation < 0 ||
        pr.evaluation > AT_GOAL || pr.speed_limit < 1 || pr.eval_every < 1 || pr.encoder < 0 ||
        pr.encoder > BOX_TABLE || pr.tilings < 1 || pr.tiles < 1 || pr.hidden < 0 ||
        pr.hidden > MAX_HIDDEN || pr.position_inputs < 1 || pr.position_inputs > pr.inputs ||
        (pr.encoder == BOX_TABLE && (is_float || pr.position_inputs != table_rows(pr.joints))) ||
        pr.encoder == QUADRATIC || pr.critic < NO_CRITIC || pr.critic > PAYOFF ||
        pr.coding < INPUTS || pr.coding == BOX_TABLE || pr.coding > QUADRATIC ||
        pr.coding_tilings < 1 || pr.coding_tiles < 1 || pr.critic_inputs < 0 || pr.trace < 0 ||
        pr.trace > 99) {
        PyErr_SetString(PyExc_ValueError, "a parameter of the general step is out of range");
        return NULL;
    }
    void *at[N_ADDRESSES];
    for (int i = 0; i < N_ADDRESSES; i++) at[i] = P(void *, a[i]);
    arrays_t ar = {
        at[0],           at[1],           at[2],           at[3],           at[4],
        at[5],           at[6],           at[7],           at[8],           (cell *)at[9],
        (cell *)at[10],  (cell *)at[11],  (cell *)at[12],  (int64_t *)at[13], at[14],
        at[15],          at[16],          at[17],          at[18],          at[19],
        at[20],          at[21],          at[22],          at[23],          at[24],
        (double *)at[25],
    };
    scratch_t *sc = PyMem_RawMalloc(sizeof *sc);
    if (!sc) return PyErr_NoMemory();
    sc->width = pr.k < BLOCK ? pr.k : BLOCK;
    /* a coarse code's list where its rows are few beside X's (the box table's
       one of 10,650): else the dense loops, which vectorise, are faster */
    sc->sparse = !is_float && pr.encoder != RAMPS && listed_rows(&pr) * 32 < pr.inputs;
    sc->count = sc->sparse ? listed_rows(&pr) : 0;
    size_t listed = (size_t)sc->count * BLOCK;
    int dense_next = (pr.critic == ACE && !sc->sparse) || pr.critic == PAYOFF;
    sc->next = dense_next /* the critic's next inputs, a block's */
                   ? PyMem_RawMalloc((size_t)pr.critic_inputs * (size_t)(sc->width + 1) * sizeof(double))
                   : NULL;
    sc->rows = sc->sparse ? PyMem_RawMalloc(2 * listed * sizeof(int32_t) + 1) : NULL;
    sc->vals = sc->sparse ? PyMem_RawMalloc(2 * listed * sizeof(cell) + 1) : NULL;
    sc->next_rows = sc->rows ? sc->rows + listed : NULL;
    sc->next_vals = sc->vals ? sc->vals + listed : NULL;
    int failed = (dense_next && !sc->next) || (sc->sparse && !(sc->rows && sc->vals));
    if (!failed) {
        Py_BEGIN_ALLOW_THREADS
        kernel_of(isa)(&pr, &ar, sc, is_float);
        Py_END_ALLOW_THREADS
    }
    PyMem_RawFree(sc->next);
    PyMem_RawFree(sc->rows);
    PyMem_RawFree(sc->vals);
    PyMem_RawFree(sc);
    if (failed) return PyErr_NoMemory();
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

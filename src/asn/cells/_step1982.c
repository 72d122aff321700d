/* asn.cells._step1982: STEPS' loop body of the 1982 program (block 317) in C,
   for a chunk of machines, k steps a call.  A CPython extension.

   Ports SENSE (block 313, with CLAMP), CALC-ACT and CELLNC (block 305) with
   GAUSS and RANDOM (block 303), ACT and EVAL (block 313), REINF, UPDATE-WS
   and LEARN-NET (block 306), TRACES (block 308) and what STEPS records, the
   same arithmetic as asn.batch.lane1982's numpy words: 16-bit cells that
   wrap at every + - *, star-slash `a b d` as a*b/d toward zero, then
   wrapped (computed exactly, see step_body), RND a 16-bit LCG drawn 24
   times a step.  The tests hold the two lanes equal, array for array.

   Structure of arrays, machines innermost: a block of BLOCK machines is
   copied into fixed arrays that stay in L1, stepped k times by one loop
   over the machines whose body is the whole step (so it vectorises), and
   copied back.  The same body is compiled for several instruction sets
   (GCC/Clang target attributes; one plain build elsewhere), and asn.cells.
   compiled picks one by name: the widest the CPU has, unless told.
   Built by the package's build (setup.py, an optional extension: without a
   C compiler the package installs without it and the numpy lane runs). */

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <stdint.h>
#include <string.h>

#if defined(_MSC_VER) && !defined(__clang__)
#define restrict __restrict
#endif

typedef int16_t cell;

enum { BLOCK = 512 }; /* machines a block: its arrays, 44 kB, stay in L1 */

/* One block's state, rows of BLOCK cells: distinct arrays, so no aliasing. */
typedef struct {
    cell pos[3][BLOCK], goal[3][BLOCK], w[18][BLOCK], x[6][BLOCK], s[3][BLOCK];
    cell sgn[3][BLOCK], p[BLOCK], pold[BLOCK], r[BLOCK];
    cell c[BLOCK], std[BLOCK], step[BLOCK];
    uint16_t rnd[BLOCK];
} block_t;

/* The chunk as asn.batch.lane1982 holds it: rows of k cells (machines last),
   RND as int64; the recording's arrays (rows, n, 3) and (rows, n), or NULL. */
typedef struct {
    cell *pos, *goal, *w, *x, *s, *sgn, *p, *pold, *r, *c, *std, *step;
    int64_t *rnd;
    cell *rec_pos, *rec_p, *rec_r;
    double *rec_d2;
    int64_t k, lo, n;
} chunk_t;

#define CLAMP(v) ((v) < 0 ? 0 : (v) > 100 ? 100 : (v)) /* block 313's CLAMP */

#if defined(__GNUC__) || defined(__clang__)
#define INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define INLINE __forceinline
#else
#define INLINE inline
#endif

/* One step of len machines of a block: the whole of STEPS' body per machine.
   Cells wrap by the casts to cell.  Star-slash `a b d` is a*b/d toward zero:
   in int32 for UPDATE-WS's `C 10000`; elsewhere in float32, which is exact:
   a*b is below 2^24 in magnitude, so the float product is exact, and the
   correctly rounded quotient q of an exact a*b by d = 75 or 100 can't reach
   the integer past trunc(q) (q, below 2^18, is at least 1/d from it, more
   than half a float step there, 2^-7), so the cast's truncation gives
   trunc(q).  Float division vectorises on every x86 instruction set, where
   int32 multiplies and divisions by a constant need SSE4.1. */
static INLINE void step_body(block_t *restrict b, int len)
{
    for (int m = 0; m < len; m++) {
        /* SENSE: q = `p 100 75 star-slash`, wrapped; X = 25 - q, q + 25, CLAMPed */
        cell x[6];
        for (int i = 0; i < 3; i++) {
            cell q = (cell)(int32_t)((float)b->pos[i][m] * 100.0f / 75.0f);
            cell down = (cell)(25 - q), up = (cell)(q + 25);
            x[2 * i] = CLAMP(down);
            x[2 * i + 1] = CLAMP(up);
            b->x[2 * i][m] = x[2 * i];
            b->x[2 * i + 1][m] = x[2 * i + 1];
        }
        /* CALC-ACT: S = the sum of `W X 100 star-slash`; Y = sign(S + GAUSS) */
        uint16_t rnd = b->rnd[m];
        cell std = b->std[m], sg[3];
        for (int j = 0; j < 3; j++) {
            cell s = 0;
            for (int i = 0; i < 6; i++)
                s = (cell)(s + (cell)(int32_t)((float)b->w[6 * j + i][m] * (float)x[i] / 100.0f));
            b->s[j][m] = s;
            cell dist = 0; /* DIST: eight `100 CHOOSE`, each after a RANDOM */
            for (int d = 0; d < 8; d++) {
                rnd = (uint16_t)(rnd * 31421u + 6927u);
                dist = (cell)(dist + (cell)(((uint32_t)rnd * 100u) >> 16));
            }
            cell spread = (cell)(int32_t)((float)(cell)(dist - 400) * 122.0f / 100.0f);
            cell noise = (cell)(int32_t)((float)spread * (float)std / 100.0f); /* GAUSS */
            cell a = (cell)(s + noise);
            sg[j] = (cell)((a > 0) - (a < 0)); /* Y / 1.00 */
            b->sgn[j][m] = sg[j];
        }
        b->rnd[m] = rnd;
        /* ACT: joint += (Y 1 100 star-slash) STEPSIZE *; EVAL: P = the sum of e e * */
        cell step = b->step[m], p = 0;
        for (int i = 0; i < 3; i++) {
            cell at = (cell)(b->pos[i][m] + (cell)(sg[i] * step));
            b->pos[i][m] = at;
            cell e = (cell)(at - b->goal[i][m]);
            p = (cell)(p + (cell)(e * e));
        }
        /* REINF: R = POLD - P; TRACES: POLD = P */
        cell r = (cell)(b->pold[m] - p);
        b->p[m] = p;
        b->r[m] = r;
        b->pold[m] = p;
        /* UPDATE-WS: w_ji += ((x_i y_j 100 star-slash) R *) C 10000 star-slash. With
           Y +-1.00 or 0 that is the update of u = x_i R * or of -u (wrapped: the
           cell -32768 is its own negative), or nothing. */
        cell c = b->c[m];
        for (int i = 0; i < 6; i++) {
            cell u = (cell)(x[i] * r);
            cell v = (cell)((int32_t)u * c / 10000);
            cell vn = u == -32768 ? v : (cell)(-v); /* `-u C 10000 star-slash` */
            for (int j = 0; j < 3; j++) {
                cell dw = sg[j] > 0 ? v : sg[j] < 0 ? vn : 0;
                b->w[6 * j + i][m] = (cell)(b->w[6 * j + i][m] + dw);
            }
        }
    }
}

#define KERNEL(name, attributes) \
    attributes static void name(block_t *restrict b, int len) { step_body(b, len); }

#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#define DISPATCH 1
#if defined(__clang__)
#define WIDE "avx512f,avx512bw,avx512vl,avx512dq,avx2,fma,bmi,bmi2"
#else
#define WIDE "avx512f,avx512bw,avx512vl,avx512dq,avx2,fma,bmi,bmi2,prefer-vector-width=512"
#endif
KERNEL(step_avx512, __attribute__((target(WIDE))))
KERNEL(step_avx2, __attribute__((target("avx2,fma,bmi,bmi2"))))
#else
#define DISPATCH 0
#endif
KERNEL(step_baseline, )

typedef void (*kernel_t)(block_t *restrict, int);

/* The instruction sets: name, kernel, and whether this CPU has it. */
static const char *const NAMES[] = {"baseline", "avx2", "avx512"};
enum { N_ISAS = 3 };

static kernel_t kernel_of(int isa)
{
#if DISPATCH
    if (isa == 2) return step_avx512;
    if (isa == 1) return step_avx2;
#endif
    (void)isa;
    return step_baseline;
}

static int cpu_has(int isa)
{
    if (isa == 0) return 1;
#if DISPATCH
    __builtin_cpu_init();
    if (isa == 1) return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    if (isa == 2)
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
               __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
#endif
    return 0;
}

/* Copy rows of the chunk (stride k) in and out of a block's rows (stride BLOCK). */
static void rows_in(cell *to, const cell *from, int rows, int64_t k, int64_t m0, int len)
{
    for (int i = 0; i < rows; i++)
        memcpy(to + (size_t)i * BLOCK, from + i * k + m0, (size_t)len * sizeof(cell));
}

static void rows_out(cell *to, const cell *from, int rows, int64_t k, int64_t m0, int len)
{
    for (int i = 0; i < rows; i++)
        memcpy(to + i * k + m0, from + (size_t)i * BLOCK, (size_t)len * sizeof(cell));
}

#define IN(field, rows) rows_in(&b->field[0][0], ch->field, rows, k, m0, len)
#define IN1(field) rows_in(b->field, ch->field, 1, k, m0, len)
#define OUT(field, rows) rows_out(ch->field, &b->field[0][0], rows, k, m0, len)
#define OUT1(field) rows_out(ch->field, b->field, 1, k, m0, len)

/* Row `row` of the recording for the block's machines (chunk m0.., batch lo+m0..). */
static void record(const chunk_t *ch, const block_t *b, int64_t row, int64_t m0, int len)
{
    int64_t at = row * ch->n + ch->lo + m0;
    for (int m = 0; m < len; m++) {
        if (ch->rec_pos)
            for (int i = 0; i < 3; i++) ch->rec_pos[3 * (at + m) + i] = b->pos[i][m];
        if (ch->rec_p) ch->rec_p[at + m] = b->p[m];
        if (ch->rec_r) ch->rec_r[at + m] = b->r[m];
        if (ch->rec_d2) {
            double d2 = 0.0; /* the unwrapped sum of squared errors, exact */
            for (int i = 0; i < 3; i++) {
                double e = (double)b->pos[i][m] - (double)b->goal[i][m];
                d2 += e * e;
            }
            ch->rec_d2[at + m] = d2;
        }
    }
}

static int recording(const chunk_t *ch)
{
    return ch->rec_pos || ch->rec_p || ch->rec_r || ch->rec_d2;
}

/* n steps of every machine of the chunk, a block at a time. */
static void run(kernel_t step, const chunk_t *ch, int64_t n, int64_t every, block_t *b)
{
    int64_t k = ch->k;
    for (int64_t m0 = 0; m0 < k; m0 += BLOCK) {
        int len = (int)(k - m0 < BLOCK ? k - m0 : BLOCK);
        IN(pos, 3), IN(goal, 3), IN(w, 18), IN(x, 6), IN(s, 3), IN(sgn, 3);
        IN1(p), IN1(pold), IN1(r), IN1(c), IN1(std), IN1(step);
        for (int m = 0; m < len; m++) b->rnd[m] = (uint16_t)ch->rnd[m0 + m];
        for (int64_t t = 1; t <= n; t++) {
            step(b, len);
            if (every > 0 && t % every == 0 && recording(ch)) record(ch, b, t / every - 1, m0, len);
        }
        OUT(pos, 3), OUT(w, 18), OUT(x, 6), OUT(s, 3), OUT(sgn, 3);
        OUT1(p), OUT1(pold), OUT1(r);
        for (int m = 0; m < len; m++) ch->rnd[m0 + m] = (int64_t)b->rnd[m];
    }
}

#define P(type, address) ((type)(uintptr_t)(address))

static PyObject *py_run(PyObject *self, PyObject *args)
{
    const char *name;
    int isa;
    long long k, n, every, lo, total;
    unsigned long long a[17];
    chunk_t ch;
    (void)self;
    if (!PyArg_ParseTuple(args, "sLLLLLKKKKKKKKKKKKKKKKK", &name, &k, &n, &every, &lo, &total,
                          &a[0], &a[1], &a[2], &a[3], &a[4], &a[5], &a[6], &a[7], &a[8], &a[9],
                          &a[10], &a[11], &a[12], &a[13], &a[14], &a[15], &a[16]))
        return NULL;
    for (isa = 0; isa < N_ISAS && strcmp(name, NAMES[isa]) != 0; isa++) continue;
    if (isa == N_ISAS || !cpu_has(isa)) {
        PyErr_Format(PyExc_ValueError, "instruction set %s is not available here", name);
        return NULL;
    }
    if (k < 0 || n < 0 || every < 0) {
        PyErr_SetString(PyExc_ValueError, "k, n and every must not be negative");
        return NULL;
    }
    ch.pos = P(cell *, a[0]), ch.goal = P(cell *, a[1]), ch.w = P(cell *, a[2]);
    ch.x = P(cell *, a[3]), ch.s = P(cell *, a[4]), ch.sgn = P(cell *, a[5]);
    ch.p = P(cell *, a[6]), ch.pold = P(cell *, a[7]), ch.r = P(cell *, a[8]);
    ch.c = P(cell *, a[9]), ch.std = P(cell *, a[10]), ch.step = P(cell *, a[11]);
    ch.rnd = P(int64_t *, a[12]);
    ch.rec_pos = P(cell *, a[13]), ch.rec_p = P(cell *, a[14]), ch.rec_r = P(cell *, a[15]);
    ch.rec_d2 = P(double *, a[16]);
    ch.k = k, ch.lo = lo, ch.n = total;
    block_t *b = PyMem_RawMalloc(sizeof *b);
    if (!b) return PyErr_NoMemory();
    Py_BEGIN_ALLOW_THREADS
    run(kernel_of(isa), &ch, n, every, b);
    Py_END_ALLOW_THREADS
    PyMem_RawFree(b);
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
     "run(isa_name, k, n, every, lo, total, *addresses): n steps of a chunk of k machines"},
    {"isas", py_isas, METH_NOARGS,
     "isas(): the instruction sets built here that this CPU has, narrowest first"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "asn.cells._step1982",
    "The 1982 program's step in C (see asn.cells.compiled).", -1, methods,
};

PyMODINIT_FUNC PyInit__step1982(void) { return PyModule_Create(&module); }

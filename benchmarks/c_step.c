/* A straightforward single-threaded C version of the ASN step (blocks 303-317),
 * the yardstick of benchmarks/bench_batch.py and bench_compiled.py.
 *
 * Same arithmetic as src/asn (16-bit cells, star-slash through a 32-bit
 * product truncated toward zero, the LCG drawn 24 times a step), one machine at a
 * time, no tables. Runs N machines (RND 0..N-1) through MOVE-TO START, INIT
 * and STEPS steps with C 100 and STD 200, prints the CPU seconds the steps took,
 * and writes the final state for the benchmark to compare with the batch
 * engine's.
 *
 *   cc -O2 -o c_step c_step.c && ./c_step N STEPS OUT.bin
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

typedef int16_t cell;

// FORTH's star-slash ( a b c -- a*b/c ): 32-bit product, quotient toward zero.
static cell star_slash(int32_t a, int32_t b, int32_t c) {
    return (cell)((a * b) / c);      /* C division truncates toward zero */
}

typedef struct {
    cell pos[3], goal[3], w[3][6], x[6], s[3], y[3];
    cell p, pold, r, c, std, stepsize;
    uint16_t rnd;
} machine;

static cell choose100(machine *m) {
    m->rnd = (uint16_t)(m->rnd * 31421u + 6927u);          /* RANDOM */
    return (cell)(((uint32_t)m->rnd * 100u) >> 16);        /* 100 CHOOSE */
}

static cell gauss(machine *m) {
    cell dist = 0;
    for (int k = 0; k < 8; k++) dist = (cell)(dist + choose100(m));
    cell spread = star_slash((cell)(dist - 400), 122, 100);
    return star_slash(spread, m->std, 100);
}

static cell clamp(cell n) { return n < 0 ? 0 : n > 100 ? 100 : n; }

static void sense(machine *m) {
    for (int i = 0; i < 3; i++) {
        m->x[2 * i] = clamp((cell)(star_slash(m->pos[i], -100, 75) + 25));
        m->x[2 * i + 1] = clamp((cell)(star_slash(m->pos[i], 100, 75) + 25));
    }
}

static void calc_act(machine *m) {
    for (int j = 0; j < 3; j++) {
        cell total = 0;
        for (int i = 0; i < 6; i++)
            total = (cell)(total + star_slash(m->w[j][i], m->x[i], 100));
        m->s[j] = total;
        total = (cell)(total + gauss(m));
        m->y[j] = total > 0 ? 100 : total == 0 ? 0 : -100;
    }
}

static void act(machine *m) {
    for (int i = 0; i < 3; i++) {
        cell move = star_slash(m->y[i], 1, 100);
        m->pos[i] = (cell)(m->pos[i] + (cell)(move * m->stepsize));
    }
}

static void eval(machine *m) {
    cell total = 0;
    for (int i = 0; i < 3; i++) {
        cell e = (cell)(m->pos[i] - m->goal[i]);
        total = (cell)(total + star_slash(e, e, 1));
    }
    m->p = total;
}

static void learn_net(machine *m) {
    m->r = (cell)(m->pold - m->p);                          /* REINF */
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 6; i++) {                        /* UPDATE-WS */
            cell d = star_slash(m->x[i], m->y[j], 100);
            d = (cell)(d * m->r);
            d = star_slash(d, m->c, 10000);
            m->w[j][i] = (cell)(m->w[j][i] + d);
        }
}

int main(int argc, char **argv) {
    if (argc != 4) {
        fprintf(stderr, "usage: c_step N STEPS OUT.bin\n");
        return 2;
    }
    long n = atol(argv[1]), steps = atol(argv[2]);
    machine *ms = calloc((size_t)n, sizeof *ms);
    for (long k = 0; k < n; k++) {
        machine *m = &ms[k];
        m->rnd = (uint16_t)k;
        m->c = 100;
        m->std = 200;
        m->stepsize = 1;
        for (int i = 0; i < 3; i++) m->pos[i] = 10;          /* 10 10 10 MOVE-TO */
        eval(m);
        m->pold = m->p;                                      /* INIT's TRACES */
    }
    struct timespec t0, t1;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t0);
    for (long k = 0; k < n; k++) {
        machine *m = &ms[k];
        for (long t = 0; t < steps; t++) {
            sense(m);
            calc_act(m);
            act(m);
            eval(m);
            learn_net(m);
            m->pold = m->p;                                  /* TRACES */
        }
    }
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t1);
    printf("%.6f\n", (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
    FILE *f = fopen(argv[3], "wb");
    if (!f) return 1;
    for (long k = 0; k < n; k++) {
        machine *m = &ms[k];
        cell row[3 + 18 + 4] = {m->pos[0], m->pos[1], m->pos[2]};
        for (int j = 0; j < 3; j++)
            for (int i = 0; i < 6; i++) row[3 + 6 * j + i] = m->w[j][i];
        row[21] = (cell)m->rnd;
        row[22] = m->p;
        row[23] = m->pold;
        row[24] = m->r;
        fwrite(row, sizeof row, 1, f);
    }
    fclose(f);
    free(ms);
    return 0;
}

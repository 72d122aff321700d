/* The ASN step (blocks 303-317) as a structure-of-arrays C loop: the
 * reference of benchmarks/bench_compiled.py, built there with
 * `cc -O3 -march=native` for this machine's CPU.
 *
 * Same arithmetic as c_step.c and src/asn (16-bit cells, star-slash through
 * a 32-bit product truncated toward zero, the LCG drawn 24 times a step),
 * written independently of src/asn/cells/_step1982.c: int16 state, int32
 * intermediates, integer division, one array per cell across the machines,
 * the loop over the machines innermost so that it vectorises, and blocks of
 * BLOCK machines that stay in cache while they take all their steps.  Runs
 * N machines (RND 0..N-1) through MOVE-TO 10 10 10, INIT and STEPS steps
 * with C 100 and STD 200, prints the CPU seconds the steps took, and writes
 * the final state as c_step.c does.
 *
 *   cc -O3 -march=native -o soa_step soa_step.c && ./soa_step N STEPS OUT.bin
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

typedef int16_t cell;
enum { BLOCK = 1024 };

typedef struct {
    cell pos[3][BLOCK], goal[3][BLOCK], w[18][BLOCK];
    cell p[BLOCK], pold[BLOCK], r[BLOCK], c[BLOCK], std[BLOCK], step[BLOCK];
    uint16_t rnd[BLOCK];
} state;

static cell clamp(cell n) { return n < 0 ? 0 : n > 100 ? 100 : n; }

static void steps(state *restrict s, int len, long count)
{
    for (long t = 0; t < count; t++) {
        for (int m = 0; m < len; m++) {
            cell x[6], y[3];
            for (int i = 0; i < 3; i++) {                       /* SENSE */
                int32_t q = (int32_t)s->pos[i][m] * 100 / 75;
                x[2 * i] = clamp((cell)(25 - (cell)q));
                x[2 * i + 1] = clamp((cell)((cell)q + 25));
            }
            uint16_t rnd = s->rnd[m];
            for (int j = 0; j < 3; j++) {                       /* CALC-ACT */
                cell total = 0;
                for (int i = 0; i < 6; i++)
                    total = (cell)(total + (cell)((int32_t)s->w[6 * j + i][m] * x[i] / 100));
                cell dist = 0;                                  /* GAUSS */
                for (int k = 0; k < 8; k++) {
                    rnd = (uint16_t)(rnd * 31421u + 6927u);
                    dist = (cell)(dist + (cell)(((uint32_t)rnd * 100u) >> 16));
                }
                cell spread = (cell)((int32_t)(cell)(dist - 400) * 122 / 100);
                total = (cell)(total + (cell)((int32_t)spread * s->std[m] / 100));
                y[j] = (cell)((total > 0) - (total < 0));
            }
            s->rnd[m] = rnd;
            cell p = 0;
            for (int i = 0; i < 3; i++) {                       /* ACT, EVAL */
                cell at = (cell)(s->pos[i][m] + (cell)(y[i] * s->step[m]));
                s->pos[i][m] = at;
                cell e = (cell)(at - s->goal[i][m]);
                p = (cell)(p + (cell)(e * e));
            }
            cell r = (cell)(s->pold[m] - p);                    /* REINF */
            s->p[m] = p;
            s->r[m] = r;
            s->pold[m] = p;                                     /* TRACES */
            for (int j = 0; j < 3; j++)                         /* UPDATE-WS */
                for (int i = 0; i < 6; i++) {
                    cell d = (cell)((cell)(x[i] * y[j]) * r);
                    d = (cell)((int32_t)d * s->c[m] / 10000);
                    s->w[6 * j + i][m] = (cell)(s->w[6 * j + i][m] + d);
                }
        }
    }
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: soa_step N STEPS OUT.bin\n");
        return 2;
    }
    long n = atol(argv[1]), count = atol(argv[2]);
    long blocks = (n + BLOCK - 1) / BLOCK;
    state *all = calloc((size_t)blocks, sizeof *all);
    if (!all) return 1;
    for (long k = 0; k < n; k++) {
        state *s = &all[k / BLOCK];
        int m = (int)(k % BLOCK);
        s->rnd[m] = (uint16_t)k;
        s->c[m] = 100, s->std[m] = 200, s->step[m] = 1;
        cell p = 0;
        for (int i = 0; i < 3; i++) {                           /* 10 10 10 MOVE-TO */
            s->pos[i][m] = 10;
            p = (cell)(p + 100);
        }
        s->p[m] = s->pold[m] = p;                               /* INIT's EVAL, TRACES */
    }
    struct timespec t0, t1;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t0);
    for (long b = 0; b < blocks; b++) {
        long len = n - b * BLOCK < BLOCK ? n - b * BLOCK : BLOCK;
        steps(&all[b], (int)len, count);
    }
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t1);
    printf("%.6f\n", (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
    FILE *f = fopen(argv[3], "wb");
    if (!f) return 1;
    for (long k = 0; k < n; k++) {
        const state *s = &all[k / BLOCK];
        int m = (int)(k % BLOCK);
        cell row[25] = {s->pos[0][m], s->pos[1][m], s->pos[2][m]};
        for (int i = 0; i < 18; i++) row[3 + i] = s->w[i][m];
        row[21] = (cell)s->rnd[m];
        row[22] = s->p[m];
        row[23] = s->pold[m];
        row[24] = s->r[m];
        fwrite(row, sizeof row, 1, f);
    }
    fclose(f);
    free(all);
    return 0;
}

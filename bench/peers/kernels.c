/*
 * The plain C peers of bench/peers/run.sh: the Area and Correlation distances of every pair i < j
 * of a data file (raw little-endian float64, rows x samples), as a C programmer would write them.
 * Built with gcc -O3 -march=native, once without and once with -fopenmp (rows dealt out
 * dynamically to the threads).
 *
 *   kernels area|area8|areal1|areal1x4|corr <file> <rows> <samples> [repeats]
 *
 * area   the plain loop: two running sums (gcc keeps it scalar: without -ffast-math it may not
 *        reorder the additions)
 * area8  the same with 8 interleaved partial sums, the project's summation order, and max as a
 *        comparison: gcc vectorises that (AVX2 here)
 * areal1 for data without negative values (checked): the project's formulation, only sum|a-b|
 *        per pair, the row sums once per row
 * areal1x4 the same with the project's blocking (DistanceBatch.distances): rows taken four at a
 *        time, each later row j read once for the four (32 partial sums in registers)
 * corr   cross sums of all lags |L| <= floor(0.1 n) with the inner loop over lags (vectorised),
 *        then the Pearson correlation of each lag's overlap from prefix sums
 *
 * Prints RESULT lines like the project's ProjectSide (wall and process CPU seconds).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif

static double area(const double *x, const double *y, int n) {
    double l1 = 0, mx = 0;
    for (int k = 0; k < n; k++) {
        double a = x[k], b = y[k];
        l1 += fabs(a - b);
        mx += fmax(fabs(a), fabs(b));
    }
    return mx == 0 ? 0.0 : fmin(1.0, l1 / mx);
}

static double area8(const double *x, const double *y, int n) {
    double l[8] = {0}, h[8] = {0};
    int full = n & ~7, k = 0;
    for (; k < full; k += 8) {
        for (int j = 0; j < 8; j++) {
            double a = fabs(x[k + j]), b = fabs(y[k + j]);
            l[j] += fabs(x[k + j] - y[k + j]);
            h[j] += a > b ? a : b; /* fmax's NaN rules would keep gcc from vectorising; there is no NaN */
        }
    }
    double l1 = ((l[0] + l[4]) + (l[2] + l[6])) + ((l[1] + l[5]) + (l[3] + l[7]));
    double mx = ((h[0] + h[4]) + (h[2] + h[6])) + ((h[1] + h[5]) + (h[3] + h[7]));
    for (; k < n; k++) {
        l1 += fabs(x[k] - y[k]);
        mx += fmax(fabs(x[k]), fabs(y[k]));
    }
    return mx == 0 ? 0.0 : fmin(1.0, l1 / mx);
}

/* for rows without negative values: sum max(a,b) = (S_x + S_y + sum|a-b|)/2, only sum|a-b| per pair */
static double area_l1(const double *x, double sx, const double *y, double sy, int n) {
    double l[8] = {0};
    int full = n & ~7, k = 0;
    for (; k < full; k += 8) {
        for (int j = 0; j < 8; j++) {
            l[j] += fabs(x[k + j] - y[k + j]);
        }
    }
    double l1 = ((l[0] + l[4]) + (l[2] + l[6])) + ((l[1] + l[5]) + (l[3] + l[7]));
    for (; k < n; k++) {
        l1 += fabs(x[k] - y[k]);
    }
    double den = 0.5 * ((sx + sy) + l1);
    return den == 0 ? 0.0 : fmin(1.0, l1 / den);
}

/* sum|x-y_q| of x against four rows in one pass, each in the 8-partial-sum order of area_l1 */
#ifdef __AVX2__
#include <immintrin.h>
static double join4(__m256d lo, __m256d hi) {
    double q[4];
    _mm256_storeu_pd(q, _mm256_add_pd(lo, hi));
    return (q[0] + q[2]) + (q[1] + q[3]);
}
#endif

/* written with AVX2 intrinsics (gcc does not vectorise the four streams by itself), else pair by pair */
static void l1x4(const double *x, const double *const y[4], int n, double out[4]) {
#ifdef __AVX2__
    const __m256d sign = _mm256_set1_pd(-0.0);
    __m256d a0 = _mm256_setzero_pd(), a1 = a0, b0 = a0, b1 = a0, c0 = a0, c1 = a0, d0 = a0, d1 = a0;
    const double *y0 = y[0], *y1 = y[1], *y2 = y[2], *y3 = y[3];
    int full = n & ~7, k = 0;
    for (; k < full; k += 8) {
        __m256d x0 = _mm256_loadu_pd(x + k), x1 = _mm256_loadu_pd(x + k + 4);
        a0 = _mm256_add_pd(a0, _mm256_andnot_pd(sign, _mm256_sub_pd(x0, _mm256_loadu_pd(y0 + k))));
        a1 = _mm256_add_pd(a1, _mm256_andnot_pd(sign, _mm256_sub_pd(x1, _mm256_loadu_pd(y0 + k + 4))));
        b0 = _mm256_add_pd(b0, _mm256_andnot_pd(sign, _mm256_sub_pd(x0, _mm256_loadu_pd(y1 + k))));
        b1 = _mm256_add_pd(b1, _mm256_andnot_pd(sign, _mm256_sub_pd(x1, _mm256_loadu_pd(y1 + k + 4))));
        c0 = _mm256_add_pd(c0, _mm256_andnot_pd(sign, _mm256_sub_pd(x0, _mm256_loadu_pd(y2 + k))));
        c1 = _mm256_add_pd(c1, _mm256_andnot_pd(sign, _mm256_sub_pd(x1, _mm256_loadu_pd(y2 + k + 4))));
        d0 = _mm256_add_pd(d0, _mm256_andnot_pd(sign, _mm256_sub_pd(x0, _mm256_loadu_pd(y3 + k))));
        d1 = _mm256_add_pd(d1, _mm256_andnot_pd(sign, _mm256_sub_pd(x1, _mm256_loadu_pd(y3 + k + 4))));
    }
    double l[4] = {join4(a0, a1), join4(b0, b1), join4(c0, c1), join4(d0, d1)};
    for (int q = 0; q < 4; q++) {
        for (int t = k; t < n; t++) {
            l[q] += fabs(x[t] - y[q][t]);
        }
        out[q] = l[q];
    }
#else
    for (int q = 0; q < 4; q++) {
        double l[8] = {0};
        int full = n & ~7, k = 0;
        for (; k < full; k += 8) {
            for (int j = 0; j < 8; j++) {
                l[j] += fabs(x[k + j] - y[q][k + j]);
            }
        }
        double l1 = ((l[0] + l[4]) + (l[2] + l[6])) + ((l[1] + l[5]) + (l[3] + l[7]));
        for (; k < n; k++) {
            l1 += fabs(x[k] - y[q][k]);
        }
        out[q] = l1;
    }
#endif
}

static double from_l1(double l1, double sx, double sy) {
    double den = 0.5 * ((sx + sy) + l1);
    return den == 0 ? 0.0 : fmin(1.0, l1 / den);
}

/* a centred series with the sum and variance term of each lag's window as x and as y (NAN: constant) */
typedef struct {
    double *c, *xs, *xv, *ys, *yv;
    int constant;
} series;

static void prepare(series *s, const double *v, int n, int max_lag) {
    double mean = 0, lo = v[0], hi = v[0];
    for (int k = 0; k < n; k++) {
        mean += v[k];
        lo = fmin(lo, v[k]);
        hi = fmax(hi, v[k]);
    }
    mean /= n;
    s->constant = lo == hi;
    s->c = malloc(sizeof(double) * n);
    double *p = calloc(n + 1, sizeof(double)), *q = calloc(n + 1, sizeof(double));
    for (int k = 0; k < n; k++) {
        s->c[k] = v[k] - mean;
        p[k + 1] = p[k] + s->c[k];
        q[k + 1] = q[k] + s->c[k] * s->c[k];
    }
    int lags = 2 * max_lag + 1;
    s->xs = malloc(sizeof(double) * lags);
    s->xv = malloc(sizeof(double) * lags);
    s->ys = malloc(sizeof(double) * lags);
    s->yv = malloc(sizeof(double) * lags);
    for (int t = 0; t < lags; t++) {
        int lag = t - max_lag, a = abs(lag), m = n - a;
        int fx = lag >= 0 ? 0 : a, fy = lag > 0 ? a : 0; /* window starts */
        double sx = p[fx + m] - p[fx], qx = q[fx + m] - q[fx];
        double sy = p[fy + m] - p[fy], qy = q[fy + m] - q[fy];
        double vx = m * qx - sx * sx, vy = m * qy - sy * sy;
        s->xs[t] = sx;
        s->xv[t] = vx <= 1e-12 * m * qx + 2.2250738585072014e-308 ? NAN : vx;
        s->ys[t] = sy;
        s->yv[t] = vy <= 1e-12 * m * qy + 2.2250738585072014e-308 ? NAN : vy;
    }
    free(p);
    free(q);
}

static double corr(const series *x, const series *y, int n, int max_lag, double *cross) {
    if (x->constant || y->constant) {
        return x->constant && y->constant ? 0.0 : 1.0;
    }
    int lags = 2 * max_lag + 1;
    memset(cross, 0, sizeof(double) * lags);
    for (int i = 0; i < n; i++) { /* cross[max_lag + L] += x[i] * y[i + L] */
        double xi = x->c[i];
        int lo = -max_lag > -i ? -max_lag : -i;
        int hi = max_lag < n - 1 - i ? max_lag : n - 1 - i;
        const double *yb = y->c + i + lo;
        double *cb = cross + max_lag + lo;
        for (int k = 0; k <= hi - lo; k++) {
            cb[k] += xi * yb[k];
        }
    }
    double best = 0;
    for (int t = 0; t < lags; t++) {
        double m = n - abs(t - max_lag), r;
        int cx = isnan(x->xv[t]), cy = isnan(y->yv[t]);
        if (cx || cy) {
            r = cx && cy ? 1.0 : 0.0;
        } else {
            r = (m * cross[t] - x->xs[t] * y->ys[t]) / sqrt(x->xv[t] * y->yv[t]);
        }
        if (r > best) {
            best = fmin(1.0, r);
        }
    }
    return 1.0 - best;
}

static double now(clockid_t c) {
    struct timespec t;
    clock_gettime(c, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

int main(int argc, char **argv) {
    if (argc < 5) {
        fprintf(stderr, "usage: kernels area|area8|areal1|areal1x4|corr <file> <rows> <samples> [repeats]\n");
        return 2;
    }
    const char *work = argv[1];
    int rows = atoi(argv[3]), n = atoi(argv[4]), repeats = argc > 5 ? atoi(argv[5]) : 3;
    double *data = malloc(sizeof(double) * rows * n);
    FILE *f = fopen(argv[2], "rb");
    if (!f || fread(data, sizeof(double), (size_t) rows * n, f) != (size_t) rows * n) {
        fprintf(stderr, "kernels: cannot read %d x %d doubles from %s\n", rows, n, argv[2]);
        return 1;
    }
    fclose(f);
    int max_lag = (int) floor(0.1 * n), is_corr = strcmp(work, "corr") == 0;
    int is8 = strcmp(work, "area8") == 0, isx4 = strcmp(work, "areal1x4") == 0;
    int isl1 = strcmp(work, "areal1") == 0 || isx4;
    double *sums = malloc(sizeof(double) * rows);
    for (int i = 0; i < rows; i++) {
        double t = 0;
        for (int k = 0; k < n; k++) {
            if (isl1 && data[(size_t) i * n + k] < 0) {
                fprintf(stderr, "kernels: areal1 needs data without negative values\n");
                return 2;
            }
            t += fabs(data[(size_t) i * n + k]);
        }
        sums[i] = t;
    }
    series *s = NULL;
    if (is_corr) {
        s = malloc(sizeof(series) * rows);
        for (int i = 0; i < rows; i++) {
            prepare(&s[i], data + (size_t) i * n, n, max_lag);
        }
    }
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    double pairs = (double) rows * (rows - 1) / 2;
    for (int rep = 0; rep <= repeats; rep++) {
        double w0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID), total = 0;
#pragma omp parallel reduction(+ : total)
        {
            double *cross = malloc(sizeof(double) * (2 * max_lag + 1));
#pragma omp for schedule(dynamic, 1)
            for (int i0 = 0; i0 < (isx4 ? rows : 0); i0 += 4) {
                if (i0 + 4 > rows) { /* the last rows, fewer than four: pair by pair */
                    for (int i = i0; i < rows; i++) {
                        for (int j = i + 1; j < rows; j++) {
                            total += area_l1(data + (size_t) i * n, sums[i], data + (size_t) j * n, sums[j], n);
                        }
                    }
                    continue;
                }
                const double *y[4];
                for (int q = 0; q < 4; q++) {
                    y[q] = data + (size_t) (i0 + q) * n;
                }
                double l[4];
                for (int j = i0 + 1; j < rows; j++) {
                    l1x4(data + (size_t) j * n, y, n, l);
                    for (int q = 0; q < 4; q++) {
                        if (j > i0 + q) {
                            total += from_l1(l[q], sums[i0 + q], sums[j]);
                        }
                    }
                }
            }
#pragma omp for schedule(dynamic, 1)
            for (int i = 0; i < (isx4 ? 0 : rows); i++) {
                for (int j = i + 1; j < rows; j++) {
                    if (is_corr) {
                        total += corr(&s[i], &s[j], n, max_lag, cross);
                    } else if (isl1) {
                        total += area_l1(data + (size_t) i * n, sums[i], data + (size_t) j * n, sums[j], n);
                    } else if (is8) {
                        total += area8(data + (size_t) i * n, data + (size_t) j * n, n);
                    } else {
                        total += area(data + (size_t) i * n, data + (size_t) j * n, n);
                    }
                }
            }
            free(cross);
        }
        double wall = now(CLOCK_MONOTONIC) - w0, cpu = now(CLOCK_PROCESS_CPUTIME_ID) - c0;
        if (rep > 0) { /* the first run warms caches up */
            printf("RESULT %s c-%s%s threads=%d wall_s=%.4f cpu_s=%.4f units=%.6e check=%.9e\n",
                   is_corr ? "corr" : "area", work, threads > 1 ? "-omp" : "", threads, wall, cpu,
                   is_corr ? pairs : pairs * n, total);
            fflush(stdout);
        }
    }
    return 0;
}

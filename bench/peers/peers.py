"""The numpy/scipy peers of bench/peers/run.sh, on the same data files and the same distances.

  python peers.py area <file> <rows> <samples> [repeats]     scipy pdist, cityblock formulation
  python peers.py corr-fft <file> <rows> <samples> [repeats] numpy batched FFT (spectra once, irfft per row)
  python peers.py corr-gemm <file> <rows> <samples> [repeats] one GEMM per lag (BLAS threads: OPENBLAS_NUM_THREADS)
  python peers.py linkage <file> <rows> <samples> [repeats]  area distances by pdist, scipy single linkage

Prints RESULT lines like the project's ProjectSide: wall and CPU seconds (process CPU time, all threads).

The area distance d = sum|a-b| / sum max(|a|,|b|) (ComparatorDoubleArea): since
max(|a|,|b|) = (|a| + |b| + ||a|-|b||)/2, the denominator is (S_i + S_j + cityblock(|X|)_ij)/2 with
S_i = sum|x_i|; for non-negative data cityblock(|X|) = cityblock(X), so one pdist suffices.
The correlation distance (ComparatorDoubleCorrelation): 1 - max(0, max over |lag| <= floor(0.1 n) of
the Pearson correlation of the overlap), constant windows as the project treats them.
"""
import math
import sys
import time

import numpy as np
from scipy.cluster.hierarchy import fcluster, linkage
from scipy.spatial.distance import pdist

CONSTANT = 1e-12


def load(path, rows, samples):
    return np.fromfile(path, dtype="<f8").reshape(rows, samples)


def area_condensed(x):
    l1 = pdist(x, "cityblock")
    s = np.abs(x).sum(axis=1)
    if (x >= 0).all():
        d2 = l1
    else:
        d2 = pdist(np.abs(x), "cityblock")
    n = x.shape[0]
    den = np.empty_like(l1)
    pos = 0
    for i in range(n - 1):  # S_i + S_j over the condensed order, row by row
        k = n - 1 - i
        den[pos:pos + k] = s[i] + s[i + 1:]
        pos += k
    den = (den + d2) * 0.5
    with np.errstate(invalid="ignore", divide="ignore"):
        d = np.where(den == 0, 0.0, np.minimum(1.0, l1 / den))
    return d


def windows(xc, max_lag):
    """Per lag (index max_lag + lag): sum and variance term of x's window (as x) and of y's (as y); NaN = constant."""
    rows, n = xc.shape
    p = np.concatenate([np.zeros((rows, 1)), np.cumsum(xc, axis=1)], axis=1)
    q = np.concatenate([np.zeros((rows, 1)), np.cumsum(xc * xc, axis=1)], axis=1)
    a = np.arange(max_lag + 1)
    m = (n - a).astype(np.float64)
    head_s = p[:, n - a] - p[:, [0]]
    head_q = q[:, n - a] - q[:, [0]]
    tail_s = p[:, [n]] - p[:, a]
    tail_q = q[:, [n]] - q[:, a]

    def var(s, qq):
        v = m * qq - s * s
        return np.where(v <= CONSTANT * m * qq + np.finfo(float).tiny, np.nan, v)

    hv, tv = var(head_s, head_q), var(tail_s, tail_q)
    # lag L >= 0: x head a=L, y tail a=L; lag L < 0: x tail a=-L, y head a=-L
    neg = slice(max_lag, 0, -1)
    xs = np.concatenate([tail_s[:, neg], head_s], axis=1)
    xv = np.concatenate([tv[:, neg], hv], axis=1)
    ys = np.concatenate([head_s[:, neg], tail_s], axis=1)
    yv = np.concatenate([hv[:, neg], tv], axis=1)
    mm = np.concatenate([m[neg], m])
    return mm, xs, xv, ys, yv


def lag_correlation(cross, mm, sx, vx, sy, vy):
    """cross: (..., lags); the others broadcast. Returns max over lags of the clamped correlation."""
    with np.errstate(invalid="ignore", divide="ignore"):
        r = (mm * cross - sx * sy) / np.sqrt(vx * vy)
    cx, cy = np.isnan(vx), np.isnan(vy)
    r = np.where(cx | cy, np.where(cx & cy, 1.0, 0.0), r)
    r = np.where(r > 0, np.minimum(1.0, r), 0.0)
    return r.max(axis=-1)


def corr_fft(x):
    rows, n = x.shape
    max_lag = int(math.floor(0.1 * n))
    xc = x - x.mean(axis=1, keepdims=True)
    const = x.min(axis=1) == x.max(axis=1)
    mm, xs, xv, ys, yv = windows(xc, max_lag)
    size = 1 << int(math.ceil(math.log2(n + max_lag)))
    f = np.fft.rfft(xc, size, axis=1)
    total = 0.0
    for i in range(rows - 1):
        r = np.fft.irfft(np.conj(f[i])[None, :] * f[i + 1:], size, axis=1)
        cross = np.concatenate([r[:, size - max_lag:], r[:, :max_lag + 1]], axis=1)
        c = lag_correlation(cross, mm, xs[i], xv[i], ys[i + 1:], yv[i + 1:])
        d = 1.0 - c
        ci, cj = const[i], const[i + 1:]
        d = np.where(ci | cj, np.where(ci & cj, 0.0, 1.0), d)
        total += d.sum()
    return total


def corr_gemm(x):
    rows, n = x.shape
    max_lag = int(math.floor(0.1 * n))
    xc = x - x.mean(axis=1, keepdims=True)
    const = x.min(axis=1) == x.max(axis=1)
    mm, xs, xv, ys, yv = windows(xc, max_lag)
    best = np.zeros((rows, rows))
    for lag in range(max_lag + 1):
        c = xc[:, :n - lag] @ xc[:, lag:].T  # c[i, j] = sum_p x_i[p] x_j[p + lag]
        for sign, cross in ((1, c), (-1, c.T)) if lag else ((1, c),):
            t = max_lag + sign * lag
            r = lag_correlation(cross[..., None], mm[t], xs[:, t][:, None, None], xv[:, t][:, None, None],
                                ys[:, t][None, :, None], yv[:, t][None, :, None])
            np.maximum(best, r, out=best)
    d = 1.0 - best
    d = np.where(const[:, None] | const[None, :], np.where(const[:, None] & const[None, :], 0.0, 1.0), d)
    iu = np.triu_indices(rows, 1)
    return d[iu].sum()


def single_linkage(x, threshold=0.15):
    d = area_condensed(x)
    z = linkage(d, "single")
    labels = fcluster(z, threshold, criterion="distance")
    # numbered by first member, like the project's
    seen = {}
    out = [seen.setdefault(l, len(seen)) for l in labels]
    h = 1
    for l in out:
        h = (h * 1_000_003 + l) & 0xFFFFFFFFFFFFFFFF
    return "%d:%x" % (len(seen), h)


def main():
    work, path, rows, samples = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    repeats = int(sys.argv[5]) if len(sys.argv) > 5 else 3
    x = load(path, rows, samples)
    pairs = rows * (rows - 1) // 2
    fn, units = {
        "area": (lambda: "%.9e" % area_condensed(x).sum(), pairs * samples),
        "corr-fft": (lambda: "%.9e" % corr_fft(x), pairs),
        "corr-gemm": (lambda: "%.9e" % corr_gemm(x), pairs),
        "linkage": (lambda: single_linkage(x), rows),
    }[work]
    name = {"corr-fft": "corr", "corr-gemm": "corr"}.get(work, work)
    impl = {"area": "scipy-pdist", "corr-fft": "numpy-fft", "corr-gemm": "numpy-gemm", "linkage": "scipy-linkage"}[work]
    import os
    threads = int(os.environ.get("OPENBLAS_NUM_THREADS", "1")) if work == "corr-gemm" else 1
    for _ in range(repeats):
        c0, t0 = time.process_time(), time.perf_counter()
        check = fn()
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        print("RESULT %s %s threads=%d wall_s=%.4f cpu_s=%.4f units=%.6e check=%s"
              % (name, impl, threads, wall, cpu, units, check), flush=True)


if __name__ == "__main__":
    main()

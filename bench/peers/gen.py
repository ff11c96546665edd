"""Writes the benchmark data files of bench/peers/run.sh: raw little-endian float64, rows x samples.

area_2000x256.f64   2 + sin(f*k*0.05) + 0.1 N(0,1), f in 1..4 (positive: the shapes of ComparatorBenchmark)
corr_1000x256.f64   the same kind of series, 1,000 of them
noise_20000x256.f64 pure noise N(0,1), no structure: single linkage finds only singletons

Usage: python gen.py <folder>. Deterministic (seeded), so every run compares on the same data.
"""
import os
import sys

import numpy as np


def shapes(rows, n, seed):
    r = np.random.default_rng(seed)
    f = r.integers(1, 5, size=(rows, 1)).astype(np.float64)
    k = np.arange(n, dtype=np.float64)[None, :]
    return 2.0 + np.sin(f * k * 0.05) + 0.1 * r.standard_normal((rows, n))


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    files = {
        "area_2000x256.f64": lambda: shapes(2000, 256, 5),
        "corr_1000x256.f64": lambda: shapes(1000, 256, 6),
        "noise_20000x256.f64": lambda: np.random.default_rng(7).standard_normal((20000, 256)),
    }
    for name, make in files.items():
        path = os.path.join(out, name)
        if not os.path.exists(path):
            make().astype("<f8").tofile(path + ".tmp")
            os.replace(path + ".tmp", path)


if __name__ == "__main__":
    main()

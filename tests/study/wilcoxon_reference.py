"""Reference values for tests/study/statistics_test.cc (Wilcoxon signed-rank).

Run with the Debian python (scipy 1.10.1):  /usr/bin/python3 tests/study/wilcoxon_reference.py
and paste the printed values into the tests named in each line.
"""
import warnings

import numpy as np
import scipy
from scipy import stats

warnings.simplefilter("ignore")

CASES = {
    # exact null distribution, no ties, no zeros
    "exact_no_ties": ([1.8, 3.1, 0.4, 2.7, 5.2, 4.4, 6.1, 0.9], [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]),
    # exact, tied absolute differences (midranks; scipy truncates r_plus to an integer)
    "exact_ties": ([3.0, 5.0, 2.0, 7.0, 4.0, 6.0, 9.0], [1.0, 2.0, 4.0, 3.0, 2.0, 7.0, 5.0]),
    # midranks summing to a half (r_plus = 19.5): scipy's exact branch uses int(r_plus) = 19
    "exact_half_ranks": ([2.0, 0.0, 3.0, 4.0, 5.0, 6.0], [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]),
    # zero differences: scipy switches to the normal approximation and drops the zeros
    "zeros": ([4.0, 6.0, 3.0, 8.0, 5.0, 7.0, 10.0, 2.0], [4.0, 3.0, 3.0, 5.0, 1.0, 9.0, 4.0, 5.0]),
    # n = 60 > 50: normal approximation, with ties
    "normal_large": (list(np.round(np.sin(np.arange(60) * 1.7) * 5 + 0.8, 1)), [0.0] * 60),
}


def main():
    print("scipy", scipy.__version__)
    for name, (x, y) in CASES.items():
        x, y = np.asarray(x), np.asarray(y)
        for alternative in ("two-sided", "greater", "less"):
            r = stats.wilcoxon(x, y, alternative=alternative)
            print(f"{name:16s} {alternative:9s} statistic={r.statistic!r} p={r.pvalue!r}")
    print("normal_large x =", list(CASES["normal_large"][0]))
    # a run that never reached a target is +inf; scipy cannot take inf - inf, so the test's
    # convention (both infinite: zero difference; one infinite: above every finite difference)
    # is fed to scipy as the differences themselves, with 1e6 standing in for infinity
    d = np.array([0.0, 1e6, -2.0, 3.0, 1e6, 4.0, -1.0, 5.0, 6.0, 7.0])
    for alternative in ("two-sided", "greater"):
        r = stats.wilcoxon(d, alternative=alternative)
        print(f"{'infinite':16s} {alternative:9s} statistic={r.statistic!r} p={r.pvalue!r}")


if __name__ == "__main__":
    main()

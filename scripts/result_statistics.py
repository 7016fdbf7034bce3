"""Statistics of the result tables: moments and an exact rank test.

Runs are the independent units of the paper's protocol (each has its own
seed), so comparisons between rows test per-run mean rewards, not the pooled
test episodes (those share the 100 test references and are not independent).
"""
import functools
import math


def mean_std(values):
    """Mean and population standard deviation; (nan, nan) for no values."""
    if not values:
        return float("nan"), float("nan")
    mean = sum(values) / len(values)
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / len(values))


def sample_std(values):
    """Standard deviation with Bessel's correction; nan below two values."""
    if len(values) < 2:
        return float("nan")
    mean = sum(values) / len(values)
    return math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))


@functools.lru_cache(maxsize=None)
def _rank_sum_arrangements(m, n, u):
    """Orderings of m + n distinct values in which exactly u of the m*n
    (first, second) pairs have the first value greater."""
    if u < 0 or u > m * n:
        return 0
    if m == 0 or n == 0:
        return 1 if u == 0 else 0
    # The largest value is either one of the m (beating all n) or one of the n.
    return _rank_sum_arrangements(m - 1, n, u - n) + _rank_sum_arrangements(m, n - 1, u)


def mann_whitney_greater(first, second):
    """One-sided exact Mann-Whitney test that `first` tends to be larger.

    Returns (u, p): u counts the pairs in which first beats second (ties
    count one half), p is the probability of a u at least this large when
    both samples come from one distribution (exact, no normal approximation;
    ties are rounded against the claim). p is nan when a sample is empty.
    """
    m, n = len(first), len(second)
    if m == 0 or n == 0:
        return float("nan"), float("nan")
    u = sum(1.0 if a > b else 0.5 if a == b else 0.0 for a in first for b in second)
    threshold = math.floor(u)
    extreme = sum(_rank_sum_arrangements(m, n, k) for k in range(threshold, m * n + 1))
    return u, extreme / math.comb(m + n, m)

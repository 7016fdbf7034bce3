"""Unit tests of result_statistics (run by ctest: python_result_scripts)."""
import itertools
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import result_statistics as stats  # noqa: E402


def enumerated_p(first, second):
    """The exact p-value by brute force over every split of the pooled values."""
    pooled = first + second
    observed = stats.mann_whitney_greater(first, second)[0]
    count = total = 0
    for chosen in itertools.combinations(range(len(pooled)), len(first)):
        a = [pooled[i] for i in chosen]
        b = [pooled[i] for i in range(len(pooled)) if i not in chosen]
        total += 1
        count += stats.mann_whitney_greater(a, b)[0] >= observed
    return count / total


class MomentsTest(unittest.TestCase):
    def test_mean_and_population_std(self):
        self.assertEqual(stats.mean_std([1.0, 3.0]), (2.0, 1.0))

    def test_sample_std_uses_bessel_correction(self):
        self.assertAlmostEqual(stats.sample_std([1.0, 3.0]), math.sqrt(2.0))

    def test_empty_and_single_values_are_nan(self):
        self.assertTrue(math.isnan(stats.mean_std([])[0]))
        self.assertTrue(math.isnan(stats.sample_std([5.0])))


class MannWhitneyTest(unittest.TestCase):
    def test_complete_separation_has_the_smallest_p(self):
        u, p = stats.mann_whitney_greater([10.0, 11.0, 12.0], [1.0, 2.0, 3.0])
        self.assertEqual(u, 9.0)
        self.assertAlmostEqual(p, 1.0 / math.comb(6, 3))

    def test_reversed_samples_have_p_one(self):
        self.assertEqual(stats.mann_whitney_greater([1.0, 2.0], [5.0, 6.0])[1], 1.0)

    def test_matches_brute_force_enumeration(self):
        first, second = [3.1, 0.4, 2.2, 5.0], [1.0, 0.2, 2.5, -1.0, 0.3]
        self.assertAlmostEqual(stats.mann_whitney_greater(first, second)[1],
                               enumerated_p(first, second))

    def test_p_values_over_all_u_sum_to_one(self):
        m, n = 4, 6
        total = sum(stats._rank_sum_arrangements(m, n, u) for u in range(m * n + 1))
        self.assertEqual(total, math.comb(m + n, m))

    def test_ties_count_one_half(self):
        self.assertEqual(stats.mann_whitney_greater([1.0], [1.0])[0], 0.5)

    def test_empty_sample_gives_nan(self):
        self.assertTrue(math.isnan(stats.mann_whitney_greater([], [1.0])[1]))


if __name__ == "__main__":
    unittest.main()

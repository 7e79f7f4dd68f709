#!/usr/bin/python3
"""The one Python percentile (tools/report/recording_report/percentile.py): the same values and
results as the C++ one's test (tests/unit/percentile_test.cpp), and numpy's default agrees."""
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "tools", "report"))
from recording_report.percentile import percentile  # noqa: E402


class Percentile(unittest.TestCase):
    def test_interpolates_between_closest_ranks(self):
        values = [4.0, 1.0, 3.0, 2.0]  # sorted 1 2 3 4, rank = p * 3
        self.assertEqual(percentile(values, 0.0), 1.0)
        self.assertEqual(percentile(values, 0.5), 2.5)
        self.assertAlmostEqual(percentile(values, 0.9), 3.7, places=12)
        self.assertEqual(percentile(values, 1.0), 4.0)

    def test_odd_count_median_is_the_middle_value(self):
        values = [50, 10, 40, 20, 30]
        self.assertEqual(percentile(values, 0.5), 30.0)
        self.assertAlmostEqual(percentile(values, 0.99), 49.6, places=12)

    def test_one_value_is_every_percentile(self):
        self.assertEqual(percentile([7], 0.0), 7.0)
        self.assertEqual(percentile([7], 0.99), 7.0)

    def test_refuses_no_values_and_fractions_outside_zero_to_one(self):
        for values, fraction in (([], 0.5), ([1.0], 1.5), ([1.0], -0.1)):
            with self.assertRaises(ValueError):
                percentile(values, fraction)

    def test_numpy_default_is_the_same_rule(self):
        rng = np.random.default_rng(3)
        for n in (1, 2, 5, 100, 1001):
            values = rng.exponential(1.0, n)
            for fraction in (0.0, 0.5, 0.9, 0.99, 1.0):
                self.assertAlmostEqual(percentile(values, fraction), float(np.percentile(values, fraction * 100)),
                                       places=12)


if __name__ == "__main__":
    unittest.main()

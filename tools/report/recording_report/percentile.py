"""The one percentile rule of the project (Python side; the C++ side is
common/station/include/teleop/process/percentile.hpp, same rule): linear interpolation between the
two closest ranks, rank = fraction * (n - 1) on the sorted values (Hyndman & Fan type 7, numpy's
default). Used by the report, the latency benchmark analysis and the tests."""
import math


def percentile(values, fraction):
    """Percentile `fraction` (0..1) of a sequence of numbers (any order). Raises ValueError when
    there are none or the fraction is outside 0..1."""
    ordered = sorted(float(v) for v in values)
    if not ordered:
        raise ValueError("percentile of no values")
    if not 0.0 <= fraction <= 1.0:
        raise ValueError(f"percentile fraction {fraction} outside 0..1")
    rank = fraction * (len(ordered) - 1)
    below = int(math.floor(rank))
    above = min(below + 1, len(ordered) - 1)
    return ordered[below] + (rank - below) * (ordered[above] - ordered[below])

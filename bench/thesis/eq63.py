"""What the eq. 63 scripts share: Table 5's weights, in the order of eq. 63's
terms (f0, f1, SPL-bar, STD), and Pareto dominance between points whose
every coordinate is minimised."""

WEIGHTS = {"1 (equal)": (0.25, 0.25, 0.25, 0.25), "2 (f0)": (0.35, 0.15, 0.25, 0.25),
           "3 (SPL)": (0.25, 0.15, 0.35, 0.25), "4 (STD low)": (0.8 / 3, 0.8 / 3, 0.8 / 3, 0.2)}


def dominates(a, b):
    """a is as good as b in every coordinate (minimised) and better in one."""
    return all(x <= y for x, y in zip(a, b)) and any(x < y for x, y in zip(a, b))

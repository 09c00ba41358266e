from __future__ import annotations

from itertools import pairwise

from whichone.features.levels import MAX_CUT_SETS, cluster_levels, contiguous_runs


def test_tolerance_groups_crooked_rows() -> None:
    assert cluster_levels([0.0, 0.011, 0.1, 0.105, 0.3], 0.02) == [0, 0, 1, 1, 2]


def test_exact_levels_without_tolerance() -> None:
    assert cluster_levels([3.0, 1.0, 3.0, 2.0], None) == [2, 0, 2, 1]


def test_single_linkage_chains_small_gaps() -> None:
    assert cluster_levels([0.0, 0.015, 0.03, 0.045], 0.02) == [0, 0, 0, 0]


def test_contiguous_runs_counts() -> None:
    runs = contiguous_runs(5, 3)
    assert len(runs) == 4 + 6  # C(4,1) two-way cuts + C(4,2) three-way cuts
    for partition in runs:
        assert partition[0][0] == 0 and partition[-1][1] == 4
        for (_, last), (first, _) in pairwise(partition):
            assert first == last + 1
    assert contiguous_runs(1, 3) == []


def test_contiguous_runs_beyond_the_limit_stay_near_balanced() -> None:
    runs = contiguous_runs(300, 3, limit=64)
    assert 0 < len(runs) < 300
    assert ((0, 149), (150, 299)) in runs


def test_many_options_over_a_long_line_stay_few_and_balanced() -> None:
    """8 options over 64 levels are C(63, 7), about 553 million ways: only near-balanced
    cuts are kept, and every number of runs from 2 to 8 is still offered."""
    runs = contiguous_runs(64, 8)
    assert len(runs) <= 7 * MAX_CUT_SETS
    assert {len(partition) for partition in runs} == set(range(2, 9))
    assert tuple((8 * j, 8 * j + 7) for j in range(8)) in runs  # the balanced cut
    assert len(contiguous_runs(63, 2)) == 62  # few enough: every cut, as before
    assert len(contiguous_runs(20, 4)) == 19 + 171 + 969  # C(19, k) <= MAX_CUT_SETS: every cut

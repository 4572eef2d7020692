"""The seed ranges (tether_env.tasks.seeds): disjoint, and every tool's defaults inside the right one."""
from __future__ import annotations

import itertools

import pytest

from tether_env.tasks import seeds


def test_the_ranges_never_overlap():
    for a, b in itertools.combinations(seeds.RANGES, 2):
        assert a.stop <= b.first or b.stop <= a.first, (a.name, b.name)
    assert [r.first for r in seeds.RANGES] == sorted(r.first for r in seeds.RANGES)


def test_membership_and_counts():
    h = seeds.HELDOUT
    assert h.first in h and h.stop - 1 in h and h.stop not in h and h.first - 1 not in h
    assert seeds.purpose_of(h.first) is h and seeds.purpose_of(h.first - 1) is seeds.DEMONSTRATION
    assert seeds.purpose_of(100_000) is None
    assert seeds.EVALUATION.seeds(3) == [10_000, 10_001, 10_002]
    assert seeds.TUNING.seeds(2, offset=5) == [20_005, 20_006]
    with pytest.raises(ValueError, match="leave the tuning seeds"):
        seeds.TUNING.seeds(2, offset=seeds.TUNING.size - 1)
    # every training seed's demonstrations stay inside the demonstration range
    last = seeds.DEMONSTRATION.first + seeds.DEMONSTRATIONS_PER_TRAINING_SEED * (
        seeds.DEMONSTRATION.size // seeds.DEMONSTRATIONS_PER_TRAINING_SEED)
    assert last == seeds.DEMONSTRATION.stop


def test_the_benchmark_defaults_to_the_heldout_seeds():
    from agents.evaluate import parser

    assert parser().parse_args([]).seed0 == seeds.HELDOUT.first

"""The reset-seed ranges of the project, one home for each: which episodes are used for what.

A result is honest only if the episodes it is scored on were never seen while training or
tuning. Every tool takes its default seeds from here, and ``tests/tasks/test_seeds.py`` checks that
no two ranges overlap.

| range | seeds | used for |
|---|---|---|
| ``TRAINING`` | 0-9,999 | the training environments (``train.py --seed s``: copy ``k`` resets with ``s + k``) |
| ``EVALUATION`` | 10,000-19,999 | evaluation during training, sweeps' trial scores, early hand-tuning |
| ``TUNING`` | 20,000-29,999 | scoring candidate settings (laws' gains, training variants) |
| ``VALIDATION`` | 30,000-39,999 | checking the chosen settings on seeds the tuning did not pick them on |
| ``DEMONSTRATION`` | 500,000-999,999 | the teachers' demonstration episodes (1,000 per training seed) |
| ``HELDOUT`` | 1,000,000-9,999,999 | the benchmark: scored only, never trained, tuned or demonstrated on |
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class SeedRange:
    """Seeds ``first .. first + size - 1`` and what they are for."""

    name: str
    first: int
    size: int
    purpose: str

    @property
    def stop(self) -> int:
        """One past the last seed."""
        return self.first + self.size

    def __contains__(self, seed) -> bool:
        return self.first <= int(seed) < self.stop

    def seeds(self, count: int, offset: int = 0) -> list[int]:
        """``count`` consecutive seeds from ``first + offset``; a ``ValueError`` if they leave the range."""
        count, offset = int(count), int(offset)
        if count < 0 or offset < 0 or self.first + offset + count > self.stop:
            raise ValueError(f"{count} seeds from offset {offset} leave the {self.name} seeds "
                             f"{self.first}..{self.stop - 1} (size {self.size})")
        return list(range(self.first + offset, self.first + offset + count))


TRAINING = SeedRange("training", 0, 10_000, "the training environments")
EVALUATION = SeedRange("evaluation", 10_000, 10_000, "evaluation during training and sweeps' trial scores")
TUNING = SeedRange("tuning", 20_000, 10_000, "scoring candidate settings while tuning")
VALIDATION = SeedRange("validation", 30_000, 10_000, "checking tuned settings on other seeds")
DEMONSTRATION = SeedRange("demonstration", 500_000, 500_000, "teachers' demonstration episodes")
HELDOUT = SeedRange("held-out", 1_000_000, 9_000_000, "the benchmark's scored episodes")
RANGES = (TRAINING, EVALUATION, TUNING, VALIDATION, DEMONSTRATION, HELDOUT)
DEMONSTRATIONS_PER_TRAINING_SEED = 1_000  # training seed s demonstrates on DEMONSTRATION.first + 1000 s + k


def purpose_of(seed: int) -> SeedRange | None:
    """The range ``seed`` belongs to (``None``: none of them)."""
    return next((r for r in RANGES if seed in r), None)

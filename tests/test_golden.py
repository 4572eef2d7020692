"""Bit-identical behaviour across refactorings: replay the recorded seeds and actions.

``tests/golden/trajectories.npz`` was recorded by ``tests/golden/record.py`` on the code before
the package layout was reorganised. The same script, run on the current code, must reproduce
every observation, reward, flag and info value exactly (``np.array_equal``, no tolerance).
"""
from __future__ import annotations

import os
import sys

import numpy as np
import pytest

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "golden")
sys.path.insert(0, HERE)
import record  # noqa: E402

REFERENCE = np.load(os.path.join(HERE, "trajectories.npz"))


def _compare(name: str, got: dict):
    recorded = {k.split("/", 1)[1] for k in REFERENCE.files if k.startswith(name + "/")}
    assert recorded, f"{name}: no recording"
    assert set(got) == recorded, (f"{name}: keys recorded but not produced {sorted(recorded - set(got))}, "
                                  f"produced but not recorded {sorted(set(got) - recorded)}")
    for key, value in got.items():
        ref = REFERENCE[f"{name}/{key}"]
        assert ref.shape == value.shape, f"{name}/{key}: shape {value.shape} vs recorded {ref.shape}"
        if not np.array_equal(ref, value):
            diff = np.flatnonzero(np.asarray(ref != value).reshape(len(ref), -1).any(axis=1)) if ref.ndim else [0]
            pytest.fail(f"{name}/{key} differs from the recording first at row {diff[0]}")


@pytest.mark.parametrize("case", record.ENV_CASES, ids=[c[0] for c in record.ENV_CASES])
def test_environment_replays_bit_identically(case):
    name, kwargs, seed, source, steps = case
    _compare(name, record.run_env_case(kwargs, seed, source, steps))


@pytest.mark.parametrize("case", record.SIM_CASES, ids=[c[0] for c in record.SIM_CASES])
def test_simulator_replays_bit_identically(case):
    name, model, preset_name = case
    _compare(name, record.run_simulator_case(model, preset_name))

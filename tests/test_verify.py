"""The verification table (``python tools/verify.py``, docs/physics/verification.md): every check holds.

Each row compares the model with an independent fact (an analytic period or mode, a conservation law, a
stiff-tether limit, the sensitivity of the retrieval to its start); a change that breaks one fails here, not
only in the generated table.
"""
from __future__ import annotations

import os
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tools"))

import verify  # noqa: E402


@pytest.mark.slow
def test_every_verification_check_holds():
    failed = [r for r in verify.rows() if not r["ok"]]
    assert not failed, "\n".join(f"{r['check']}: {r['measured']:.5g} (expected {r['expected']:.5g}, "
                                 f"tolerance {r['tolerance']})" for r in failed)

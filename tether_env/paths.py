"""Where the project's shipped data lives: apart from the source, under ``data/`` of the checkout.

* ``data/agents/NAME/`` -- trained agents (model, observation statistics, ``config.yaml``,
  evaluations and learning curve);
* ``data/demonstrations/`` -- recorded teacher demonstrations that training runs fit;
* ``data/bounds/bounds_<task>.json`` -- the optimal-control bounds of the benchmark's held-out seeds.

The data ship with a source checkout, not with an installed wheel.
"""
from __future__ import annotations

import os

PROJECT_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA_DIR = os.path.join(PROJECT_DIR, "data")
AGENTS_DIR = os.path.join(DATA_DIR, "agents")
DEMONSTRATIONS_DIR = os.path.join(DATA_DIR, "demonstrations")
BOUNDS_DIR = os.path.join(DATA_DIR, "bounds")


def project_relative(path: str) -> str:
    """``path`` relative to the project directory when it lies inside it (for records), else as given."""
    full = os.path.abspath(path)
    return os.path.relpath(full, PROJECT_DIR) if full.startswith(PROJECT_DIR + os.sep) else path

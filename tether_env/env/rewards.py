"""The reward of ``TetherLibration-v0``: named cost terms, each with its weight.

``reward = -sum_k w_k c_k`` over the terms below, each evaluated at the end of the step (by
:func:`tether_env.core.envstep.cost_terms`) in the spirit of Eqs. 43-46 (``J = 1/2 int x^2
d(w t)``), so that the episode sums approximate the paper's J-integrals. Each term is reported in
``info`` as ``cost_<name>``; its weight is the environment kwarg ``<name>_cost_weight``.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..core.envstep import COST_NAMES


@dataclass(frozen=True)
class RewardTerm:
    """One cost term of the reward."""

    name: str
    default_weight: float
    cost: str  # the formula, for the documentation

    @property
    def info_key(self) -> str:
        return f"cost_{self.name}"

    @property
    def weight_kwarg(self) -> str:
        return f"{self.name}_cost_weight"


REWARD_TERMS = (
    RewardTerm("theta", 1.0, "``1/2 theta^2 w dt``"),
    RewardTerm("phi", 1.0, "``1/2 phi^2 w dt``"),
    # 0.005 so that the paper's controller scores better than doing nothing (the environment's
    # documentation, "Rewards", gives the measurement)
    RewardTerm("current", 0.005, "``1/2 (I / current_limit)^2 w dt``"),
    RewardTerm("length", 1.0, "``1/2 ((l - l_target) / L_f)^2 w dt``"),
    RewardTerm("deflection", 0.1, "``1/2 ((d_in^2 + d_out^2) / (1 km)^2) w dt``"),
    # the along-track impulse of the Lorentz force over the step, in units of the full current on the
    # vertical tether: negative (a reward) when it drags the orbit down
    RewardTerm("thrust", 0.0, "``w int F_y dt / (current_limit L_f mu_m/R^3)``"),
)
if tuple(t.name for t in REWARD_TERMS) != COST_NAMES:  # the kernel writes the terms in this order
    raise ImportError("REWARD_TERMS must follow tether_env.core.envstep.COST_NAMES")
DEFAULT_WEIGHTS = {t.weight_kwarg: t.default_weight for t in REWARD_TERMS}
COST_INFO_KEYS = tuple(t.info_key for t in REWARD_TERMS)


def reward(weights, terms) -> float:
    """``-(w_0 c_0 + w_1 c_1 + ...)``, summed in the order of :data:`REWARD_TERMS` (Python floats;
    ``terms`` an array or a list, which is used as it is)."""
    c = terms.tolist() if hasattr(terms, "tolist") else terms
    total = weights[0] * c[0]
    for k in range(1, len(c)):
        total = total + weights[k] * c[k]
    return -total


def reward_table() -> str:
    """The Markdown table of the terms (for the environment's documentation)."""
    rows = ["| term (``info`` key) | cost | default weight (kwarg) |", "|---|---|---|"]
    for t in REWARD_TERMS:
        rows.append(f"| ``{t.info_key}`` | {t.cost} | {t.default_weight:g} (``{t.weight_kwarg}``) |")
    return "\n".join(rows)

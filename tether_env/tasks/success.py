"""The success rule of a task: what an episode must achieve, defined once.

:class:`SuccessCriterion` holds the limits; its predicates are the rule itself, and every
form the project needs is derived from them:

* :meth:`SuccessCriterion.angle_broken` and :meth:`SuccessCriterion.deflection_broken` -- a path
  limit is broken at a sample (:meth:`SuccessCriterion.limit_broken`: either);
* :meth:`SuccessCriterion.final_broken` -- the final-angle limit is broken at the end;
* :meth:`SuccessCriterion.arrived` -- the length is within the tolerance of the target.

Derived from them: the per-episode check :meth:`SuccessCriterion.evaluate`; the first arrival
that counts (:meth:`SuccessCriterion.arrival_mask`, for the time to the target of
:func:`tether_env.tasks.metrics.episode_metrics`); the per-step training cost of
``agents.envs.vec_success_cost``; and the optimal-control constraints of
``baselines.optimal``, which take :meth:`SuccessCriterion.path_limits`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..sim.params import param, validate_fields

EARLY_END = "the episode ended early"  # why an episode that terminated early is no success


@dataclass(frozen=True)
class SuccessCriterion:
    """What an episode of a task must achieve; every condition given must hold.

    An episode that ends early (termination: divergence, tumbling, persistent slack, deflection
    beyond ``max_deflection``) never succeeds.
    """

    length_tolerance_m: float | None = param(None, "the deployed length within this of the target", 0.0, None,
                                             optional=True, unit="m")
    reach_by_rad: float | None = param(None, "...by this time (``w t``); ``None``: at the end of the episode", 0.0,
                                       None, optional=True, unit="rad")
    max_angle_deg: float | None = param(None, "``|theta|`` and ``|phi|`` at most this throughout", 0.0, 90.0,
                                        optional=True, unit="deg")
    final_angle_deg: float | None = param(None, "``|theta|`` and ``|phi|`` at most this at the end", 0.0, 90.0,
                                          optional=True, unit="deg")
    max_deflection_m: float | None = param(None, "the midpoint's distance from the chord at most this throughout",
                                           0.0, None, optional=True, unit="m")

    def __post_init__(self):
        validate_fields(self)

    # -- the rule ---------------------------------------------------------------------------
    def angle_broken(self, theta, phi) -> np.ndarray:
        """Whether ``max(|theta|, |phi|)`` [rad] is beyond ``max_angle_deg`` at each sample (scalars or
        arrays of one shape; a boolean array of that shape)."""
        theta = np.asarray(theta, dtype=float)
        if self.max_angle_deg is None:
            return np.zeros(theta.shape, dtype=bool)
        return np.degrees(np.maximum(np.abs(theta), np.abs(np.asarray(phi, dtype=float)))) > self.max_angle_deg

    def deflection_broken(self, deflection) -> np.ndarray:
        """Whether the norm of the midpoint's distance from the chord ``deflection`` (shape ``s + (2,)``, m)
        is beyond ``max_deflection_m`` (a boolean array of shape ``s``)."""
        d = np.asarray(deflection, dtype=float)
        if self.max_deflection_m is None:
            return np.zeros(d.shape[:-1], dtype=bool)
        return np.hypot(d[..., 0], d[..., 1]) > self.max_deflection_m

    def limit_broken(self, theta, phi, deflection) -> np.ndarray:
        """Whether a path limit (:meth:`angle_broken` or :meth:`deflection_broken`) is broken at each sample."""
        theta = np.asarray(theta, dtype=float)
        d = np.asarray(deflection, dtype=float).reshape(theta.shape + (2,))
        return self.angle_broken(theta, phi) | self.deflection_broken(d)

    def final_broken(self, theta, phi) -> bool:
        """Whether the final angles ``theta, phi`` [rad] break ``final_angle_deg``."""
        if self.final_angle_deg is None:
            return False
        return bool(np.degrees(max(abs(float(theta)), abs(float(phi)))) > self.final_angle_deg)

    def arrived(self, length, target_length: float) -> np.ndarray:
        """Whether the deployed length [m] is within ``length_tolerance_m`` of the target (exactly at it,
        without a tolerance)."""
        tol = 0.0 if self.length_tolerance_m is None else self.length_tolerance_m
        return np.abs(np.asarray(length, dtype=float) - target_length) <= tol

    # -- derived forms ----------------------------------------------------------------------
    def arrival_mask(self, history: dict, target_length: float) -> np.ndarray:
        """Per sample: arrived, with no path limit broken up to then (tumbling short is not retrieving)."""
        broken = self.limit_broken(history["theta"], history["phi"], history["deflection"])
        return self.arrived(history["length"], target_length) & ~np.logical_or.accumulate(broken)

    def path_limits(self) -> dict:
        """The limits as numbers for constraint-based solvers [rad, m]: ``max_angle_rad``,
        ``final_angle_rad``, ``length_tolerance_m``, ``reach_by_rad``, ``max_deflection_m`` (``None``
        where the criterion has none)."""
        rad = (lambda d: None if d is None else math.radians(d))
        return {"max_angle_rad": rad(self.max_angle_deg), "final_angle_rad": rad(self.final_angle_deg),
                "length_tolerance_m": self.length_tolerance_m, "reach_by_rad": self.reach_by_rad,
                "max_deflection_m": self.max_deflection_m}

    def describe(self, target_length: float) -> str:
        """The criterion in words, for tables (``target_length`` [m])."""
        parts = []
        if self.length_tolerance_m is not None:
            when = f"by w t = {self.reach_by_rad:g} rad" if self.reach_by_rad is not None else "at the end"
            parts.append(f"length within {self.length_tolerance_m:g} m of {target_length / 1000:g} km {when}")
        if self.max_angle_deg is not None:
            parts.append(f"|theta|, |phi| <= {self.max_angle_deg:g} deg throughout")
        if self.final_angle_deg is not None:
            parts.append(f"<= {self.final_angle_deg:g} deg at the end")
        if self.max_deflection_m is not None:
            parts.append(f"midpoint deflection <= {self.max_deflection_m:g} m")
        return "; ".join(parts) + "; no early termination"

    def evaluate(self, history: dict, target_length: float, omega: float, terminated: bool) -> tuple[bool, str]:
        """``(success, why not)`` of one episode; ``history`` holds per-step arrays of the environment's
        info values ``time_s``, ``theta``, ``phi``, ``length`` [SI] and ``deflection`` (``(n, 2)`` m)."""
        if terminated:
            return False, EARLY_END
        tau = np.asarray(history["time_s"], dtype=float) * omega
        th = np.asarray(history["theta"], dtype=float)
        ph = np.asarray(history["phi"], dtype=float)
        if self.angle_broken(th, ph).any():
            return False, f"a libration angle beyond {self.max_angle_deg:g} deg"
        if self.final_broken(th[-1], ph[-1]):
            return False, f"a final libration angle beyond {self.final_angle_deg:g} deg"
        if self.max_deflection_m is not None and self.deflection_broken(
                np.asarray(history["deflection"], dtype=float).reshape(len(tau), 2)).any():
            return False, f"a midpoint deflection beyond {self.max_deflection_m:g} m"
        if self.length_tolerance_m is not None:
            close = self.arrived(history["length"], target_length)
            if self.reach_by_rad is None:
                if not close[-1]:
                    return False, f"the final length is more than {self.length_tolerance_m:g} m from the target"
            elif not np.any(close & (tau <= self.reach_by_rad + 1e-12)):
                return False, (f"the length did not come within {self.length_tolerance_m:g} m of the target by "
                               f"w t = {self.reach_by_rad:g} rad")
        return True, ""

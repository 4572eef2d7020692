"""Optimal-control bounds on the rigid-rod model: what full knowledge of the state and the field allows.

A learned agent or a feedback law is judged against the best *open-loop* control history that
the rigid model (Section II.A, Eqs. 1-14, Eq. 13 with the sign corrected as in the physics notes)
admits from the same initial state, under the same actuator limits: if an agent's cost is far
above this value, the agent is poor; if it is close, nothing can do much better.

Method: direct multiple shooting (CasADi, IPOPT).

* Time is the nondimensional ``tau = w t`` of Eqs. 1-3 [rad]. The horizon is cut into segments
  of ``segment_s`` seconds (the last one shorter when the horizon is not a multiple); on each the
  controls are constant (current ``I`` [A]; the deployer tension ``T`` [N] when the reel is not
  locked), and the state is carried by ``substeps`` classical RK4 steps of the right-hand side
  of Eqs. 1-3, written here again in CasADi symbols from the paper (the numba kernels of
  :mod:`tether_env.sim.rigid` are not called): the mass parameters of Eqs. 4-5, the generalized
  forces of Eq. 12 and of Eq. 13 with the corrected sign
  ``Q_phi = +(I l^2/2)(B_y cos theta - B_x sin theta)``, uniform current ``I* = I`` (Eq. 14).
* Field at the mother satellite: the non-tilted dipole of Eqs. 21-23 (``f = u0 + tau``) or the
  tilted dipole with Earth rotation of the physics notes, section 3, as ``TetherParams.dipole``
  says.
* Decision variables: the state at every segment boundary and the controls of every segment;
  the state continuity across boundaries is an equality constraint. The libration costs
  ``J_theta = 1/2 int theta^2 d tau`` and ``J_phi = 1/2 int phi^2 d tau`` (Eqs. 43-44) are
  integrated by the same RK4 steps as quadratures; ``J_I = 1/2 int I^2 d tau`` (Eq. 46) is exact
  for piecewise-constant currents: ``1/2 sum_k I_k^2 h_k``.

What the number means. IPOPT returns a *local* optimum of a nonconvex problem, and the controls are
restricted to be piecewise constant, so the value is an achievable cost (the controls are replayed
through :class:`tether_env.sim.rigid.RigidSimulator` and give it back), an upper estimate of the true
optimum. That it is close to the optimum is checked, not assumed: the solve is restarted from
several initial guesses (zero current, the reference law's history, the history plus noise) and
the segments are refined (60 s -> 30 s); the results state how much the value moves
(:func:`stationkeeping_study`). It is warm-started from the reference law's own control history
averaged over each segment, and never returned worse than that starting point, so the bound is
never above the reference law's piecewise-constant version.

Tasks:

* :func:`stationkeeping_bound` -- Case 2 (reel locked, current only, ``|I| <= current_limit``):
  minimise ``J_theta + J_phi`` over the episode subject to ``J_I <= `` a budget, by default the
  ``J_I`` the reference law (:class:`baselines.policy.ReferenceController` on
  :class:`tether_env.sim.rigid.RigidSimulator`, control every 1 s, as ``baselines/paper/reproduce.py`` runs
  it) spends from the same initial state.
* :func:`retrieval_bound` -- Case 3 retrieval (tension and current): the least time to reach
  the target length (0.4 km), or the least length after a fixed horizon, with
  ``|theta|, |phi| <= angle_limit`` at the segment boundaries, ``T`` in ``[0, T_max]``,
  ``|I| <= I_max`` and the deployer's reel-speed limit.

Both are built on :class:`ShootingProblem`, which takes any objective and constraints on the node
states, the controls (optionally held over several nodes) and (optionally free) horizon.

The benchmark's bounds (:func:`task_bound`, one per task and held-out seed; ``agents.evaluate
--task`` reads them from ``data/bounds/bounds_<task>.json``):

* The episode is the one ``tether_env.env.make_env(task).reset(seed)`` starts: its initial
  state (read from the reset's info) and its system (``env.unwrapped.sim.tether``, drawn by the
  reset for ``robust_stationkeeping``), the policies' control ranges (the total current
  ``mission + [-I_max, I_max]`` within ``+-I_max``; the tension channel's ``[0, 34.9 N]``) and
  its horizon (the env's steps). Full knowledge: no sensor noise, no actuator lag.
* Nodes at the environment's samples (every ``control_dt``) and controls held one control step
  (60 s for the current-only tasks, 10 s for the deployment: the bound optimises over exactly the
  controls the agents have, and the reference's own commands are a point of it), so ``J_theta``,
  ``J_phi`` and ``J_I`` are the environment's own trapezoids on its samples. The minimum-time
  retrieval has equal free-length segments of about 60 s (:func:`retrieval_bound`).
* Objectives and constraints follow the task (:func:`task_bound`): least ``J_theta + J_phi``
  within the reference's ``J_I`` on that seed (stationkeeping, robust_stationkeeping,
  deployment), most drag impulse ``-int F_y dt`` (electrodynamic), least time to 0.44 km
  (retrieval); the success conditions the reference met on the seed hold at the nodes.
* Checks per seed: the solution replayed in the task's environment on the rigid model gives the
  optimiser's costs back (``replay_error``; the reel tasks' length, unstable open loop as
  ``exp(sqrt(3) w t)``, is tracked by a small feedback, :func:`controls_policy`); never worse than
  its warm start when that is feasible; on a few seeds other warm starts and a finer hold
  (:func:`trust_checks`). The controls replayed on the flexible model are reported as information.

The modules (each one concern; this package re-exports their public names):

* :mod:`.model` -- Eqs. 1-3 and the field as CasADi expressions, one RK4 segment;
* :mod:`.shooting` -- :class:`ShootingProblem`;
* :mod:`.replay` -- :func:`reference_run`, :func:`replay_rigid`, :class:`BoundResult` (and the
  replay tolerances ``REPLAY_RTOL``, ``RETRIEVAL_LENGTH_RTOL``);
* :mod:`.problems` -- :func:`stationkeeping_bound`, :func:`retrieval_bound`;
* :mod:`.cases` -- :class:`SeedCase`, :func:`seed_case`, :func:`run_env_episode`,
  :func:`reference_episode`, :func:`controls_policy`, :func:`replay_in_env`;
* :mod:`.constraints` -- the task's success rule (``SuccessCriterion``) as constraints
  (:func:`imposed_conditions`, :func:`impose_success_conditions`, :func:`constraint_violation`);
* :mod:`.task_bounds` -- :func:`task_bound` and its fixed-horizon and retrieval forms;
* :mod:`.batch` -- :func:`compute_task_bounds`, :func:`trust_checks`;
* :mod:`.storage` -- the JSON files in ``data/bounds`` (:func:`load_bounds`, :func:`write_bounds`);
* :mod:`.studies` -- :func:`stationkeeping_study`, :func:`retrieval_study`;
* :mod:`.cli` -- ``python -m baselines.optimal`` (:func:`main`).

CasADi is optional (the ``optimal`` extra): it is imported when a problem is built
(:func:`baselines.optimal.model.import_casadi`), so the records and the files can be read without it.

Commands (the measurements of the four Case 2 initial states, with the checks; the benchmark's
bounds of one task, ``--backend ray`` to fan out on a cluster)::

    nice -n 19 python -m baselines.optimal [--retrieval] [--quick] [--out FILE.json]
    nice -n 19 python -m baselines.optimal --task NAME --seeds 50 --checks 3 --out data/bounds/bounds_NAME.json
"""
from __future__ import annotations

import warnings

from .batch import CONTROLS_KEPT_MAX, CONTROLS_KEPT_SEEDS, bound_job, check_job, compute_task_bounds, trust_checks
from .cases import (
    HISTORY_KEYS, MIN_TENSION_N, TRACKING_BANDWIDTH, TRACKING_DAMPING, SeedCase, controls_policy,
    length_tracking_correction, reference_episode, replay_in_env, run_env_episode, seed_case,
)
from .cli import bounds_main, main
from .constraints import (
    ANGLE_MARGIN, FEASIBILITY_TOL, LENGTH_MARGIN, SUCCESS_CONDITIONS, applicable_conditions, broken_conditions,
    constraint_terms, constraint_violation, impose_success_conditions, imposed_conditions, success_excess,
)
from .model import (
    DEFAULT_SUBSTEP_RAD, N_STATE, field_expr, import_casadi, initial_state_array, rigid_rhs_expr, segment_function,
    segment_times,
)
from .problems import (
    RETRIEVAL_OBJECTIVES, WARM_STARTS, initial_guess, reference_nodes, retrieval_bound, stationkeeping_bound,
)
from .replay import REPLAY_RTOL, RETRIEVAL_LENGTH_RTOL, BoundResult, reference_run, replay_rigid, segment_average
from .shooting import ShootingProblem
from .storage import (
    BOUND_NAME, DATA_DIR, bound_data_path, bounds_summary, bounds_summary_markdown, compact_json, jsonable,
    load_bounds, write_bounds,
)
from .studies import case2_initial_states, retrieval_study, stationkeeping_study, study_markdown
from .task_bounds import (
    BENCHMARK_SEGMENT_S, BOUND_METRICS, DEFECT_TOL, NLP_RESOLUTION, default_segment_s, resolved_substeps, task_bound,
)

__all__ = [
    "ANGLE_MARGIN", "BENCHMARK_SEGMENT_S", "BOUND_METRICS", "BOUND_NAME", "BoundResult", "CONTROLS_KEPT_MAX",
    "CONTROLS_KEPT_SEEDS", "DATA_DIR", "DEFAULT_SUBSTEP_RAD", "DEFECT_TOL", "FEASIBILITY_TOL", "HISTORY_KEYS",
    "LENGTH_MARGIN", "MIN_TENSION_N", "NLP_RESOLUTION", "N_STATE", "REPLAY_RTOL", "RETRIEVAL_LENGTH_RTOL",
    "RETRIEVAL_OBJECTIVES", "SUCCESS_CONDITIONS", "SeedCase", "ShootingProblem", "TRACKING_BANDWIDTH",
    "TRACKING_DAMPING", "WARM_STARTS", "applicable_conditions", "bound_data_path", "bound_job", "bounds_main",
    "bounds_summary", "bounds_summary_markdown", "broken_conditions", "case2_initial_states", "check_job",
    "compact_json", "compute_task_bounds", "constraint_terms", "constraint_violation", "controls_policy",
    "default_segment_s", "field_expr", "import_casadi", "impose_success_conditions", "imposed_conditions",
    "initial_guess", "initial_state_array", "jsonable", "length_tracking_correction", "load_bounds", "main",
    "reference_episode", "reference_nodes", "reference_run", "replay_in_env", "replay_rigid", "resolved_substeps",
    "retrieval_bound", "retrieval_study", "rigid_rhs_expr", "run_env_episode", "seed_case", "segment_average",
    "segment_function", "segment_times", "stationkeeping_bound", "stationkeeping_study", "study_markdown",
    "success_excess", "task_bound", "trust_checks", "write_bounds",
]

# the old module's private helpers that other modules now use, by their public names
_RENAMED = {"_bound_job": "bound_job", "_check_job": "check_job", "_casadi": "import_casadi",
            "_guess": "initial_guess", "_constraint_violation": "constraint_violation", "_jsonable": "jsonable"}


def __getattr__(name):
    if name in _RENAMED:
        new = _RENAMED[name]
        warnings.warn(f"baselines.optimal.{name} is deprecated and will be removed in 0.3: use "
                      f"baselines.optimal.{new}", DeprecationWarning, stacklevel=2)
        return globals()[new]
    raise AttributeError(f"module 'baselines.optimal' has no attribute {name!r}")

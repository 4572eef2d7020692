"""The paper's reproduction with the reference controllers: ``python -m baselines.paper``.

* :mod:`.reproduce` -- the runs (Case 1, the waves, the constant current, Case 2, the deployment,
  the retrieval) and the command (:func:`~baselines.paper.reproduce.main`);
* :mod:`.report` -- the figures and ``claims.md`` from the runs' results;
* :mod:`.findings` -- the findings written next to the measured claims;
* :mod:`.derive_mission_function` -- the symbolic check of the mission-function law
  (``python -m baselines.paper.derive_mission_function``, needs sympy).
"""

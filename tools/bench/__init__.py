"""The speed benchmark's sections, one concern a module (``python tools/benchmark.py`` runs them).

* :mod:`.common` -- timing (best of a few rounds), the benchmark's cases, the machine.
* :mod:`.simulator` -- the simulators: warm-up, one orbit, the RK4 yardstick, scaling with the
  element count, the plain-NumPy reference, the rigid model, a fresh process.
* :mod:`.env` -- environment steps per second and the share of time outside compiled code.
* :mod:`.vector` -- the batched environment against the single one and ``SubprocVecEnv``.
* :mod:`.contention` -- the same with CPU-bound neighbour processes on the machine.
* :mod:`.training` -- PPO training throughput of ``train.py``.
* :mod:`.report` -- the text report of a results dict.

Each section is ``section(results, quick) -> None`` and adds its key to ``results``.
"""

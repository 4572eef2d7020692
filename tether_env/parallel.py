"""Independent runs on every core, or on a Ray cluster: one function for every command that fans out.

``run_cases(fn, items, backend="local")`` returns ``[fn(item) for item in items]``, computed in
worker processes: ``"local"`` uses a ``ProcessPoolExecutor`` on this machine, ``"ray"`` runs
each item as a Ray task (``pip install -e ".[ray]"``), on a local Ray instance started for the
call or on an existing cluster (``address="ray://host:10001"`` or ``"auto"``). The results, and
so every figure computed from them, do not depend on the backend: each item is a complete,
seeded run, and the results come back in the order of ``items``.

Before any worker starts, ``prepare`` runs in this process (for environments: the numba cache is built by
:func:`tether_env.env.prebuild_cache`), so
workers started together only read it instead of compiling the same kernels at once (numba issue
7952 reported colliding temporary names of concurrent cache writers; numba 0.56 and later name
them with uuid4, and ``tests/test_ray.py`` starts 8 cold writers with the same process id
together to show that they do not fail).
"""
from __future__ import annotations

import multiprocessing
import os
import socket
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import Any

from tqdm.auto import tqdm

BACKENDS = ("local", "ray")


PARENT_POLL_S = 2.0  # how often a local worker checks that the command that started it is alive


def _watch_parent(parent_pid: int) -> None:
    """Worker initializer: end this worker soon after the process that started the pool dies.

    A ``forkserver`` worker is the forkserver's child, not the command's; when the command is
    killed (``kill PID``, a job scheduler's timeout) the worker would otherwise run its current
    job, possibly a minutes-long solve, to the end. A daemon thread polls the command's pid."""
    def watch():
        while True:
            time.sleep(PARENT_POLL_S)
            try:
                os.kill(parent_pid, 0)
            except ProcessLookupError:
                os._exit(1)
            except PermissionError:  # alive, owned by someone else
                pass

    threading.Thread(target=watch, name="parent-watchdog", daemon=True).start()


def check_backend(backend: str, address: str | None = None) -> None:
    """``ValueError`` for an unknown backend, or an address given to the local backend."""
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {', '.join(repr(b) for b in BACKENDS)}, got {backend!r}")
    if address is not None and backend != "ray":
        raise ValueError(f"address is only for backend='ray' (got backend={backend!r}, address={address!r})")


def _check_reachable(address: str) -> None:
    """Fail fast (5 s) when ``host:port`` or ``ray://host:port`` does not accept connections."""
    target = address.split("://", 1)[-1]
    if address == "auto" or ":" not in target:
        return
    host, port = target.rsplit(":", 1)
    try:
        port = int(port)
    except ValueError:
        raise ValueError(f"address must be 'auto', 'host:port' or 'ray://host:port', got {address!r}") from None
    try:
        socket.create_connection((host, port), timeout=5.0).close()
    except OSError as e:
        raise ConnectionError(f"cannot reach the Ray cluster at address {address!r}: {e}") from None


def connect_ray(address: str | None, what: str = "backend='ray'", **init_kwargs):
    """``ray``, initialized: the caller's running instance, the cluster at ``address`` (checked to
    answer within 5 s first) or a new local instance on every core (its workers at the caller's
    priority, not Ray's default nice 15; ``RAY_worker_niceness`` in the environment wins). ``what``
    names the feature in the ``ImportError``; ``init_kwargs`` go to ``ray.init``. An unreachable
    cluster or a failed start raises ``ConnectionError`` naming the address."""
    try:
        import ray  # optional: the 'ray' extra
    except ImportError as e:
        raise ImportError(f"{what} needs Ray: pip install -e \".[ray]\"") from e
    if ray.is_initialized():
        return ray  # the caller's running instance (its address wins over ``address``)
    if address is not None:
        _check_reachable(address)
    kwargs: dict[str, Any] = {"ignore_reinit_error": True, "log_to_driver": False, "include_dashboard": False,
                              **init_kwargs}
    if address is None:
        kwargs["num_cpus"] = os.cpu_count() or 1
        # Ray starts its workers at nice 15: beside any other job on the machine (a training run, a
        # test suite) the work asked for here would then get only the CPU left over
        os.environ.setdefault("RAY_worker_niceness", "0")
    else:
        kwargs["address"] = address
    try:
        ray.init(**kwargs)
    except Exception as e:  # noqa: BLE001 - Ray raises several types for an unreachable cluster
        where = "a local Ray instance" if address is None else f"the Ray cluster at address {address!r}"
        raise ConnectionError(f"cannot start or reach {where}: {type(e).__name__}: {e}") from e
    return ray


def run_cases(fn: Callable[[Any], Any], items: Sequence[Any], backend: str = "local", workers: int | None = None,
              address: str | None = None, progress: bool = True, desc: str = "runs",
              prepare: Callable[[], Any] | None = None) -> list:
    """``[fn(item) for item in items]`` in worker processes (see the module docstring).

    Args:
        fn: a module-level (picklable) function of one item.
        items: picklable items; each should be a complete, seeded run.
        backend: ``"local"`` (processes on this machine) or ``"ray"``.
        workers: local processes (default: every core); for Ray, the cluster's CPUs decide.
        address: Ray cluster address (``None``: start a local instance; ``"auto"``: the running one).
        progress: show a progress bar.
        desc: its label.
        prepare: called once in this process before any worker starts (the environments' runs pass
            :func:`tether_env.env.prebuild_cache`, so that the workers load the compiled kernels
            instead of compiling them all at once).
    """
    check_backend(backend, address)
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise ValueError(f"workers must be an integer >= 1 or None, got {workers!r}")
    items = list(items)
    results: list = [None] * len(items)
    if not items:
        return results
    ray = connect_ray(address) if backend == "ray" else None  # an unreachable cluster fails before any work
    if prepare is not None:
        prepare()
    bar = tqdm(total=len(items), desc=desc, disable=not progress)
    try:
        if backend == "local":
            # forkserver: this process has numba (and maybe torch) threads running, which fork does not copy
            context = multiprocessing.get_context("forkserver")
            with ProcessPoolExecutor(max_workers=workers or os.cpu_count() or 1, mp_context=context,
                                     initializer=_watch_parent, initargs=(os.getpid(),)) as pool:
                futures = {pool.submit(fn, item): k for k, item in enumerate(items)}
                for f in as_completed(futures):
                    results[futures[f]] = f.result()
                    bar.update(1)
        else:
            remote = ray.remote(num_cpus=1)(fn)
            refs = {remote.remote(item): k for k, item in enumerate(items)}
            pending = list(refs)
            while pending:
                done, pending = ray.wait(pending, num_returns=1)
                for ref in done:
                    results[refs[ref]] = ray.get(ref)
                    bar.update(1)
    finally:
        bar.close()
    return results

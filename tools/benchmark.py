"""Speed benchmark of the simulators and the environment: ``python tools/benchmark.py [--quick] [--json FILE]``.

Everything is measured in the same run, with ``time.perf_counter``, best of 3 repeats, after a
warm-up call (the warm-up, which loads the numba cache or compiles, is reported separately).

Sections (each a function ``section(results, quick) -> None`` that adds a key to ``results``;
:data:`SECTIONS` is the ordered registry, extend it with :func:`register_section`, e.g. for a
later "environment steps per second" section):

* ``machine``: processor, cores, Python / numpy / numba versions.
* ``warmup``: wall time of the first simulator construction + ``advance`` in this process.
* ``flexible45``: the Table 1 flexible model (45 elements) at its default step: simulated
  seconds per wall second, wall time for one orbit (5336 s), microseconds per step and per
  force evaluation (``core.continuum.compute_accelerations``; the scheme does one per step).
* ``scaling``: per-step and per-force-evaluation cost for N = 15, 45, 90, 180, and per element.
* ``naive``: speed ratio against the plain-NumPy reference ``tether_env/sim/numpy_reference.py`` (same scheme, step).
* ``rigid``: wall time for 20 rad of orbit of the rigid model.
* ``fresh_process``: import + build + ``advance(1 s)`` in a new Python process (second of two
  runs, so the numba cache is warm).
* ``env``: environment steps per second (default kwargs, random actions), directly, through
  ``gym.make``, and the share of wall time outside the compiled step call.
* ``vector``: the batched environment against the single one and ``SubprocVecEnv``.
* ``training``: PPO training throughput of ``train.py`` (``SubprocVecEnv`` and the batched env).

The script lives outside the installed package: it needs the source checkout (``tether_env/sim/numpy_reference.py``).
"""
from __future__ import annotations

import argparse
import json
import math
import os
import platform
import subprocess
import sys
import time

import numpy as np
from numba import njit

from tether_env.core.continuum import compute_accelerations
from tether_env.sim.flexible import FlexibleSimulator
from tether_env.sim.params import InitialConditions, NumericsParams, TetherParams

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

ORBIT_S = 5336.0  # one orbit of Table 1 [s] (2 pi / w = 5336.0 s)
REPEATS = 3
ORBIT_TARGET_S = 0.1  # target wall time for one orbit of the 45-element model [s], default integrator
ORBIT_STRETCH_S = 0.05


def best_of(fn, repeats=REPEATS, setup=None):
    """Smallest wall time [s] of ``fn()`` over ``repeats`` runs (``setup()`` untimed before each)."""
    best = math.inf
    for _ in range(repeats):
        if setup is not None:
            setup()
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


@njit(cache=True)
def _force_loop(state, work, kp, current, bx, by, bz, reel_rate, n_calls):
    """``n_calls`` force evaluations (the cost of the right-hand side inside the integrator)."""
    total = 0.0
    for _ in range(n_calls):
        total += compute_accelerations(state, work, kp, current, bx, by, bz, reel_rate)
    return total


def _case_initial():
    return InitialConditions.from_degrees(theta_deg=5.0, phi_deg=10.0)


def _flexible(n_elements, integrator="implicit"):
    return FlexibleSimulator(TetherParams(), NumericsParams(n_elements=n_elements, integrator=integrator),
                             _case_initial())


def measure_flexible(n_elements, n_steps, quick=False, integrator="implicit"):
    """Per-step cost of the flexible model with ``n_elements`` elements (and, explicit, per force evaluation)."""
    sim = _flexible(n_elements, integrator)
    dt = sim.dt
    sim.advance(10 * dt, current=0.5)  # warm (already compiled by the warm-up section)

    def run():
        sim.advance(n_steps * dt, current=0.5)

    def reset():
        sim.reset()

    t_steps = best_of(run, setup=reset)
    us_step = 1e6 * t_steps / n_steps
    row = {"n_elements": n_elements, "integrator": integrator, "dt_s": dt, "steps_timed": n_steps,
           "us_per_step": us_step, "ns_per_step_per_element": 1e3 * us_step / n_elements,
           "sim_s_per_wall_s": dt / (us_step * 1e-6)}
    if integrator != "explicit":
        sim.reset()
        sim.advance(n_steps * dt, current=0.5)
        stats = sim.work.solver
        row["newton_iterations_per_step"] = float(stats[0] / max(stats[1], 1.0))
        return row
    # force evaluations alone, in a numba loop
    sim.reset()
    bx, by, bz = 1e-5, 2e-5, 3e-5
    n_calls = n_steps
    args = (sim.state, sim.work, sim.kernel_params, 0.5, bx, by, bz, 0.0)
    _force_loop(*args, 10)
    t_rhs = best_of(lambda: _force_loop(*args, n_calls))
    us_rhs = 1e6 * t_rhs / n_calls
    row.update({"us_per_rhs": us_rhs, "ns_per_rhs_per_element": 1e3 * us_rhs / n_elements})
    return row


# ---------------------------------------------------------------------------------------------
# sections
# ---------------------------------------------------------------------------------------------
_SPIN = ("import time\nfrom numba import njit\n@njit\ndef work(n):\n    s = 0.0\n"
         "    for i in range(n):\n        s += (i % 7) * 1e-9\n    return s\nwork(10)\nt = time.perf_counter()\n"
         "work(200_000_000)\nprint(time.perf_counter() - t)")


def parallel_capacity() -> float:
    """Cores' worth of CPU two concurrent CPU-bound processes get here (2.0: two free cores).

    A shared or oversubscribed machine gives less; the batched environment's parallel speed-up
    can never exceed it.
    """
    def run(k):
        procs = [subprocess.Popen([sys.executable, "-c", _SPIN], stdout=subprocess.PIPE, text=True) for _ in range(k)]
        return [float(p.communicate()[0].strip().splitlines()[-1]) for p in procs]

    alone = run(1)[0]
    together = run(2)
    return 2.0 * alone / max(together)


def section_machine(results, quick):
    import numba

    results["machine"] = {
        "processor": platform.processor() or platform.machine(),
        "machine": platform.machine(),
        "cores": os.cpu_count(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "numba": numba.__version__,
        "platform": platform.platform(),
        "parallel_capacity_cores": parallel_capacity(),
    }


def section_warmup(results, quick):
    t0 = time.perf_counter()
    for integrator in ("implicit", "explicit"):
        sim = _flexible(45, integrator)
        sim.advance(1.0, current=0.5)
        sim.measure()
    t_flex = time.perf_counter() - t0
    t0 = time.perf_counter()
    sim = _flexible(45)
    _force_loop(sim.state, sim.work, sim.kernel_params, 0.5, 1e-5, 2e-5, 3e-5, 0.0, 1)
    t_loop = time.perf_counter() - t0
    t0 = time.perf_counter()
    from tether_env.sim.rigid import RigidSimulator

    rs = RigidSimulator(initial=_case_initial())
    rs.advance(1.0, current=0.5)
    rs.measure()
    t_rigid = time.perf_counter() - t0
    results["warmup"] = {"flexible_first_call_s": t_flex, "force_loop_first_call_s": t_loop,
                         "rigid_first_call_s": t_rigid}


def section_yardstick(results, quick):
    """Simulated seconds per wall second: the default (implicit) and the explicit integrator against a
    minimal 45-element RK4 kernel at its stability edge (0.099 s), one orbit at 0.5 A each."""
    sys.path.insert(0, os.path.join(ROOT, "tools"))
    from rk4_yardstick import advance_rk4

    from tether_env.core.continuum import node_masses

    duration = ORBIT_S / 5.0 if quick else ORBIT_S
    out = {}
    for name, numerics in (("implicit", NumericsParams()), ("explicit", NumericsParams(integrator="explicit"))):
        sim = FlexibleSimulator(TetherParams(), numerics, _case_initial())
        sim.advance(10.0, current=0.5)
        out[name] = duration / best_of(lambda: sim.advance(duration, current=0.5), setup=sim.reset)
        out[name + "_dt_s"] = sim.dt
    rk = _flexible(45)
    rk_dt = 0.099
    n_steps = int(round(duration / rk_dt))
    work = np.zeros((10,) + rk.state.pos.shape)
    mass = np.zeros(rk.state.natural.shape)
    node_masses(rk.state.natural, rk.n_deployed, rk.kp, mass)

    def run_rk4():
        p, v = rk.state.pos.copy(), rk.state.vel.copy()
        advance_rk4(p, v, rk.state.natural, mass, rk.n_deployed, n_steps, rk_dt, 0.0, 0.5, rk.kp, work)

    run_rk4()
    out["rk4"] = duration / best_of(run_rk4)
    out["rk4_dt_s"] = rk_dt
    results["yardstick"] = out


def section_flexible45(results, quick):
    """One orbit of the Table 1 model (45 elements) at 0.5 A with each integrator at its default step."""
    out = {}
    for integrator in ("implicit", "explicit"):
        sim = _flexible(45, integrator)
        dt = sim.dt
        duration = ORBIT_S / 10.0 if quick else ORBIT_S

        def run():
            st = sim.advance(duration, current=0.5)
            assert st.ok, st

        wall = best_of(run, setup=sim.reset)
        n_steps = int(math.floor(duration / dt + 1e-9))
        orbit_wall = wall * ORBIT_S / duration
        per = measure_flexible(45, (2_000 if quick else 10_000) if integrator == "implicit" else
                               (20_000 if quick else 100_000), quick, integrator)
        out[integrator] = {"dt_s": dt, "simulated_s": duration, "wall_s": wall, "sim_s_per_wall_s": duration / wall,
                           "orbit_wall_s": orbit_wall, "us_per_step": 1e6 * wall / n_steps, **{
                               k: per[k] for k in ("us_per_rhs", "newton_iterations_per_step") if k in per}}
    out["orbit_target_s"] = ORBIT_TARGET_S
    out["orbit_stretch_s"] = ORBIT_STRETCH_S
    out["orbit_target_met"] = out["implicit"]["orbit_wall_s"] <= ORBIT_TARGET_S
    results["flexible45"] = out


def section_scaling(results, quick):
    rows = []
    for integrator in ("implicit", "explicit"):
        for n_el in (15, 45, 90, 180):
            budget = (20_000 if not quick else 4_000) if integrator == "implicit" else (200_000 if not quick else 40_000)
            rows.append(measure_flexible(n_el, max(500, budget * 15 // n_el), quick, integrator))
    results["scaling"] = rows


def _load_naive():
    tests_dir = os.path.join(ROOT, "tests")
    if not os.path.isfile(os.path.join(tests_dir, "naive.py")):
        return None
    if tests_dir not in sys.path:
        sys.path.insert(0, tests_dir)
    try:
        import tether_env.sim.numpy_reference as naive  # type: ignore
    except ImportError:
        return None
    return naive


def section_naive(results, quick):
    naive = _load_naive()
    if naive is None:
        results["naive"] = {"skipped": "tether_env/sim/numpy_reference.py not found (install from a source checkout)"}
        return
    n_steps = 100 if quick else 500
    sim = _flexible(45, "explicit")
    n = sim.n_deployed
    dt = sim.dt
    pos0 = sim.node_positions()
    vel0 = sim.node_velocities()
    natural = sim.state.natural.copy()

    def run_naive():
        p, v = pos0, vel0
        for k in range(n_steps):
            p, v = naive.naive_step(p, v, natural, n, dt, 0.5, k * dt, sim.tether, sim.numerics)

    t_naive = best_of(run_naive)

    # 500 kernel steps take well under 1 ms: time a 50 times longer run in one call, so that
    # neither the timer resolution nor the Python overhead of ``advance`` enters the ratio
    blocks = 50
    t_kernel = best_of(lambda: sim.advance(blocks * n_steps * dt, current=0.5), setup=sim.reset) / blocks
    results["naive"] = {
        "steps": n_steps,
        "naive_us_per_step": 1e6 * t_naive / n_steps,
        "numba_us_per_step": 1e6 * t_kernel / n_steps,
        "speed_ratio": t_naive / t_kernel,
    }


def section_rigid(results, quick):
    from tether_env.sim.rigid import RigidSimulator

    tether = TetherParams()
    duration = 20.0 / tether.orbit_rate
    sim = RigidSimulator(tether, initial=InitialConditions.from_degrees(10.0, 0.0, 10.0, 0.0, 1.0, 0.0))

    def reset():
        sim.set_state(InitialConditions.from_degrees(10.0, 0.0, 10.0, 0.0, 1.0, 0.0), time_s=0.0)

    wall = best_of(lambda: sim.advance(duration, current=0.5), setup=reset)
    results["rigid"] = {"simulated_rad": 20.0, "simulated_s": duration, "wall_s": wall,
                        "sim_s_per_wall_s": duration / wall}


FRESH_CMD = ("import time; t=time.time(); from tether_env.sim.flexible import FlexibleSimulator; "
             "s=FlexibleSimulator(); s.advance(1.0); print(time.time()-t)")


def section_fresh_process(results, quick):
    times = []
    for _ in range(2):
        out = subprocess.run([sys.executable, "-c", FRESH_CMD], capture_output=True, text=True, timeout=600)
        if out.returncode != 0:
            results["fresh_process"] = {"error": out.stderr.strip()[-500:]}
            return
        times.append(float(out.stdout.strip().splitlines()[-1]))
    results["fresh_process"] = {"first_s": times[0], "second_s": times[1],
                                "recompiles": times[1] > 2.0}


def benchmark_env(n_steps: int = 10000, control_dt: float = 1.0, seed: int = 0, repeats: int = REPEATS,
                  **kwargs) -> dict:
    """Steps per second of ``TetherLibration-v0`` and the share of wall time outside compiled code.

    ``n_steps`` pre-drawn random actions, resetting at episode ends: through the raw environment
    (the rate), through ``gym.make`` (wrappers included), and the same steps as bare calls of the
    compiled step and of the integrator alone (replaying the recorded controls), so that the
    share of the wall time spent outside each is known. The four are timed in turn, ``repeats``
    rounds, and each keeps its best round: on a shared machine the speed drifts over seconds, and
    timing them side by side keeps their ratios meaningful.
    """
    import gymnasium as gym

    from tether_env.core import entry_point
    from tether_env.core.envstep import flexible_env_step
    from tether_env.core.integrate import advance
    from tether_env.env import TetherLibrationEnv

    env = TetherLibrationEnv(control_dt=control_dt, **kwargs)
    made = gym.make("TetherLibration-v0", control_dt=control_dt, **kwargs)
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1.0, 1.0, size=(n_steps, env.action_space.shape[0])).astype(np.float32)

    def run(e, record=None):
        e.reset(seed=seed)
        t0 = time.perf_counter()
        for k in range(n_steps):
            _, _, term, trunc, _ = e.step(actions[k])
            if record is not None:
                record.append((e.unwrapped._buf.ctrl.copy(), term or trunc))
            if term or trunc:
                e.reset()
        return time.perf_counter() - t0

    timers = {"env": lambda: run(env), "gym_make": lambda: run(made)}
    if env.config.model == "flexible":
        record = []
        run(env, record)  # the controls each step applied (same seed and actions: the same every run)
        cfg = env.config
        sim = env.sim
        # resolved entry points, as the environment calls them (numba's per-call type dispatch on
        # NamedTuple arguments costs several microseconds)
        # the step's arguments as the environment passes them (substeps of an inner interval)
        n_sub, dt = env._kernel_cfg.inner_substeps, sim.dt
        step_kernel = entry_point(flexible_env_step, sim.state, sim.work, sim.kernel_params, env._kernel_cfg, env._buf,
                                  n_sub, dt, actions[0].astype(np.float64))
        advance_kernel = entry_point(advance, sim.state, sim.work, sim.kernel_params, cfg.n_substeps, cfg.time_step,
                                     0.0, 0.0, 0.0, 0.0)
        as_float64 = actions.astype(np.float64)

        def compiled_step():  # the compiled step alone, the same actions from the same states
            total = 0.0
            env.reset(seed=seed)
            for k in range(n_steps):
                s = env.sim
                a = as_float64[k]
                t0 = time.perf_counter()
                step_kernel(s.state, s.work, s.kernel_params, env._kernel_cfg, env._buf, n_sub, dt, a)
                total += time.perf_counter() - t0
                if record[k][1]:
                    env.reset()
            return total

        def integrator():  # the integrator alone, replaying the recorded controls
            total = 0.0
            env.reset(seed=seed)
            for k in range(n_steps):
                s = env.sim
                c = record[k][0]
                c0, c1, c2, c3 = float(c[0]), float(c[1]), float(c[2]), float(c[3])
                t0 = time.perf_counter()
                advance_kernel(s.state, s.work, s.kernel_params, cfg.n_substeps, cfg.time_step, c0, c1, c2, c3)
                total += time.perf_counter() - t0
                if record[k][1]:
                    env.reset()
            return total

        timers["kernel"] = compiled_step
        timers["physics"] = integrator
    for f in timers.values():  # warm-up (cache load / compilation)
        f()
    best = {name: float("inf") for name in timers}
    for _ in range(repeats):
        for name, f in timers.items():
            best[name] = min(best[name], f())
    wall = best["env"]
    out = {"model": env.config.model, "task": env.config.task, "control_dt": control_dt, "n_steps": n_steps,
           "steps_per_s": n_steps / wall, "us_per_step": 1e6 * wall / n_steps,
           "steps_per_s_gym_make": n_steps / best["gym_make"]}
    if "kernel" in best:
        out["kernel_us_per_step"] = 1e6 * best["kernel"] / n_steps
        out["physics_us_per_step"] = 1e6 * best["physics"] / n_steps
        out["overhead_share"] = max(0.0, 1.0 - best["kernel"] / wall)
        out["overhead_share_vs_physics"] = max(0.0, 1.0 - best["physics"] / wall)
    made.close()
    env.close()
    return out


def section_env(results, quick):
    """Environment steps per second (default configuration, random actions) and overhead share."""
    r = benchmark_env(n_steps=2000 if quick else 10000, control_dt=1.0)
    results["env"] = {k: r[k] for k in ("steps_per_s", "us_per_step", "kernel_us_per_step", "physics_us_per_step",
                                         "overhead_share", "overhead_share_vs_physics", "steps_per_s_gym_make") if k in r}


def benchmark_vector(sizes=(1, 8, 64, 256), subproc_sizes=(2, 8), steps_per_copy: int = 200, settle_steps: int = 300,
                     single_episodes: int = 16, control_dt: float = 1.0, seed: int = 0, repeats: int = REPEATS) -> dict:
    """Environment steps per second: the batched env at each size (all threads and one) and
    ``SubprocVecEnv`` of single envs, each against the single env, with uniform random actions.

    Like for like: every copy, batched or single, starts from a reset, takes ``settle_steps``
    untimed random steps (under random actions Newton takes 3.9 iterations a step over the first
    10 steps after a reset and 8 from about the 100th on, once the tether is slack and
    snapping), then ``steps_per_copy`` timed ones; the single
    environment does this for ``single_episodes`` episodes a round. The machine is shared and its
    speed drifts over seconds, so each row times its candidates and the single environment in
    turn, ``repeats`` rounds, keeps each one's best round and states its ratios against the single
    environment timed beside it.
    """
    import numba
    from stable_baselines3.common.vec_env import SubprocVecEnv

    import tether_env
    from tether_env.env import TetherLibrationEnv

    rng = np.random.default_rng(seed)
    kw = {"control_dt": control_dt}
    env = TetherLibrationEnv(**kw)
    steps = settle_steps + steps_per_copy

    def single_round(r):
        actions = rng.uniform(-1, 1, (single_episodes, steps, 4)).astype(np.float32)
        wall = 0.0
        for e in range(single_episodes):
            env.reset(seed=seed + 1000 * r + e)
            for k in range(steps):
                if k == settle_steps:
                    t0 = time.perf_counter()
                _, _, te, tr, _ = env.step(actions[e, k])
                if te or tr:
                    env.reset()
            wall += time.perf_counter() - t0
        return single_episodes * steps_per_copy / wall

    def vec_round(venv, n, n_timed=steps_per_copy):
        def run(r):
            actions = rng.uniform(-1, 1, (settle_steps + n_timed, n, 4)).astype(np.float32)
            venv.seed(seed + 1000 * r)
            venv.reset()
            for a in actions[:settle_steps]:
                venv.step(a)
            t0 = time.perf_counter()
            for a in actions[settle_steps:]:
                venv.step(a)
            return n * n_timed / (time.perf_counter() - t0)
        return run

    def timed(candidates):
        """``{name: steps/s}``, the best of ``repeats`` rounds, the candidates in turn each round."""
        best = {name: 0.0 for name in candidates}
        for r in range(repeats):
            for name, run in candidates.items():
                best[name] = max(best[name], run(r))
        return best

    single_round(repeats)  # warm (cache load), on seeds the rounds do not use
    out = {"control_dt": control_dt, "threads": numba.get_num_threads(), "steps_per_copy": steps_per_copy,
           "settle_steps": settle_steps}
    rows = {}
    for n in sizes:
        venv = tether_env.make_sb3_vec(n, **kw)
        run = vec_round(venv, n)
        venv.reset()
        venv.step(np.zeros((n, 4), dtype=np.float32))  # warm (cache load, parallel pool start)
        r = timed({"single": single_round, "batched": run})
        threads = numba.get_num_threads()
        numba.set_num_threads(1)
        try:
            r1 = timed({"single": single_round, "batched_1_thread": run})
        finally:
            numba.set_num_threads(threads)
        venv.close()
        rows[n] = {"n_envs": n, "single": r["single"], "batched": r["batched"],
                   "single_1_thread": r1["single"], "batched_1_thread": r1["batched_1_thread"]}
    for n in subproc_sizes:
        venv = SubprocVecEnv([lambda: TetherLibrationEnv(**kw) for _ in range(n)])
        r = timed({"single": single_round, "subproc": vec_round(venv, n, max(10, steps_per_copy // 4))})
        venv.close()
        row = rows.setdefault(n, {"n_envs": n})
        row["subproc"] = r["subproc"]
        row["single_subproc"] = r["single"]
    out["rows"] = [rows[k] for k in sorted(rows)]
    out["single"] = max(max(v for k, v in row.items() if k.startswith("single")) for row in out["rows"])
    return out


def benchmark_training(configs=((2, "subproc"), (2, "batched"), (16, "batched"), (64, "batched")),
                       total_timesteps: int = 65536, residual=(False, True), seed: int = 0) -> dict:
    """PPO training throughput of ``train.py`` (its default entry: control_dt = 2 s, n_steps 1024 a copy).

    One ``train.train`` run per (n_envs, vec, residual), no evaluations (``eval_freq=0``,
    ``eval_episodes=0``, ``final_episodes=0``): environment steps done per wall second of
    ``model.learn`` (rollouts and PPO updates), each run in a temporary directory.
    """
    import contextlib
    import io
    import tempfile

    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    import train as train_script

    rows = []
    for n_envs, vec in configs:
        for res in residual:
            with tempfile.TemporaryDirectory() as out:
                cfg = train_script.TrainConfig(algo="ppo", n_envs=n_envs, vec=vec, residual=res,
                                               total_timesteps=total_timesteps, eval_freq=0, eval_episodes=0,
                                               final_episodes=0, checkpoint_freq=0, tensorboard=False,
                                               progress_bar=False, seed=seed, out=out)
                with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
                    c = train_script.train(cfg)
            rows.append({"n_envs": n_envs, "vec": vec, "residual": res, "steps": c["timesteps_done"],
                         "learn_s": c["learn_wall_time_s"], "steps_per_s": c["steps_per_s"]})
    return {"algo": "ppo", "control_dt": 2.0, "rows": rows}


def section_training(results, quick):
    """PPO training throughput (train.py's default entry) with SubprocVecEnv and the batched env."""
    if quick:
        results["training"] = benchmark_training(configs=((2, "subproc"), (64, "batched")), total_timesteps=16384,
                                                 residual=(False,))
    else:
        results["training"] = benchmark_training()


def section_vector(results, quick):
    """Batched environment against the single one and SubprocVecEnv."""
    if quick:
        results["vector"] = benchmark_vector(sizes=(1, 8, 64), steps_per_copy=50, settle_steps=50, single_episodes=4)
    else:
        results["vector"] = benchmark_vector()


SECTIONS = [
    ("machine", section_machine),
    ("warmup", section_warmup),
    ("flexible45", section_flexible45),
    ("yardstick", section_yardstick),
    ("scaling", section_scaling),
    ("naive", section_naive),
    ("rigid", section_rigid),
    ("fresh_process", section_fresh_process),
    ("env", section_env),
    ("vector", section_vector),
    ("training", section_training),
]


def register_section(name, fn, after=None):
    """Add a section ``fn(results, quick)`` (e.g. environment steps per second) to :data:`SECTIONS`."""
    names = [s[0] for s in SECTIONS]
    if name in names:
        SECTIONS[names.index(name)] = (name, fn)
        return
    idx = len(SECTIONS) if after is None else names.index(after) + 1
    SECTIONS.insert(idx, (name, fn))


def run_benchmark(quick=False, sections=None) -> dict:
    """Run the benchmark sections (all, or the named ones) and return the results dict."""
    results = {"quick": bool(quick)}
    for name, fn in SECTIONS:
        if sections is not None and name not in sections and name not in ("machine", "warmup"):
            continue
        fn(results, quick)
    return results


# ---------------------------------------------------------------------------------------------
# report
# ---------------------------------------------------------------------------------------------
def format_report(r: dict) -> str:
    lines = []
    m = r.get("machine", {})
    lines.append("tether_env benchmark (python tools/benchmark.py)" + (" (quick)" if r.get("quick") else ""))
    lines.append(f"machine: {m.get('processor')} ({m.get('machine')}), {m.get('cores')} cores; "
                 f"python {m.get('python')}, numpy {m.get('numpy')}, numba {m.get('numba')}")
    lines.append(f"timing: time.perf_counter, best of {REPEATS}, after a warm-up call")
    if "parallel_capacity_cores" in m:
        lines.append(f"parallel capacity: two concurrent CPU-bound processes got {m['parallel_capacity_cores']:.2f} cores' "
                     f"worth of CPU (2.00 on two free cores)")
    if "warmup" in r:
        w = r["warmup"]
        lines.append(f"warm-up (cache load / compile, excluded below): flexible {w['flexible_first_call_s']:.3f} s, "
                     f"force loop {w['force_loop_first_call_s']:.3f} s, rigid {w['rigid_first_call_s']:.3f} s")
    if "flexible45" in r:
        f = r["flexible45"]
        lines.append("")
        lines.append("Flexible model, N = 45, one orbit (5336 s) at 0.5 A, each integrator at its default step")
        for k in ("implicit", "explicit"):
            g = f[k]
            extra = (f"; {g['newton_iterations_per_step']:.2f} Newton iterations a step" if "newton_iterations_per_step" in g
                     else f"; force evaluation {g['us_per_rhs']:.3f} us")
            lines.append(f"  {k:9s} dt = {g['dt_s']:.5f} s: one orbit {g['orbit_wall_s']:.4f} s, "
                         f"{g['sim_s_per_wall_s']:.0f} simulated s per wall s, {g['us_per_step']:.3f} us a step{extra}")
        ok = "met" if f["orbit_target_met"] else "NOT met"
        stretch = "met" if f["implicit"]["orbit_wall_s"] <= f["orbit_stretch_s"] else "not met"
        lines.append(f"  default (implicit): target one orbit <= {f['orbit_target_s']} s: {ok}; "
                     f"stretch <= {f['orbit_stretch_s']} s: {stretch}")
    if "yardstick" in r:
        y = r["yardstick"]
        lines.append("")
        lines.append("Simulated seconds per wall second, one orbit at 0.5 A, N = 45, same process")
        for k in ("implicit", "explicit", "rk4"):
            label = {"implicit": "implicit (default)", "explicit": "explicit", "rk4": "minimal RK4 (stability edge)"}[k]
            lines.append(f"  {label:30s} dt = {y[k + '_dt_s']:.4g} s  {y[k]:10.0f}   {y[k] / y['rk4']:6.2f}x RK4   "
                         f"one orbit {ORBIT_S / y[k]:.4f} s")
    if "scaling" in r:
        lines.append("")
        lines.append("Scaling with the element count (each integrator at its default step for that N)")
        lines.append(f"  {'integrator':>10} {'N':>5} {'dt [s]':>9} {'us/step':>9} {'ns/step/N':>10} {'orbit [s]':>10}")
        for row in r["scaling"]:
            orbit = ORBIT_S / row["sim_s_per_wall_s"]
            lines.append(f"  {row['integrator']:>10} {row['n_elements']:>5} {row['dt_s']:>9.5f} {row['us_per_step']:>9.3f} "
                         f"{row['ns_per_step_per_element']:>10.2f} {orbit:>10.3f}")
        lines.append("  (implicit: a fixed 1 s step, cost per simulated second ~ N; explicit: dt ~ 1/N, cost ~ N^2)")
    if "naive" in r:
        nv = r["naive"]
        lines.append("")
        if "skipped" in nv:
            lines.append(f"Plain-NumPy reference: speed ratio skipped ({nv['skipped']})")
        else:
            lines.append(f"Plain-NumPy reference (tether_env/sim/numpy_reference.py, explicit scheme, same step, N = 45, {nv['steps']} steps)")
            lines.append(f"  numpy {nv['naive_us_per_step']:.1f} us/step, numba {nv['numba_us_per_step']:.3f} us/step: "
                         f"speed ratio {nv['speed_ratio']:.0f}x")
    if "rigid" in r:
        rg = r["rigid"]
        lines.append("")
        lines.append(f"Rigid model: 20 rad of orbit ({rg['simulated_s']:.0f} s) in {1e3 * rg['wall_s']:.2f} ms "
                     f"({rg['sim_s_per_wall_s']:.3g} simulated s per wall s)")
    if "fresh_process" in r:
        fp = r["fresh_process"]
        lines.append("")
        if "error" in fp:
            lines.append(f"Fresh process: failed: {fp['error']}")
        else:
            verdict = "recompiles" if fp["recompiles"] else "numba cache used, no recompilation"
            lines.append(f"Fresh process (import + build + advance 1 s): first {fp['first_s']:.2f} s, "
                         f"second {fp['second_s']:.2f} s ({verdict})")
    if "env" in r:
        e = r["env"]
        lines.append("")
        lines.append("Environment TetherLibration-v0 (flexible, default kwargs, control_dt = 1 s, random actions)")
        lines.append(f"  steps per second          {e['steps_per_s']:12.0f}   (through gym.make: {e.get('steps_per_s_gym_make', float('nan')):.0f};"
                     f" target >= 5000)")
        lines.append(f"  per step                  {e['us_per_step']:12.1f} us; compiled step call {e['kernel_us_per_step']:.1f} us, "
                     f"of which integration {e['physics_us_per_step']:.1f} us")
        lines.append(f"  wall time outside the compiled step call {100 * e['overhead_share']:.0f} %, outside the integrator "
                     f"{100 * e['overhead_share_vs_physics']:.0f} % (target <= 30 %)")
    if "vector" in r:
        v = r["vector"]
        lines.append("")
        settle = (f", {v['settle_steps']} untimed then {v['steps_per_copy']} timed steps a copy from a reset"
                  if "settle_steps" in v else "")
        lines.append(f"Batched environment (tether_env.make_sb3_vec, control_dt = {v['control_dt']:g} s, random actions{settle}; "
                     f"single environment up to {v['single']:.0f} steps/s)")
        lines.append(f"  {'N':>5} {'batched':>10} {'x single':>9} {'1 thread':>10} {'x single':>9} {'Subproc':>10} {'x single':>9}")
        for row in v["rows"]:
            def cell(key):
                if key not in row:
                    return f"{'-':>10} {'':>9}"
                # against the single environment timed beside it (older results: against one figure)
                ref = row.get({"batched": "single", "batched_1_thread": "single_1_thread",
                               "subproc": "single_subproc"}[key], v["single"])
                return f"{row[key]:>10.0f} {row[key] / ref:>8.2f}x"
            lines.append(f"  {row['n_envs']:>5} {cell('batched')} {cell('batched_1_thread')} {cell('subproc')}")
        lines.append(f"  (steps/s summed over the copies; {v['threads']} numba threads unless '1 thread'; each ratio "
                     "against the single environment timed in turn with it, its best of the same rounds)")
    if "training" in r:
        t = r["training"]
        lines.append("")
        lines.append(f"PPO training throughput (python train.py --vec VEC --n-envs N [--no-residual], control_dt = "
                     f"{t['control_dt']:g} s, no evaluations)")
        lines.append(f"  {'N':>5} {'vec':>8} {'residual':>9} {'steps':>7} {'learn [s]':>10} {'steps/s':>9}")
        for row in t["rows"]:
            lines.append(f"  {row['n_envs']:>5} {row['vec']:>8} {str(row['residual']):>9} {row['steps']:>7} "
                         f"{row['learn_s']:>10.1f} {row['steps_per_s']:>9.0f}")
        lines.append("  (environment steps per wall second of model.learn: rollouts and PPO updates; target >= 2500 "
                     "with --vec batched)")
    # sections registered later and not known to this report: print raw
    known = {"quick", "machine", "warmup", "flexible45", "yardstick", "scaling", "naive", "rigid", "fresh_process", "env",
             "vector", "training"}
    for key, val in r.items():
        if key not in known:
            lines.append("")
            lines.append(f"{key}: {json.dumps(val, default=str)}")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="shorter runs")
    ap.add_argument("--json", metavar="FILE", help="also write the results as JSON")
    ap.add_argument("--sections", nargs="*", help=f"run only these sections ({', '.join(s[0] for s in SECTIONS)})")
    args = ap.parse_args(argv)
    results = run_benchmark(quick=args.quick, sections=args.sections)
    print(format_report(results))
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(results, fh, indent=2, default=str)
    return results


if __name__ == "__main__":
    main()

"""The Ray paths: the ``ray`` backend of ``run_cases`` and the commands, the sweep, the RLlib example,
and numba's on-disk cache when many workers start at once.

One local Ray instance (2 CPUs) serves the module; budgets are tiny. Skipped only when Ray is not
installed (``pip install -e ".[ray]"``; CI installs it).
"""
from __future__ import annotations

import dataclasses
import importlib.util
import json
import logging
import os
import pathlib
import socket
import subprocess
import sys
import textwrap
import time

import pytest

ray = pytest.importorskip("ray", reason="the Ray paths need Ray: pip install -e '.[ray]'")

ROOT = pathlib.Path(__file__).resolve().parents[1]

from agents.evaluate import policy_factory  # noqa: E402
from tether_env.benchmark import EpisodeJob, run_episode  # noqa: E402
from tether_env.tasks.seeds import EVALUATION, HELDOUT  # noqa: E402

EVAL_SEED0, HELDOUT_SEED0 = EVALUATION.first, HELDOUT.first
from tether_env.sim.params import NumericsParams  # noqa: E402

# the integrators an episode can run with (the kwarg exists once the implicit integrator is there)
INTEGRATORS = (("implicit", "explicit") if "integrator" in {f.name for f in dataclasses.fields(NumericsParams)}
               else (None,))
SHORT = {"duration": 0.02}  # rad of orbit: about 18 steps of 1 s


def _integrator_kwargs(name):
    return {} if name is None else {"integrator": name}


@pytest.fixture(scope="module")
def local_ray():
    """A local Ray instance for the module; its GCS address (for other drivers to join)."""
    if ray.is_initialized():  # pragma: no cover - left over by another module
        ray.shutdown()
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, logging_level=logging.ERROR)
    yield ray.get_runtime_context().gcs_address
    ray.shutdown()


def _free_port() -> int:
    """A local TCP port nothing listens on (bound and released)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _env_with_root(**extra):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    env.update(extra)
    return env


# -------------------------------------------------------------------------------------------------
# run_cases and the commands: the ray backend gives the local backend's numbers
# -------------------------------------------------------------------------------------------------
def _jobs():
    kw = {"control_dt": 2.0, "duration": 0.05}
    return [EpisodeJob("reference", policy_factory("reference", True), kw, EVAL_SEED0 + k) for k in range(2)] \
        + [EpisodeJob("zero", policy_factory("zero"), {**kw, "phi_range_deg": 5.0}, EVAL_SEED0 + k)
           for k in range(2)]


def test_run_cases_ray_equals_local(local_ray):
    from tether_env.env import prebuild_cache
    from tether_env.parallel import run_cases

    jobs = _jobs()
    on_ray = run_cases(run_episode, jobs, prepare=prebuild_cache, backend="ray", progress=False)
    local = run_cases(run_episode, jobs, prepare=prebuild_cache, backend="local", workers=2, progress=False)
    assert [e["seed"] for e in on_ray] == [j.seed for j in jobs]  # input order
    assert on_ray == local
    assert on_ray[0]["return"] != on_ray[1]["return"]  # the seeds matter


def test_reproduce_ray_equals_local(local_ray, tmp_path):
    from baselines import reproduce

    runs = {}
    for backend in ("ray", "local"):
        out = tmp_path / backend
        assert reproduce.main(["waves", "--quick", "--backend", backend, "--out", str(out)]) == 0
        data = json.loads((out / "summary.json").read_text())
        assert data["meta"]["backend"] == backend
        runs[backend] = {name: {k: v for k, v in r.items() if k != "wall_s"} for name, r in data["runs"].items()}
    assert len(runs["ray"]) == 4
    assert runs["ray"] == runs["local"]


# -------------------------------------------------------------------------------------------------
# bad input
# -------------------------------------------------------------------------------------------------
def test_bad_backend_and_address(local_ray, capsys):
    from baselines import reproduce
    from tether_env.env import prebuild_cache
    from tether_env.parallel import run_cases

    with pytest.raises(ValueError, match="backend must be one of 'local', 'ray'"):
        run_cases(run_episode, _jobs(), prepare=prebuild_cache, backend="dask", progress=False)
    with pytest.raises(ValueError, match="address is only for backend='ray'"):
        run_cases(run_episode, _jobs(), prepare=prebuild_cache, backend="local", address="auto", progress=False)
    with pytest.raises(SystemExit) as e:
        reproduce.main(["waves", "--quick", "--address", "auto"])
    assert e.value.code == 2
    assert "--address needs --backend ray" in capsys.readouterr().err
    with pytest.raises(SystemExit) as e:
        reproduce.main(["waves", "--backend", "dask"])
    assert e.value.code == 2
    assert "invalid choice: 'dask'" in capsys.readouterr().err


@pytest.mark.parametrize("command", [
    ["-m", "baselines.reproduce", "waves", "--quick", "--backend", "ray", "--out", "o"],
    ["-m", "agents.evaluate", "--task", "stationkeeping", "--episodes", "1", "--backend", "ray", "--out-dir", "o"],
    ["-m", "agents.sweep", "--trials", "1", "--out", "o"],
    [str(ROOT / "examples" / "rllib_ppo.py")],
], ids=["reproduce", "evaluate", "sweep", "rllib_example"])
def test_unreachable_address_fails_before_any_work(command, tmp_path):
    """A cluster address nothing answers at: exit code 2 and a message naming --address and the refused
    connection, before any work is done (nothing written)."""
    address = f"ray://127.0.0.1:{_free_port()}"
    res = subprocess.run([sys.executable, *command, "--address", address], capture_output=True, text=True,
                         timeout=300, cwd=tmp_path, env=_env_with_root())
    assert res.returncode == 2, res.stderr[-2000:]
    assert "--address" in res.stderr and address in res.stderr and "Connection refused" in res.stderr, res.stderr
    assert not (tmp_path / "o").exists()  # nothing written


@pytest.mark.slow  # starts a Ray instance of its own (about 15 s)
def test_a_local_instance_runs_its_workers_at_the_callers_priority(tmp_path):
    """Ray's own default starts workers at nice 15, so that any other job on the machine starves them;
    the project's local instance (``connect_ray(None)``) runs them at the caller's priority."""
    script = textwrap.dedent("""
        import os
        from tether_env.parallel import connect_ray
        os.environ.pop("RAY_worker_niceness", None)
        ray = connect_ray(None)
        print("nice", ray.get(ray.remote(lambda: os.nice(0)).remote()), os.nice(0))
        ray.shutdown()
    """)
    res = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300,
                         cwd=tmp_path, env=_env_with_root())
    assert res.returncode == 0, res.stderr[-2000:]
    worker, caller = map(int, res.stdout.split("nice")[-1].split())
    assert worker == caller


# -------------------------------------------------------------------------------------------------
# the sweep
# -------------------------------------------------------------------------------------------------
SPACE = """\
ppo:
  learning_rate: {loguniform: [1.0e-4, 1.0e-3]}
  n_steps: {choice: [64, 128]}
  n_epochs: {int: [1, 2]}
  policy_kwargs: {choice: [{net_arch: [16]}, {net_arch: [32, 32]}]}
  batch_size: 64
"""


@pytest.mark.slow  # tens of seconds on 2 cores: the slow tier, which .ci/run also runs
def test_sweep_two_trials(local_ray, tmp_path, capsys):
    import yaml

    from agents import sweep
    from agents.algos import load_hyperparams

    space = tmp_path / "space.yml"
    space.write_text(SPACE)
    out = tmp_path / "sweep"
    res = sweep.main(["--algo", "ppo", "--trials", "2", "--timesteps-per-trial", "200", "--env-kwargs",
                      "duration=0.05", "--search-space", str(space), "--eval-episodes", "1", "--train-options",
                      "n_envs=1", "--metric", "J_phi_theta", "--out", str(out)])
    err = capsys.readouterr().err
    assert "[sweep] trial 1/2" in err and "[sweep] 2/2 done" in err  # progress
    rows = json.loads((out / "trials.json").read_text())
    assert [r["status"] for r in rows] == ["TERMINATED", "TERMINATED"]
    assert len((out / "trials.csv").read_text().strip().splitlines()) == 3
    assert (out / "tune").is_dir() and list((out / "tune").glob("experiment_state-*.json"))
    for r in rows:
        # scored on the training-time evaluation seeds, never on the held-out ones
        assert r["eval_seed0"] == EVAL_SEED0 and r["episodes"] == 1
        assert not HELDOUT_SEED0 <= r["eval_seed0"] < HELDOUT_SEED0 + 1000
        assert r["objective"] == pytest.approx(r["J_phi_theta"])  # no failure: the metric itself
        assert r["timesteps"] >= 200
        p = r["params"]
        assert 1e-4 <= p["learning_rate"] <= 1e-3 and p["n_steps"] in (64, 128) and p["n_epochs"] in (1, 2)
        assert p["policy_kwargs"] in ({"net_arch": [16]}, {"net_arch": [32, 32]}) and p["batch_size"] == 64
        # the trial is a train.py run with the sampled values as --hp overrides
        config = yaml.safe_load((pathlib.Path(r["run_dir"]) / "config.yaml").read_text())
        assert config["hyperparams"]["learning_rate"] == p["learning_rate"]
        assert config["hyperparams"]["policy_kwargs"]["net_arch"] == p["policy_kwargs"]["net_arch"]
        assert config["env_kwargs"]["duration"] == 0.05 and config["total_timesteps"] == 200
        assert config["options"]["final_episodes"] == 1
    best = min(rows, key=lambda r: r["objective"])
    assert res["best"]["trial_id"] == best["trial_id"]
    entry = load_hyperparams("ppo", "TetherLibration-v0", str(out / "best_hyperparams.yml"))
    for k, v in best["params"].items():
        assert entry[k] == v, k
    assert entry["n_timesteps"] == 200 and entry["env_kwargs"]["duration"] == 0.05 and entry["residual"] is True
    summary = json.loads((out / "sweep.json").read_text())
    assert summary["best"]["trial_id"] == best["trial_id"] and summary["mode"] == "min"
    # a second sweep into the same directory is refused
    with pytest.raises(SystemExit):
        sweep.main(["--trials", "1", "--out", str(out)])
    assert "already holds a sweep" in capsys.readouterr().err


@pytest.mark.parametrize("argv, message", [
    (["--algo", "dqn"], "--algo must be one of"),
    (["--trials", "0"], "--trials must be >= 1"),
    (["--timesteps-per-trial", "0"], "--timesteps-per-trial must be >= 1"),
    (["--algo", "td3"], "no default search space for --algo td3"),
    (["--search-space", "missing.yml"], "--search-space: no such file"),
    (["--metric", "speed"], "argument --metric: invalid choice"),
    (["--train-options", "seed=3"], "--train-options: seed"),
    (["--env-kwargs", "{bad"], "--env-kwargs"),
])
def test_sweep_bad_input(argv, message, capsys, tmp_path):
    from agents import sweep

    with pytest.raises(SystemExit) as e:
        sweep.main([*argv, "--out", str(tmp_path / "o")])
    assert e.value.code == 2
    assert message in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("text, message", [
    ("learning_rate: {logunifrom: [1.0e-5, 1.0e-3]}\n", "unknown distribution 'logunifrom' (did you mean 'loguniform'"),
    ("learning_rat: {loguniform: [1.0e-5, 1.0e-3]}\n", "learning_rat is not a hyperparameter of ppo"),
    ("learning_rate: {loguniform: [0, 1.0e-3]}\n", "loguniform needs low > 0"),
    ("n_epochs: {int: [5, 2]}\n", "int needs low < high"),
    ("gamma: 0.99\n", "nothing to search"),
    ("sac: {gamma: {choice: [0.9, 0.99]}}\n", "no section for --algo ppo"),
])
def test_sweep_bad_search_space(text, message, capsys, tmp_path):
    from agents import sweep

    f = tmp_path / "space.yml"
    f.write_text(text)
    with pytest.raises(SystemExit):
        sweep.main(["--search-space", str(f), "--out", str(tmp_path / "o")])
    assert message in capsys.readouterr().err


def test_sweep_default_spaces_parse(capsys):
    import yaml

    from agents import sweep

    sweep.main(["--algo", "sac", "--print-search-space"])
    assert yaml.safe_load(capsys.readouterr().out) == {"sac": sweep.DEFAULT_SEARCH_SPACES["sac"]}

    for algo in sweep.DEFAULT_SEARCH_SPACES:
        space = sweep.load_search_space("default", algo)
        sweep.check_keys(algo, space)
        dists, fixed = sweep.optuna_space(space)
        assert "learning_rate" in dists and not fixed
    # the shipped search spaces (agents/search_spaces) name only real hyperparameters
    folder = os.path.join(os.path.dirname(sweep.__file__), "search_spaces")
    for name in sorted(os.listdir(folder)):
        algo = name.split("_")[0]
        space = sweep.load_search_space(os.path.join(folder, name), algo)
        sweep.check_keys(algo, space)
        assert sweep.optuna_space(space)[0], name
    assert sweep.objective({"return": -0.1, "failures": 1, "episodes": 2}, "return", "max", 1000.0) == -500.1
    assert sweep.objective({"J_I": 3.0, "failures": 0, "episodes": 2}, "J_I", "min", 1000.0) == 3.0
    # a deployment that ends on time but short of its length: no early end, one of two unsuccessful
    short = {"J_phi_theta": 0.5, "failures": 0, "successes": 1, "episodes": 2}
    assert sweep.objective(short, "J_phi_theta", "min", 1000.0) == 0.5
    assert sweep.objective(short, "J_phi_theta", "min", 1000.0, 2.0) == 1.5
    # an early end (also unsuccessful) pays both costs
    tumbled = {"J_phi_theta": 0.1, "failures": 1, "successes": 0, "episodes": 2}
    assert sweep.objective(tumbled, "J_phi_theta", "min", 1000.0, 2.0) == pytest.approx(0.1 + 500.0 + 2.0)
    assert sweep.objective({**tumbled, "return": -1.0}, "return", "max", 0.0, 2.0) == -3.0


# -------------------------------------------------------------------------------------------------
# the RLlib example
# -------------------------------------------------------------------------------------------------
@pytest.mark.slow  # tens of seconds on 2 cores: the slow tier, which .ci/run also runs
def test_rllib_example(local_ray, capsys):
    import math

    spec = importlib.util.spec_from_file_location("rllib_ppo_example", ROOT / "examples" / "rllib_ppo.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    res = example.main(["--iterations", "2", "--train-batch", "256", "--minibatch", "64", "--epochs", "1",
                        "--envs-per-runner", "2", "--env-kwargs", "duration=0.05"])
    out = capsys.readouterr().out
    assert "env runners: TetherLibrationVectorEnv x 2" in out  # the batched env, 2 copies per runner
    assert "iteration 2/2: episode return mean" in out and "evaluation (deterministic" in out
    assert len(res["iteration_returns"]) == 2 and all(math.isfinite(r) and r < 0 for r in res["iteration_returns"])
    assert math.isfinite(res["eval_return"]) and res["eval_steps"] > 0 and not res["eval_terminated"]


# -------------------------------------------------------------------------------------------------
# numba's cache: many workers starting at once on an empty cache directory
# -------------------------------------------------------------------------------------------------
EPISODE = textwrap.dedent("""
    import json, os, sys
    import gymnasium as gym
    import numpy as np
    import tether_env  # noqa: F401
    out = {}
    for name in json.loads(sys.argv[1]):
        env = gym.make("TetherLibration-v0", **({} if name is None else {"integrator": name}), **json.loads(sys.argv[2]))
        env.reset(seed=7)
        total, done = 0.0, False
        while not done:
            _, r, term, trunc, _ = env.step(np.full(env.action_space.shape, 0.3, dtype=np.float32))
            total += r
            done = term or trunc
        out[str(name)] = total
    out["pid"] = os.getpid()
    print(json.dumps(out))
""")


def _same_pid_prefix() -> list[str]:
    """``unshare --pid --fork`` where it works: each worker is then process 1 of its own PID namespace, as
    workers on different machines of a cluster can share a process id; else nothing."""
    try:
        res = subprocess.run(["unshare", "--pid", "--fork", sys.executable, "-c", "import os; print(os.getpid())"],
                             capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.SubprocessError):
        return []
    return ["unshare", "--pid", "--fork"] if res.returncode == 0 and res.stdout.strip() == "1" else []


def _cache_files(directory) -> dict[str, float]:
    return {str(p): p.stat().st_mtime_ns for p in pathlib.Path(directory).rglob("*") if p.is_file()}


@pytest.mark.slow
@pytest.mark.timeout(1800)  # the processes' own limits: 1200 s together, then 300 s for one more
def test_numba_cache_eight_processes_at_once(tmp_path):
    """8 fresh processes compile into one empty cache directory at the same time (with the same process id
    where PID namespaces are available): all succeed, agree, and leave a cache that a later process loads."""
    cache = tmp_path / "numba_cache"
    cache.mkdir()
    env = _env_with_root(NUMBA_CACHE_DIR=str(cache))
    args = [sys.executable, "-c", EPISODE, json.dumps(list(INTEGRATORS)), json.dumps(SHORT)]
    prefix = _same_pid_prefix()
    procs = [subprocess.Popen(prefix + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
             for _ in range(8)]
    results = []
    for p in procs:
        out, err = p.communicate(timeout=1200)
        assert p.returncode == 0, err[-3000:]
        assert "Traceback" not in err and "NumbaWarning" not in err, err[-3000:]
        results.append(json.loads(out.strip().splitlines()[-1]))
    pids = {r.pop("pid") for r in results}
    if prefix:
        assert pids == {1}  # the same process id in every writer
    assert all(r == results[0] for r in results)
    assert set(results[0]) == {str(n) for n in INTEGRATORS}
    files = _cache_files(cache)
    assert any(f.endswith(".nbi") for f in files) and not [f for f in files if ".tmp." in f]
    # the cache they wrote together is complete: one more process only reads it
    t0 = time.perf_counter()
    again = subprocess.run(args, capture_output=True, text=True, env=env, timeout=300)
    assert again.returncode == 0, again.stderr[-3000:]
    again_result = json.loads(again.stdout.strip().splitlines()[-1])
    again_result.pop("pid")
    assert again_result == results[0]
    assert _cache_files(cache) == files, "a process after them compiled again"
    assert time.perf_counter() - t0 < 60.0


RAY_DRIVER = textwrap.dedent("""
    import json, os, pathlib, sys
    import ray
    # every Ray worker of this job uses this driver's (empty) numba cache directory
    ray.init(address=sys.argv[1], runtime_env={"env_vars": {"NUMBA_CACHE_DIR": os.environ["NUMBA_CACHE_DIR"]}},
             log_to_driver=False, logging_level="ERROR")
    from tether_env.benchmark import EpisodeJob, run_episode, zero_policy
    from tether_env.env import prebuild_cache
    from tether_env.parallel import run_cases

    def files():
        root = pathlib.Path(os.environ["NUMBA_CACHE_DIR"])
        return {str(p): p.stat().st_mtime_ns for p in root.rglob("*") if p.is_file()}

    integrators = json.loads(sys.argv[2])
    kwargs = [{} if name is None else {"integrator": name} for name in integrators]
    jobs = [EpisodeJob("zero", zero_policy, {**json.loads(sys.argv[3]), **kwargs[k % len(kwargs)]}, 10_000)
            for k in range(8)]
    prebuild_cache()  # what run_cases does first; called here to see what the workers add
    before = files()
    episodes = run_cases(run_episode, jobs, prepare=prebuild_cache, backend="ray", progress=False)
    after = files()
    print(json.dumps({"returns": [e["return"] for e in episodes], "steps": [e["steps"] for e in episodes],
                      "prebuilt": len(before), "written_by_workers": sorted(k for k in after if after[k] != before.get(k))}))
""")


@pytest.mark.slow
@pytest.mark.timeout(1500)  # its subprocess may take up to 900 s, then the Ray workers run
def test_numba_cache_ray_workers(local_ray, tmp_path):
    """run_cases(backend="ray") with 8 items, workers and driver on an empty cache directory: the driver builds
    the cache before the tasks start, the workers only read it, and every episode succeeds."""
    cache = tmp_path / "numba_cache"
    cache.mkdir()
    res = subprocess.run([sys.executable, "-c", RAY_DRIVER, local_ray, json.dumps(list(INTEGRATORS)),
                          json.dumps(SHORT)], capture_output=True, text=True, timeout=900, cwd=ROOT,
                         env=_env_with_root(NUMBA_CACHE_DIR=str(cache)))
    assert res.returncode == 0, res.stderr[-3000:]
    out = json.loads(res.stdout.strip().splitlines()[-1])
    assert len(out["returns"]) == 8 and out["steps"][0] > 0 and len(set(out["steps"])) == 1
    assert out["prebuilt"] > 0
    assert out["written_by_workers"] == []
    # one seed: every worker's episode equals the first one with the same integrator
    n = len(INTEGRATORS)
    assert all(out["returns"][k] == out["returns"][k % n] for k in range(8))

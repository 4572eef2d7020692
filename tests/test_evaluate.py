"""The task benchmark harness (``python -m agents.evaluate --task NAME``): tasks, rows, JSON, bound, backends.

Tiny episodes (0.3 rad of orbit: 5 decisions of the current-only tasks) keep the file fast; the
bound is then solved on the spot (the shipped bounds are for the full episodes), and for the
full episodes the shipped bounds are read and checked against this run's reference.
"""
from __future__ import annotations

import json
import math
import os

import numpy as np
import pytest

from agents import evaluate
from agents.evaluate import main, score_policy, task_agents, task_benchmark
from agents.io import shipped_agents
from baselines.optimal import BOUND_NAME, load_bounds
from tether_env.benchmark import EpisodeJob, run_episode, task_markdown, zero_policy
from tether_env.benchmark.report import plotted_policies
from tether_env.benchmark.rows import seed_groups
from tether_env.benchmark.stats import rise_difference, t975
from tether_env.tasks import benchmark_tasks, task
from tether_env.tasks.seeds import EVALUATION, HELDOUT

HELDOUT_SEED0 = HELDOUT.first

TINY = ["--env-kwargs", "duration=0.3"]
EPISODE_KEYS = ("J_theta", "J_phi", "J_phi_theta", "J_I", "max_angle_deg", "final_angle_deg", "max_deflection_m",
                "final_length_m", "time_to_target_rad", "drag_impulse_Ns")


def test_list_tasks(capsys):
    main(["--list-tasks"])
    assert capsys.readouterr().out.split() == list(benchmark_tasks())


@pytest.mark.parametrize("name", ["nope", "case1"])
def test_bad_task_lists_the_tasks(name, capsys):
    with pytest.raises(SystemExit) as err:
        main(["--task", name, "--episodes", "1"])
    assert err.value.code == 2
    msg = capsys.readouterr().err
    assert repr(name) in msg
    for t in benchmark_tasks():
        assert t in msg


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    d = tmp_path_factory.mktemp("bench")
    out = main(["--task", "stationkeeping", "--episodes", "2", *TINY, "--json", str(d / "b.json"),
                "--markdown", str(d / "b.md"), "--plot", str(d / "b.png"), "--workers", "2"])
    return d, out


def test_tiny_run_writes_json_markdown_plot(tiny):
    d, out = tiny
    data = json.loads((d / "b.json").read_text())
    assert data == json.loads(json.dumps(out))
    meta = data.pop("_benchmark")
    assert meta["task"] == "stationkeeping" and meta["seeds"] == [HELDOUT_SEED0, HELDOUT_SEED0 + 1]
    assert meta["env_kwargs"] == json.loads(json.dumps(task("stationkeeping").env_kwargs(duration=0.3)))
    assert {"reference", "zero", BOUND_NAME} <= set(data)
    for name, row in data.items():
        keys = EPISODE_KEYS if not name.startswith(("optimal", "open_loop")) else ("J_theta", "J_phi", "J_I")
        for k in keys:
            assert isinstance(row[k], float) and isinstance(row[k + "_std"], float), (name, k)
        for k in ("failures", "success", "episodes"):
            assert isinstance(row[k], int), (name, k)
        assert isinstance(row["env_kwargs"], dict)
    assert data["reference"]["episodes"] == 2
    assert data["reference"]["env_kwargs"]["control_dt"] == 60.0
    md = (d / "b.md").read_text()
    assert "| policy |" in md and BOUND_NAME in md and "/ bound" in md
    assert (d / "b.png").stat().st_size > 10_000
    # the table names its seeds for what they are: held-out ones only from HELDOUT_SEED0 on
    assert f"2 held-out episodes (seeds {HELDOUT_SEED0}..{HELDOUT_SEED0 + 1})" in md
    assert "2 tuning episodes (seeds 20000..20001)" in task_markdown({**meta, "policies": data, "seeds": [20000, 20001]})


def test_tiny_run_bound_below_reference(tiny):
    _, out = tiny
    ref, bound = out["reference"], out[BOUND_NAME]
    assert bound["episodes"] == 2
    assert bound["J_phi_theta"] <= ref["J_phi_theta"]
    for s, v in bound["per_seed"].items():
        assert v <= ref["per_seed"][s]
    assert bound["J_I"] <= ref["J_I"] * (1 + 1e-6)  # within the reference's budget (float32 actions in the replay)
    assert ref["ratio_to_bound"] >= 1.0 and bound["ratio_to_bound"] == 1.0


def test_agents_scored_in_their_own_env(tiny):
    """The default agent, trained in its own kwargs (2 s, current and offset), keeps them and gets a
    reference there; agents trained in the task's kwargs are scored in the task's env, without one."""
    _, out = tiny
    agents = [k for k in out if k not in ("_benchmark", "reference", "zero", BOUND_NAME, "open_loop_optimal_flexible")
              and not k.startswith("reference_")]
    a = "ppo_residual_offset"
    if a not in agents:
        pytest.skip("the default agent is not shipped")
    for other in agents:
        if other != a and out[other]["env_kwargs"].get("control_dt") == 60.0:
            assert f"reference_in_{other}_env" not in out and out[other]["env_kwargs"]["duration"] == 0.3
    assert out[a]["env_kwargs"]["control_dt"] == 2.0 and out[a]["env_kwargs"]["duration"] == 0.3
    assert f"reference_in_{a}_env" in out
    assert out[a]["ratio_to_bound"] is None
    assert any(a in n and "own" in n for n in out["_benchmark"]["notes"])


def test_local_and_ray_agree():
    pytest.importorskip("ray")
    kw = dict(name="electrodynamic", episodes=1, overrides={"duration": 0.3}, agent_paths=[], bounds="compute",
              progress=False)
    local = task_benchmark(backend="local", workers=2, **kw)
    ray_ = task_benchmark(backend="ray", **kw)
    import ray

    ray.shutdown()
    assert set(local["policies"]) == set(ray_["policies"]) and BOUND_NAME in local["policies"]
    assert json.dumps(local["policies"], sort_keys=True) == json.dumps(ray_["policies"], sort_keys=True)


def test_shipped_bounds_are_read_and_match_the_reference():
    """Full episodes: the bound comes from data/bounds, its reference equals this run's, bound <= reference."""
    names = [n for n in benchmark_tasks() if load_bounds(n) is not None and n in ("stationkeeping", "electrodynamic")]
    if not names:
        pytest.skip("no shipped bounds")
    for name in names:
        res = task_benchmark(name, 2, agent_paths=[], bounds="shipped", workers=2, progress=False)
        rows = res["policies"]
        assert rows[BOUND_NAME]["source"] == "shipped"
        assert not any(n.startswith("WARNING") for n in res["notes"]), res["notes"]
        primary = task(name).primary_metric
        sign = -1.0 if task(name).maximize else 1.0
        for s, v in rows[BOUND_NAME]["per_seed"].items():
            assert sign * (v - rows["reference"]["per_seed"][s]) <= 0.0
        assert math.isfinite(rows["reference"]["ratio_to_bound"])
        assert primary in rows[BOUND_NAME]


@pytest.mark.filterwarnings("ignore::UserWarning")  # loading the shipped agent warns that it unpickles
def test_harness_episode_equals_evaluate_policy_on_the_training_stack():
    """The harness runs every policy on the plain environment; a saved agent carries its training stack
    (residual base law, observation entries, time feature, frozen statistics) inside its ``predict``.
    Its episodes equal those of ``evaluate_policy`` on the agent's own wrapped ``VecEnv``, metric for
    metric (the return to Monitor's rounding), for the reference, the zero policy and every shipped agent."""

    from agents.agent_policy import _LOADED, agent_factory
    from agents.training.evaluation import evaluate_agent, evaluate_reference, evaluate_zero
    from agents.evaluate import REFERENCE
    from agents.io import _resolve, read_config, shipped_agents
    from tether_env.benchmark import zero_policy

    cases = [("reference", REFERENCE,
              task("deployment").env_kwargs(duration=0.2)),
             ("zero", zero_policy, task("electrodynamic").env_kwargs(duration=0.3))]
    for path in shipped_agents():  # each in its own env kwargs, shortened
        kw = {**(read_config(_resolve(path)[0]).get("env_kwargs") or {}), "duration": 0.2}
        cases.append((path, agent_factory(path), kw))
    seed = HELDOUT_SEED0 + 3
    for kind, factory, kw in cases:
        a = run_episode(EpisodeJob("x", factory, kw, seed))
        if kind == "reference":
            b = evaluate_reference("TetherLibration-v0", kw, [seed], True, task_metrics=True)[0]
        elif kind == "zero":
            b = evaluate_zero("TetherLibration-v0", kw, [seed], task_metrics=True)[0]
        else:
            b = evaluate_agent(_LOADED[kind], [seed], kw, task_metrics=True)[0]
        assert a["return"] == pytest.approx(b["return"], abs=1e-6)  # Monitor rounds it to 6 decimals
        a.pop("return"), b.pop("return")
        assert a == b, kind


def test_every_evaluation_counts_the_tasks_successes():
    """``run_episodes`` judges each episode by the task's success criterion even without the task
    metrics, and ``summarize`` counts them: the reference damps the stationkeeping libration below
    2 deg (50 of 50 in the benchmark), while the mission current alone leaves the electrodynamic
    task's libration near 6 deg, beyond its 2 deg final limit."""
    from agents.training.evaluation import evaluate_reference, evaluate_zero, summarize

    seeds = EVALUATION.seeds(2)
    ref = evaluate_reference("TetherLibration-v0", task("stationkeeping").env_kwargs(), seeds, True)
    assert [e["success"] for e in ref] == [True, True] and summarize(ref)["successes"] == 2
    zero = evaluate_zero("TetherLibration-v0", task("electrodynamic").env_kwargs(), seeds[:1])
    assert zero[0]["success"] is False and summarize(zero)["successes"] == 0
    with_task = evaluate_zero("TetherLibration-v0", task("electrodynamic").env_kwargs(), seeds[:1], task_metrics=True)
    assert with_task[0]["success"] is False and with_task[0]["final_angle_deg"] > 2.0


def test_out_dir_and_all(tmp_path, capsys):
    """--out-dir names the three files after the task; --task all refuses single-file outputs."""
    main(["--task", "electrodynamic", "--episodes", "1", *TINY, "--bounds", "none",
          "--out-dir", str(tmp_path), "--workers", "1"])
    assert {p.name for p in tmp_path.iterdir()} == {"electrodynamic.json", "electrodynamic.md", "electrodynamic.png"}
    assert "### electrodynamic" in (tmp_path / "electrodynamic.md").read_text()
    with pytest.raises(SystemExit) as err:
        main(["--task", "all", "--json", str(tmp_path / "x.json")])
    assert err.value.code == 2 and "--out-dir" in capsys.readouterr().err


def test_seed_groups_interval():
    """Agents <base>_s<k> are grouped; the interval is Student's t across the seeds' means."""
    rows = {f"sac_x_s{k}": {"J_phi_theta": v, "failures": k, "episodes": 5, "ratio_to_reference": v / 0.04,
                            "ratio_to_bound": None}
            for k, v in enumerate([0.040, 0.042, 0.044])}
    rows["ppo_y_s0"] = {"J_phi_theta": 0.05, "failures": 0, "episodes": 5}
    g = seed_groups(rows, list(rows), "J_phi_theta")
    assert list(g) == ["sac_x"]  # a single seed is not a group
    assert g["sac_x"]["mean"] == pytest.approx(0.042)
    assert g["sac_x"]["half_width_95"] == pytest.approx(t975(2) * 0.002 / math.sqrt(3))
    assert g["sac_x"]["ratio_to_reference"]["mean"] == pytest.approx(1.05)
    assert "ratio_to_bound" not in g["sac_x"] and g["sac_x"]["failures"] == 3 and g["sac_x"]["episodes"] == 15


@pytest.mark.filterwarnings("ignore::UserWarning")  # loading the agent warns that it unpickles
def test_robust_task_scores_its_agents_on_the_nominal_task_too():
    """robust_stationkeeping: each agent also on the nominal task (the randomization, the tilted dipole,
    the sensor noise and the current lag all back at their defaults), and its cost rise."""
    import gymnasium as gym

    agents = task_agents("robust_stationkeeping")
    if not agents:
        pytest.skip("no shipped agent for robust_stationkeeping")
    name, path, _, origin = agents[0]
    assert origin.startswith("clone:") or origin.startswith("scratch")
    res = task_benchmark("robust_stationkeeping", 2, overrides={"duration": 0.3}, agent_paths=[path],
                         bounds="none", workers=2, progress=False)
    rows = res["policies"]
    nominal = rows[f"{name}_nominal"]
    made = gym.make("TetherLibration-v0", **nominal["env_kwargs"]).unwrapped.config
    want = gym.make("TetherLibration-v0", **task("stationkeeping").env_kwargs(duration=0.3)).unwrapped.config
    assert made == want
    robust = gym.make("TetherLibration-v0", **rows[name]["env_kwargs"]).unwrapped.config
    assert robust.randomize and robust.obs_noise_scale > 0 and robust.actuator_lag_s > 0
    rise = res["derived"]["agent_cost_rise_nominal_to_randomized"][name]
    assert rise == pytest.approx(rows[name]["J_phi_theta"] / nominal["J_phi_theta"] - 1.0)
    assert nominal["J_phi_theta"] != rows[name]["J_phi_theta"]  # the two tasks differ for the agent
    assert nominal["ratio_to_reference"] == pytest.approx(nominal["J_phi_theta"] / rows["reference_nominal"]["J_phi_theta"],
                                                          rel=1e-9)
    assert any("rises from the nominal task" in n for n in res["notes"])
    diff = res["derived"]["cost_rise_difference_to_reference"][name]
    ref_rise = res["derived"]["reference_cost_rise_nominal_to_randomized"]
    assert diff["difference"] == pytest.approx(rise - ref_rise, rel=1e-9, abs=1e-12)
    assert diff["low_95"] <= diff["difference"] <= diff["high_95"] and diff["seeds"] == 2


def test_rise_difference_interval_covers_the_true_difference():
    """The paired bootstrap interval of the rise difference: exact and of zero width when the agent is
    the reference; over synthetic benchmarks of 50 seeds, drawn from a population whose difference is
    known (computed on a million seeds), it covers that difference in about 95 % of them (binomial
    spread of 200 trials: 90-99 %); bad input is refused."""
    rng = np.random.default_rng(1)
    r_nom = rng.lognormal(np.log(0.036), 0.3, 50)
    r = r_nom * rng.lognormal(np.log(1.05), 0.03, 50)
    assert rise_difference(r, r_nom, r, r_nom, resamples=500) == (0.0, 0.0, 0.0)

    def draw(n, g):  # a seed's costs share its difficulty (the nominal cost); the agent is 2 % better nominally
        nom = g.lognormal(np.log(0.036), 0.3, n)
        ref = nom * g.lognormal(np.log(1.05), 0.03, n)
        a_nom = nom * g.lognormal(np.log(0.98), 0.01, n)
        return ref * g.lognormal(np.log(0.975), 0.01, n), a_nom, ref, nom

    big = draw(1_000_000, np.random.default_rng(2))
    truth = big[0].mean() / big[1].mean() - big[2].mean() / big[3].mean()
    g = np.random.default_rng(3)
    covered = 0
    for k in range(200):
        d, lo, hi = rise_difference(*draw(50, g), resamples=1000, seed=k)
        assert lo <= d <= hi
        covered += lo <= truth <= hi
    assert 180 <= covered <= 198
    with pytest.raises(ValueError, match="four per-seed arrays"):
        rise_difference(r[:3], r_nom, r, r_nom)
    with pytest.raises(ValueError, match="resamples must be >= 100"):
        rise_difference(r, r_nom, r, r_nom, resamples=10)


def test_task_figure_draws_one_line_per_policy_family():
    """Multi-seed agents by their first seed, no ``_nominal`` rows; single agents and baselines kept."""
    names = ["reference", "zero", "ppo_x_s0", "ppo_x_s1", "ppo_x_s2", "ppo_x_s0_nominal", "ppo_x_s1_nominal",
             "lone_s3", "ppo_residual_offset", "reference_nominal", BOUND_NAME]
    assert plotted_policies(names) == ["reference", "zero", "ppo_x_s0", "lone_s3", "ppo_residual_offset",
                                       "reference_nominal", BOUND_NAME]


@pytest.mark.filterwarnings("ignore::UserWarning")  # loading the agent warns that it unpickles
def test_no_baselines_leaves_out_the_hand_made_laws_only():
    """``baselines=False`` (``--no-baselines``): the task's rows without its hand-made laws, the agent's
    and the reference's episodes unchanged."""
    agent = os.path.join(os.path.dirname(__file__), os.pardir, "data", "agents", "ppo_retrieval_s0")
    kw = dict(seed0=20000, overrides={"duration": 0.2}, agent_paths=[agent], bounds="none", workers=2, progress=False)
    lean = task_benchmark("retrieval", 1, baselines=False, **kw)["policies"]
    full = task_benchmark("retrieval", 1, **kw)["policies"]
    assert set(full) - set(lean) == {"swing_retrieval", "receding_horizon"}
    assert {"reference", "zero", "ppo_retrieval_s0"} <= set(lean)
    for name in lean:
        assert lean[name]["per_seed"] == full[name]["per_seed"] and lean[name]["J_phi_theta"] == full[name]["J_phi_theta"]


def test_score_policy_is_the_policys_leaderboard_row():
    """``score_policy`` returns the row the full leaderboard gives the policy: the zero policy scored as a
    user's policy has the ``zero`` row's episodes, and its ratio is its mean over the reference's."""
    kw = dict(overrides={"duration": 0.3}, bounds="none", workers=2)
    row = score_policy(zero_policy, "stationkeeping", name="mine", episodes=2, **kw)
    full = task_benchmark("stationkeeping", 2, agent_paths=[], progress=False, **kw)["policies"]
    zero, ref = full["zero"], full["reference"]
    assert row["per_seed"] == zero["per_seed"] and row["J_phi_theta"] == zero["J_phi_theta"]
    assert row["ratio_to_reference"] == pytest.approx(np.mean(list(zero["per_seed"].values()))
                                                      / np.mean(list(ref["per_seed"].values())), rel=1e-12)
    assert row["ratio_to_bound"] is None and row["episodes"] == 2


def test_with_shipped_scores_the_shipped_agents_beside_the_ones_given(monkeypatch, tmp_path):
    """``--agent RUN`` replaces the shipped agents; ``--with-shipped`` scores both (each once)."""
    seen = []

    def fake_benchmark(name, episodes, seed0, overrides, agent_paths, *args, **kwargs):
        seen.append(list(agent_paths))
        return {"task": name, "policies": {}}

    monkeypatch.setattr(evaluate, "task_benchmark", fake_benchmark)
    monkeypatch.setattr(evaluate, "write_outputs", lambda res, *a: res)
    run = str(tmp_path / "run")
    main(["--task", "electrodynamic", "--agent", run])
    main(["--task", "electrodynamic", "--agent", run, "--with-shipped"])
    shipped = shipped_agents()
    assert seen[0] == [run]
    assert seen[1] == [run] + shipped and len(shipped) > 0
    main(["--task", "electrodynamic", "--agent", shipped[0], "--with-shipped"])
    assert seen[2] == shipped

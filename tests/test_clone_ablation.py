"""tools/clone_ablation.py: the privileged system observation reports the drawn system, and a
refit of a cloned run's demonstrations runs with the changes asked for."""
import math
import os
import sys

import gymnasium as gym
import numpy as np
import pytest

import tether_env  # noqa: F401  (registers TetherLibration-v0)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tools"))
from clone_ablation import RELATIVE, SystemFeature, ablation, main, scale_floor  # noqa: E402


def _features(task_name, seeds):
    from tether_env.tasks import task

    env = SystemFeature(gym.make("TetherLibration-v0", **task(task_name).env_kwargs(duration=0.1)))
    try:
        rows = []
        for s in seeds:
            obs, _ = env.reset(seed=s)
            first = obs[-SystemFeature.SIZE:].copy()
            obs, *_ = env.step(env.action_space.sample() * 0)
            np.testing.assert_array_equal(obs[-SystemFeature.SIZE:], first)  # one system per episode
            rows.append((first, env.unwrapped.sim.tether))
        return rows, env.unwrapped.config
    finally:
        env.close()


def test_system_feature_reports_the_drawn_system():
    """On the robust task: each relative entry is the drawn value's deviation over its half-width
    (EA, m2, density within +-20 %: in [-1, 1], spread over the range across 40 seeds), the angles'
    entries lie on the unit circle at the drawn angles; on the nominal task the relative entries are 0."""
    rows, cfg = _features("robust_stationkeeping", range(40))
    nominal = cfg.tether
    f = np.array([r[0] for r in rows])
    for k, name in enumerate(RELATIVE):
        drawn = np.array([getattr(t, name) for _, t in rows])
        np.testing.assert_allclose(f[:, k], (drawn / getattr(nominal, name) - 1.0) / cfg.randomize[name], rtol=1e-5)
        assert np.all(np.abs(drawn / getattr(nominal, name) - 1.0) <= 0.2 + 1e-12)
        assert f[:, k].min() < -0.5 and f[:, k].max() > 0.5  # uniform over +-1
    ra = np.radians([t.dipole_right_ascension_deg for _, t in rows])
    np.testing.assert_allclose(f[:, 4], np.cos(ra), atol=1e-6)
    np.testing.assert_allclose(f[:, 5], np.sin(ra), atol=1e-6)
    np.testing.assert_allclose(f[:, 6] ** 2 + f[:, 7] ** 2, 1.0, atol=1e-5)
    assert np.all(np.abs(f[:, 3]) <= 1.0 + 1e-6)
    rows, _ = _features("stationkeeping", range(3))
    for feats, _ in rows:
        np.testing.assert_array_equal(feats[:3], 0.0)


@pytest.mark.slow  # tens of seconds on 2 cores: the slow tier, which .ci/run also runs
def test_ablation_refits_a_cloned_run(tmp_path):
    """A cloned run refitted with the system observed, another scale and fit options, scored with a
    changed scoring env; errors name what is wrong."""
    from agents.training import TrainConfig, train

    out = str(tmp_path / "bc")
    config = train(TrainConfig(algo="ppo", task="robust_stationkeeping", seed=0, out=out, env_kwargs=["duration=0.5"],
                               hp=['imitation={"episodes": 2, "epochs": 2, "eval_every": 0, "workers": 1}'],
                               eval_episodes=0, final_episodes=0, checkpoint_freq=0, progress_bar=False,
                               tensorboard=False))
    # unchanged, the refit is the run's own fit: the same actor, data and normalization give its loss
    same = ablation(out, seeds=range(20000, 20001))
    assert same["train_loss"] == pytest.approx(config["imitation_result"]["evaluations"][-1]["train_loss"], rel=1e-5)
    r = ablation(out, observe_system=True, scale=1.0, net=[16], imitation={"epochs": 2},
                 env_kwargs={"obs_noise_scale": 0.0}, seeds=range(20000, 20002))
    assert r["episodes"] == 2 and 0 <= r["successes"] <= 2 and r["primary_metric"] == "J_phi_theta"
    assert r["scale"] == 1.0 and r["net"] == [16] and r["imitation"]["epochs"] == 2 and r["observe_system"]
    assert math.isfinite(r["J_phi_theta"]) and r["J_phi_theta"] > 0 and math.isfinite(r["train_loss"])
    assert 0.0 <= r["beyond_scale_fraction"] <= 1.0 and 0.0 <= r["scale_floor_loss"] <= r["train_loss"] + 1e-9
    train(TrainConfig(algo="ppo", task="stationkeeping", seed=0, out=str(tmp_path / "rl"), total_timesteps=8,
                      env_kwargs=["duration=0.1"], hp=["n_steps=8", "batch_size=8", "imitation=null"],
                      eval_episodes=0, final_episodes=0, checkpoint_freq=0, progress_bar=False, tensorboard=False))
    with pytest.raises(SystemExit, match="not a cloned agent"):
        ablation(str(tmp_path / "rl"))
    with pytest.raises(SystemExit):
        main([out, "--episodes", "0"])


def test_scale_floor_is_the_best_composition_within_the_range():
    """By hand: the reference at 0 and the optimum at 0.5 leave (0.5 - 0.3)^2 at scale 0.3 and
    nothing at scale 1; a reference at 0.9 and an optimum at 1 leave 0.05^2 at scale 0.05."""
    from types import SimpleNamespace

    d = SimpleNamespace(reference=np.array([[0.0], [0.9]]), optimal=np.array([[0.5], [1.0]]))
    assert scale_floor(d, 0.3) == pytest.approx({"beyond_scale_fraction": 0.5, "scale_floor_loss": 0.5 * 0.2 ** 2})
    assert scale_floor(d, 1.0) == pytest.approx({"beyond_scale_fraction": 0.0, "scale_floor_loss": 0.0})
    assert scale_floor(d, 0.05) == pytest.approx({"beyond_scale_fraction": 1.0,
                                                  "scale_floor_loss": 0.5 * (0.45 ** 2 + 0.05 ** 2)})

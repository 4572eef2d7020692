"""tools/learning_diagnostics.py: one decision's credit is the return's change when that decision alone is
replaced, measured against an episode flown from the reset with the decision replaced."""
import os
import sys

import gymnasium as gym
import numpy as np
import pytest

from baselines.controllers import make_controller
from tether_env import ENV_ID
from tether_env.tasks import task
from tether_env.tasks.seeds import TUNING

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tools"))
from learning_diagnostics import HORIZONS, credit_summary, decision_effects  # noqa: E402

KW = {"duration": 0.4}  # 7 decisions of 60 s


def _return_with(step, value, seed):
    """The return of the reference's episode with decision ``step`` replaced by ``value``, flown from the reset."""
    env = gym.make(ENV_ID, **task("stationkeeping").env_kwargs(**KW))
    policy = make_controller("reference", env.unwrapped.config, wave_absorbing=True)
    obs, _ = env.reset(seed=seed)
    total, k, done = 0.0, 0, False
    while not done:
        a, _ = policy.predict(obs, episode_start=np.array([k == 0]))
        if k == step:
            a = np.array([value], dtype=np.float32)
        obs, r, term, trunc, _ = env.step(a)
        total += float(r)
        done = term or trunc
        k += 1
    return total, k


def test_one_decision_replaced_changes_the_return_as_a_fresh_episode_says():
    seed = TUNING.first
    base, n = _return_with(-1, 0.0, seed)
    rows = decision_effects("stationkeeping", seed, [0, 3, n - 1], [-1.0, 1.0], shaping=1.0, env_kwargs=KW)
    assert len(rows) == 6
    for r in rows:
        alt, _ = _return_with(r["step"], r["value"], seed)
        assert r["dR"] == pytest.approx(alt - base, rel=1e-9, abs=1e-15)
        assert set(r["dR_within"]) == set(HORIZONS) and "dr_shaped" in r
    last = [r for r in rows if r["step"] == n - 1]
    for r in last:  # nothing follows the last decision
        assert r["dR"] == pytest.approx(r["dr"], rel=1e-12) == r["dR_within"][1]
    ref3 = next(r["reference_action"] for r in rows if r["step"] == 3)
    same = decision_effects("stationkeeping", seed, [3], [ref3], env_kwargs=KW)
    assert same[0]["dR"] == 0.0  # the reference's own decision changes nothing


def test_credit_summary_of_known_rows():
    rows = [{"dR": -2.0, "dr": -1.0, "dr_shaped": 1.0, "dR_within": {h: -1.0 for h in HORIZONS}},
            {"dR": 4.0, "dr": -1.0, "dr_shaped": 2.0, "dR_within": {h: 4.0 for h in HORIZONS}},
            {"dR": 0.0, "dr": 0.0, "dr_shaped": 0.0, "dR_within": {h: 0.0 for h in HORIZONS}}]
    s = credit_summary(rows, [1.0, 3.0])
    assert s["decisions"] == 2 and s["median_abs_dR"] == 3.0
    assert s["share_within"][1] == pytest.approx(0.75)  # median of 0.5 and 1
    assert s["immediate_sign_agrees"] == 0.5 and s["shaped_sign_agrees"] == 0.5
    assert s["return_std"] == pytest.approx(np.sqrt(2.0)) and s["median_abs_dR_over_return_std"] == pytest.approx(
        3.0 / np.sqrt(2.0))


def test_reward_terms_split_the_return():
    """Bookkeeping (holds by the reward's definition): the weighted terms sum to the return, and the
    reference spends current, so its current term is negative."""
    from learning_diagnostics import _reference, episode
    e = episode("stationkeeping", TUNING.first, _reference, env_kwargs=KW)
    assert sum(e["reward_terms"].values()) == pytest.approx(e["return"], rel=1e-9)
    assert e["reward_terms"]["current"] < 0.0 and e["reward_terms"]["phi"] < 0.0


def test_a_swapped_channel_is_the_references_and_the_other_the_agents():
    """``swap``: the agent's action with one channel the reference's at the same observation."""
    from learning_diagnostics import _reference, swapped

    class Constant:  # an "agent" far from the reference on both channels
        def predict(self, obs, state=None, episode_start=None, deterministic=True):
            return np.full(2, 0.123, dtype=np.float32), None

    env = gym.make(ENV_ID, **task("deployment").env_kwargs(duration=0.1))
    config = env.unwrapped.config
    obs, _ = env.reset(seed=TUNING.first)
    ref, _ = _reference(config).predict(obs, episode_start=np.array([True]))
    for channel in (0, 1):
        a, _ = swapped(lambda c: Constant(), channel)(config).predict(obs, episode_start=np.array([True]))
        assert a[channel] == np.float32(ref[channel]) and a[1 - channel] == np.float32(0.123)
    assert not np.allclose(ref, 0.123)
    # another partner: the swing retrieval law's tension on the retrieval
    from learning_diagnostics import _controller

    env = gym.make(ENV_ID, **task("retrieval").env_kwargs(duration=0.1))
    config = env.unwrapped.config
    obs, _ = env.reset(seed=TUNING.first)
    law, _ = _controller("swing_retrieval")(config).predict(obs, episode_start=np.array([True]))
    a, _ = swapped(lambda c: Constant(), 1, _controller("swing_retrieval"))(config).predict(
        obs, episode_start=np.array([True]))
    assert a[1] == np.float32(law[1]) and a[0] == np.float32(0.123) and law[1] != np.float32(0.123)

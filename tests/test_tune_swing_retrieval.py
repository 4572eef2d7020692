"""The swing-law gain study (tools/tune_swing_retrieval.py): its search space, its seed rules, its scores."""
import csv
import json
import os
import sys

import gymnasium as gym
import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tools"))

import tether_env  # noqa: E402,F401
import tune_swing_retrieval as tsr  # noqa: E402
from baselines.swing_retrieval import SwingRetrievalGains, SwingRetrievalPolicy  # noqa: E402
from tether_env.tasks import episode_metrics, task  # noqa: E402


def test_factors_scale_the_defaults_within_the_allowed_ranges():
    d = SwingRetrievalGains()
    assert tsr.gains_from_factors({k: 1.0 for k in tsr.TUNED}) == {k: getattr(d, k) for k in tsr.TUNED}
    g = tsr.gains_from_factors({"swing_angle": 3.0, "phase_depth": 3.0, "max_rate": 1.2, "tension_floor": 3.0})
    assert g["swing_angle"] == 1.2 and g["phase_depth"] == 4.0 and g["tension_floor"] == 1.0  # the allowed maxima
    assert g["max_rate"] == pytest.approx(0.65 * 1.2)
    assert "rate_scale" not in tsr.TUNED
    SwingRetrievalGains(**tsr.gains_from_factors({k: 1.35 for k in tsr.TUNED}))  # valid at the space's corner


def test_heldout_and_overlapping_seeds_are_refused(tmp_path):
    with pytest.raises(SystemExit, match="held-out"):
        tsr.main(["--seed0", "999990", "--episodes", "20", "--out", str(tmp_path)])
    with pytest.raises(SystemExit, match="validation seeds 1000000"):
        tsr.main(["--validate-seed0", "1000000", "--out", str(tmp_path)])
    with pytest.raises(SystemExit, match="overlap"):
        tsr.main(["--seed0", "20000", "--validate-seed0", "20050", "--episodes", "100", "--out", str(tmp_path)])
    with pytest.raises(SystemExit, match="--width must be > 1"):
        tsr.main(["--width", "1", "--out", str(tmp_path)])


def _plain_episode(seed, **gains):
    """The law stepped by hand on the retrieval benchmark env, scored by the task's own metrics."""
    spec = task("retrieval")
    env = gym.make("TetherLibration-v0", **spec.env_kwargs())
    law = SwingRetrievalPolicy(env.unwrapped.config, **gains)
    obs, info = env.reset(seed=seed)
    keys = ("time_s", "theta", "phi", "current", "control_current", "length", "deflection", "impulse")
    hist = {k: [info[k]] for k in keys}
    terminated = truncated = False
    while not (terminated or truncated):
        obs, _, terminated, truncated, info = env.step(law.action(obs))
        for k in keys:
            hist[k].append(info[k])
    env.close()
    return episode_metrics({k: np.asarray(v, dtype=float) for k, v in hist.items()}, spec, bool(terminated))


def test_score_is_the_laws_own_episode_and_uses_the_gains():
    seeds = [20000, 20001]
    plain = [_plain_episode(s) for s in seeds]
    res = tsr.score({}, seeds, workers=1)
    assert res["episodes"] == 2
    assert res["successes"] == sum(e["success"] for e in plain)
    assert res["time_to_target_rad"] == pytest.approx(np.mean([e["time_to_target_rad"] for e in plain]), rel=1e-12)
    slower = tsr.score({"max_rate": 0.3}, seeds[:1], workers=1)
    assert slower["time_to_target_rad"] == pytest.approx(_plain_episode(20000, max_rate=0.3)["time_to_target_rad"])
    assert slower["time_to_target_rad"] > plain[0]["time_to_target_rad"]


def test_a_small_study_writes_its_trials_and_validates_the_defaults(tmp_path, capsys):
    out = tmp_path / "study"
    summary = tsr.main(["--trials", "2", "--episodes", "2", "--validate-top", "1", "--workers", "1",
                        "--no-progress-bar", "--out", str(out)])
    with open(out / "trials.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert [int(r["trial"]) for r in rows] == [0, 1]
    d = SwingRetrievalGains()
    assert all(float(rows[0][k]) == pytest.approx(getattr(d, k)) for k in tsr.TUNED)  # trial 0: the defaults
    assert any(float(rows[1][k]) != pytest.approx(getattr(d, k)) for k in tsr.TUNED)
    saved = json.loads((out / "study.json").read_text())
    assert saved["tuning_seeds"] == [20000, 20001] and saved["validation_seeds"] == [30000, 30001]
    assert saved["defaults"]["tuning"]["successes"] == int(rows[0]["successes"])
    assert saved["defaults"]["validation"] == tsr.score({}, [30000, 30001], workers=1)
    assert any(v["trial"] == 0 for v in summary["validated"])
    assert (out / "study.png").stat().st_size > 0
    assert "(defaults)" in capsys.readouterr().out
    (out / "study.png").unlink()
    assert tsr.main(["--replot", "--out", str(out)]) == saved  # redrawn from the files, nothing run
    assert (out / "study.png").stat().st_size > 0
    with pytest.raises(SystemExit, match="study.json"):
        tsr.main(["--replot", "--out", str(tmp_path / "none")])

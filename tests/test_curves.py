"""Learning curves across training seeds (agents.curves): the interval and the figure."""
import math

import numpy as np
import pytest
import yaml
from scipy import stats

from agents.curves import main, plot_learning_curves, seed_interval, t975


@pytest.mark.parametrize("df", [1, 2, 4, 9, 30])
def test_t_quantiles_match_scipy(df):
    assert t975(df) == pytest.approx(stats.t.ppf(0.975, df), abs=6e-4)


def test_interval_matches_scipy_and_edge_cases():
    x = [0.041, 0.038, 0.044]
    m, h = seed_interval(x)
    lo, hi = stats.t.interval(0.95, len(x) - 1, loc=np.mean(x), scale=stats.sem(x))
    assert m == pytest.approx(np.mean(x)) and h == pytest.approx((hi - lo) / 2, rel=1e-3)
    m1, h1 = seed_interval([0.5])
    assert m1 == 0.5 and math.isnan(h1)
    with pytest.raises(ValueError, match="at least one"):
        seed_interval([])
    with pytest.raises(ValueError, match="df must be at least 1"):
        t975(0)


def _run(tmp_path, name, finals):
    d = tmp_path / name
    d.mkdir()
    evals = [{"timesteps": 1000 * (k + 1), "J_phi_theta": v, "J_I": 10.0} for k, v in enumerate(finals)]
    (d / "config.yaml").write_text(yaml.safe_dump({"evaluations": evals, "training_wall_time_s": 12.0,
                                                   "reference_eval": {"J_phi_theta": 0.036}}))
    return str(d)


def test_plot_and_summary(tmp_path, capsys):
    runs = [_run(tmp_path, f"s{k}", [0.1, 0.05, 0.04 + 0.001 * k]) for k in range(3)]
    out = tmp_path / "curves.png"
    res = main([*runs, "--out", str(out)])
    assert out.stat().st_size > 10_000
    assert res["final"] == [0.04, 0.041, 0.042] and res["reference"] == 0.036
    assert res["mean"] == pytest.approx(0.041) and res["half_width_95"] == pytest.approx(t975(2) * 0.001 / math.sqrt(3))
    assert "mean 0.041" in capsys.readouterr().out


def test_not_a_run_directory(tmp_path):
    with pytest.raises(FileNotFoundError, match="config.yaml"):
        plot_learning_curves([str(tmp_path)], str(tmp_path / "x.png"))
    run = _run(tmp_path, "old", [0.1, 0.05])  # a run evaluated before a column existed
    with pytest.raises(ValueError, match="no 'successes'; they have J_I, J_phi_theta, timesteps"):
        plot_learning_curves([run], str(tmp_path / "x.png"), metric="successes")
    with pytest.raises(SystemExit):
        main([str(tmp_path), "--out", str(tmp_path / "x.png")])


def test_curves_along_the_cloning_epochs(tmp_path):
    """``x="epoch"`` reads the behaviour cloning's evaluations (rows without a closed-loop score are
    skipped); a run without them is refused with a message saying so."""
    runs = []
    for k in range(3):
        d = tmp_path / f"bc{k}"
        d.mkdir()
        rows = [{"epoch": 1, "train_loss": 0.01}, {"epoch": 50, "train_loss": 0.004, "J_phi_theta": 0.037},
                {"epoch": 100, "train_loss": 0.003, "J_phi_theta": 0.035 + 0.001 * k}]
        (d / "config.yaml").write_text(yaml.safe_dump({"evaluations": [{"timesteps": 0, "J_phi_theta": 0.035}],
                                                       "imitation_result": {"evaluations": rows},
                                                       "reference_eval": {"J_phi_theta": 0.036}}))
        runs.append(str(d))
    res = plot_learning_curves(runs, str(tmp_path / "bc.png"), x="epoch")
    assert res["final"] == pytest.approx([0.035, 0.036, 0.037]) and res["mean"] == pytest.approx(0.036)
    plain = _run(tmp_path, "rl", [0.1, 0.05])
    with pytest.raises(ValueError, match="no behaviour-cloning evaluations"):
        plot_learning_curves([plain], str(tmp_path / "x.png"), x="epoch")
    with pytest.raises(ValueError, match="x must be one of"):
        plot_learning_curves([plain], str(tmp_path / "x.png"), x="wall")


def test_a_resumed_run_continues_the_curve_of_the_run_it_resumed_from(tmp_path):
    first = _run(tmp_path, "first", [0.1, 0.05, 0.045, 0.044])  # evaluated at 1000..4000 steps
    d = tmp_path / "resumed"
    d.mkdir()
    evals = [{"timesteps": 2000 + 1000 * k, "J_phi_theta": v, "J_I": 10.0} for k, v in ((1, 0.04), (2, 0.039))]
    (d / "config.yaml").write_text(yaml.safe_dump({
        "evaluations": evals, "resume": f"{first}/checkpoints/rl_model_2000_steps.zip",
        "reference_eval": {"J_phi_theta": 0.036}}))
    res = plot_learning_curves([str(d)], str(tmp_path / "x.png"))
    assert res["final"] == [0.039]
    from agents.curves import read_run
    rows = read_run(str(d))["evaluations"]
    assert [e["timesteps"] for e in rows] == [1000, 2000, 3000, 4000]  # the first run's after 2000 left out
    assert [e["J_phi_theta"] for e in rows] == [0.1, 0.05, 0.04, 0.039]

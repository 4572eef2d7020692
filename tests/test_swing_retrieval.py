"""The swing-retrieval law (baselines.swing_retrieval) against the rigid model's physics.

Independent facts: the constant-angle retrieval relation of Eq. 1 (a tether swung to ``theta_s``
reels in at ``lambda'/lambda = -(3/4) sin 2 theta_s`` while the gravity-gradient torque holds it),
the adiabatic growth of the out-of-plane swing as ``1/lambda`` under a steady reel-in (Eq. 2) and
its absence under the phase-timed reel, the sign of the Lorentz torques' power (Eqs. 12-13, from
the rigid simulator's own implementation), and the retrieval itself on the flexible model.
"""
import math

import gymnasium as gym
import numpy as np
import pytest

from tether_env import ENV_ID
from baselines.swing_retrieval import SwingRetrievalGains, SwingRetrievalPolicy, swing_retrieval_controls
from tether_env.core.rigid import generalized_forces
from tether_env.tasks.seeds import EVALUATION

RETRIEVAL = {"task": "retrieval", "control_dt": 10.0, "actuators": ["current", "tension"]}


def _rigid_run(initial, until_length, **gains):
    """Step the rigid retrieval env under the law from ``initial`` until the length is ``until_length``;
    rows of ``(w t, theta, theta', phi, phi', length)`` (rates per rad of orbit)."""
    env = gym.make(ENV_ID, model="rigid", **RETRIEVAL)
    law = SwingRetrievalPolicy(env.unwrapped.config, **gains)
    codec = env.unwrapped.config.codec
    w = env.unwrapped.config.tether.orbit_rate
    obs, info = env.reset(seed=0, options={"initial": initial})
    rows = []
    while True:
        d = codec.decode(obs)
        rows.append((info["time_s"] * w, d["theta"], d["theta_rate"] / w, d["phi"], d["phi_rate"] / w, info["length"]))
        if info["length"] <= until_length:
            break
        obs, _r, terminated, truncated, info = env.step(law(obs))
        assert not terminated, info.get("termination_reason")
        if truncated:
            break
    env.close()
    return np.array(rows)


def test_a_swung_tether_reels_in_at_the_constant_angle_rate_of_eq1():
    swing = 0.4
    rate = -0.75 * math.sin(2 * swing)  # lambda'/lambda per rad of orbit at theta = theta_s, theta' = 0
    initial = {"theta_deg": math.degrees(swing), "theta_rate": 0.0, "phi_deg": 0.0, "phi_rate": 0.0,
               "length_m": 20000.0, "length_rate_mps": rate * 20000.0 * 1.1e-3}
    rows = _rigid_run(initial, 5000.0, swing_angle=swing, max_rate=5.0, phase_depth=0.0, current_fraction=0.0)
    tau, theta, theta_rate, length = rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 5]
    # the law holds the swing near theta_s (the range-rate servo's steady error leaves it a few degrees off)
    assert np.max(np.abs(theta - swing)) < math.radians(5.0)
    assert np.max(np.abs(theta_rate)) < 0.05
    # step by step, the rigid model's reel rate and swing angle obey Eq. 1 with theta'' ~ 0:
    # -2 (lambda'/lambda)(theta' + 1) = 3 sin theta cos theta
    u = np.diff(np.log(length)) / np.diff(tau)
    mid = 0.5 * (theta[1:] + theta[:-1])
    mid_rate = 0.5 * (theta_rate[1:] + theta_rate[:-1])
    late = tau[1:] > tau[0] + 2.0
    predicted = -0.75 * np.sin(2 * mid[late]) / (1.0 + mid_rate[late])
    assert np.max(np.abs(u[late] / predicted - 1.0)) < 0.05


def _amplitude_ratio(depth):
    """Out-of-plane amplitude at 10 km over the one at 20 km (``A^2 = phi^2 + phi'^2 / Omega^2``, Eq. 2),
    reeling in at 0.1 rad of swing (about 1.3 out-of-plane periods from 20 to 10 km)."""
    swing = 0.1
    initial = {"theta_deg": math.degrees(swing), "theta_rate": 0.0, "phi_deg": 3.0, "phi_rate": 0.0,
               "length_m": 20000.0, "length_rate_mps": -0.75 * math.sin(2 * swing) * 20000.0 * 1.13e-3}
    rows = _rigid_run(initial, 10000.0, swing_angle=swing, max_rate=5.0, phase_depth=depth, current_fraction=0.0,
                      phase_amplitude=1e-3)
    theta, theta_rate, phi, phi_rate, length = rows[:, 1], rows[:, 2], rows[:, 3], rows[:, 4], rows[:, 5]
    assert length[-1] <= 10000.0
    omega2 = (theta_rate + 1.0) ** 2 + 3.0 * np.cos(theta) ** 2
    amplitude = np.sqrt(phi ** 2 + phi_rate ** 2 / omega2)
    return amplitude[-5:].mean() / amplitude[0]


def test_a_steady_reel_in_pumps_the_out_of_plane_swing_as_one_over_the_length_eq2():
    # phi'' = -2 Gamma_1 (lambda'/lambda) phi' - Omega^2 phi: the amplitude grows as lambda^-Gamma_1,
    # Gamma_1 = (m2 + m_t/2)/(m2 + m_t/3) = 1.016 at 20 km: 2.02 for a halved length
    assert _amplitude_ratio(0.0) == pytest.approx(2.02, rel=0.05)


def test_reeling_in_at_the_turning_points_does_not_pump_it():
    assert _amplitude_ratio(2.0) < 1.3


def test_the_current_does_negative_work_on_the_librations_eqs_12_13():
    rng = np.random.default_rng(1)
    gains = SwingRetrievalGains()
    for _ in range(200):
        th, ph = rng.uniform(-1.0, 1.0, 2)
        thr, phr = rng.normal(0.0, 2e-3, 2)
        field = rng.normal(0.0, 3e-5, 3)
        current, _t = swing_retrieval_controls(th, thr, ph, phr, 5000.0, 0.0, tuple(field), 1.13e-3, 200.0, 1e-3,
                                               400.0, 10.0, 34.9, 1.75, 20.0, gains)
        q_th, q_ph = generalized_forces(th, ph, 5000.0, current, *field)
        assert abs(current) <= 0.5 * 1.75 + 1e-12
        assert q_th * thr + q_ph * phr <= 1e-18


def test_it_retrieves_the_flexible_tether_on_tuning_seeds():
    # The closed loop is chaotic late in the retrieval: one seed's time to target moves by a radian
    # with the step or the Newton tolerance (18.3 rad at 1 s, 16.6 at 0.25 s on the second seed), and
    # a seed near the 20 rad limit can flip. A count over four seeds (seven of seven arrive at 1 s
    # on tuning seeds 1-7, 16.6-19.6 rad) tests the law, not the round-off.
    from agents.training.evaluation import reference_venv, run_episodes
    from tether_env.tasks import task

    venv = reference_venv(ENV_ID, task("retrieval").env_kwargs())
    try:
        episodes = run_episodes(SwingRetrievalPolicy(venv.envs[0].unwrapped.config), venv,
                                [EVALUATION.first + k for k in range(1, 5)], task_metrics=True)
    finally:
        venv.close()
    arrived = [ep for ep in episodes if ep["success"]]
    assert len(arrived) >= 3, [(ep["time_to_target_rad"], ep.get("success_reason")) for ep in episodes]
    for ep in arrived:
        assert ep["time_to_target_rad"] < 20.0
        assert ep["max_angle_deg"] < 60.0


def test_bad_input_is_refused_with_the_parameter_named():
    env = gym.make(ENV_ID, model="rigid", **RETRIEVAL)
    with pytest.raises(ValueError, match="swing_angle"):
        SwingRetrievalPolicy(env.unwrapped.config, swing_angle=2.0)
    with pytest.raises(ValueError, match="unknown gain"):
        SwingRetrievalPolicy(env.unwrapped.config, swing=0.5)
    with pytest.raises(ValueError, match="tension"):
        SwingRetrievalPolicy(gym.make(ENV_ID, model="rigid", task="retrieval",
                                      actuators=["current"]).unwrapped.config)


def test_a_zero_residual_around_the_swing_law_is_the_swing_law():
    from agents.residual import ResidualWrapper, make_reference

    env = gym.make(ENV_ID, model="rigid", **RETRIEVAL)
    wrapped = ResidualWrapper(gym.make(ENV_ID, model="rigid", **RETRIEVAL), scale=0.3,
                              base="swing_retrieval")
    law = SwingRetrievalPolicy(env.unwrapped.config)
    obs, _ = env.reset(seed=3)
    wobs, _ = wrapped.reset(seed=3)
    for _ in range(50):
        obs, *_ = env.step(law(obs))
        wobs, _r, _te, _tr, info = wrapped.step(np.zeros(wrapped.action_space.shape, dtype=np.float32))
        assert np.array_equal(obs, wobs)
    assert np.array_equal(info["applied_action"], info["reference_action"])
    with pytest.raises(ValueError, match="base must be one of"):
        make_reference(env, base="mission")


def test_the_step_convergence_tool_scores_as_the_benchmark_harness():
    import importlib.util
    import os

    from agents.training.evaluation import reference_venv, run_episodes
    from tether_env.tasks import task

    path = os.path.join(os.path.dirname(__file__), os.pardir, "tools", "step_convergence.py")
    spec = importlib.util.spec_from_file_location("step_convergence", path)
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    out = tool.main(["--seeds", "1", "--seed0", str(EVALUATION.first + 1), "--steps", "1", "--workers", "1"])
    venv = reference_venv(ENV_ID, task("retrieval").env_kwargs())
    try:
        [ep] = run_episodes(SwingRetrievalPolicy(venv.envs[0].unwrapped.config), venv, [EVALUATION.first + 1], task_metrics=True)
    finally:
        venv.close()
    assert out[1.0][EVALUATION.first + 1]["success"] == ep["success"]
    assert out[1.0][EVALUATION.first + 1]["primary"] == ep["time_to_target_rad"]

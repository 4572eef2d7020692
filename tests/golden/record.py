"""Record reference trajectories of the environment and the simulators (``trajectories.npz``).

    python tests/golden/record.py            # writes tests/golden/trajectories.npz

The stored file was produced by this script on the code as it was before the package's layout
was reorganised (commit dccfda4); ``tests/test_golden.py`` replays the same seeds and actions on
the current code and demands bit-identical observations, rewards, flags and info values. Each
case is a function of the public API only, so the script runs on both layouts.

One case was recorded again since, on purpose: ``flex_tilted_n20_noise_damped`` (axial damping with
the reel running), after the Kelvin-Voigt strain rate came to include the deployer element's
natural-length rate (CHANGELOG, "Fixed"); every other case is the original recording.
"""
from __future__ import annotations

import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
N_STEPS = 240

# (name, env kwargs, reset seed, action source, steps)
ENV_CASES = [
    ("flex_station_default", {}, 0, "random", N_STEPS),
    ("flex_deploy_dt2", {"scenario": "deployment", "control_dt": 2.0}, 1, "random", N_STEPS),
    ("flex_retrieval_cur_off_dt05", {"scenario": "retrieval", "actuators": ["current", "offset"], "control_dt": 0.5},
     2, "random", N_STEPS),
    ("flex_tilted_n20_noise_damped", {"dipole": "tilted", "inclination_deg": 30.0, "n_elements": 20,
                                      "obs_noise_scale": 0.1, "axial_damping": 1000.0, "tension_max": 30.0}, 3,
     "random", N_STEPS),
    ("flex_short_episodes_dt10", {"control_dt": 10.0, "duration": 0.2}, 4, "random", 60),
    ("flex_reference_policy", {"actuators": ["current", "offset"], "control_dt": 2.0}, 5, "reference", N_STEPS),
    ("flex_deploy_reference", {"scenario": "deployment"}, 6, "reference", N_STEPS),
    ("rigid_station", {"model": "rigid"}, 7, "random", N_STEPS),
    ("rigid_deploy_dt10", {"model": "rigid", "scenario": "deployment", "control_dt": 10.0}, 8, "random", N_STEPS),
    ("rigid_retrieval_reference", {"model": "rigid", "scenario": "retrieval", "control_dt": 5.0}, 9, "reference",
     N_STEPS),
]
INFO_FLOATS = ("time_s", "theta", "phi", "theta_rate", "phi_rate", "length", "length_rate", "current", "tension",
               "energy", "target_length", "cost_theta", "cost_phi", "cost_current", "cost_length", "cost_deflection")
INFO_ARRAYS = ("offset", "attachment_angle", "deflection")


def _has_integrator_option() -> bool:
    from dataclasses import fields

    from tether_env.sim.params import NumericsParams

    return "integrator" in {f.name for f in fields(NumericsParams)}


def _layout_kwargs(kwargs: dict) -> dict:
    """The kwargs in this layout's names: ``task`` (``scenario`` before the task registry), and the
    explicit integrator the recording was made with (the only one before the option existed)."""
    import tether_env

    kwargs = dict(kwargs)
    if "scenario" in kwargs and hasattr(tether_env, "task"):
        kwargs["task"] = kwargs.pop("scenario")
    if kwargs.get("model", "flexible") == "flexible" and _has_integrator_option():
        kwargs["integrator"] = "explicit"
    return kwargs


def _preset(name: str):
    import tether_env

    return tether_env.task(name) if hasattr(tether_env, "task") else tether_env.preset(name)


def run_env_case(kwargs: dict, seed: int, source: str, steps: int) -> dict:
    """Observations, rewards, flags and info values of ``steps`` steps (resetting at episode ends)."""
    import gymnasium as gym

    import tether_env  # noqa: F401  (registers the id)

    env = gym.make("TetherLibration-v0", **_layout_kwargs(kwargs))
    rng = np.random.default_rng(seed)
    obs, info = env.reset(seed=seed)
    policy = None
    if source == "reference":
        from baselines import ReferencePolicy

        policy = ReferencePolicy(env.unwrapped.config)
    rows = {k: [] for k in ("obs", "reward", "terminated", "truncated", "action", *INFO_FLOATS, *INFO_ARRAYS)}
    for _ in range(steps):
        if policy is None:
            action = rng.uniform(-1.0, 1.0, env.action_space.shape).astype(np.float32)
        else:
            action = policy.predict(obs)[0]
        obs, reward, terminated, truncated, info = env.step(action)
        rows["obs"].append(obs)
        rows["action"].append(action)
        rows["reward"].append(reward)
        rows["terminated"].append(terminated)
        rows["truncated"].append(truncated)
        for k in INFO_FLOATS:
            rows[k].append(info[k])
        for k in INFO_ARRAYS:
            rows[k].append(info[k])
        if terminated or truncated:
            obs, info = env.reset()
    env.close()
    return {k: np.asarray(v) for k, v in rows.items()}


def run_simulator_case(model: str, preset_name: str) -> dict:
    """The simulator API: a preset advanced under piecewise-constant controls, measured each interval."""
    from tether_env import make_simulator

    p = _preset(preset_name)
    numerics = p.numerics.replace(integrator="explicit") if _has_integrator_option() else p.numerics
    sim = make_simulator(model, tether=p.tether, numerics=numerics, initial=p.initial)
    rng = np.random.default_rng(11)
    out = {k: [] for k in ("theta", "phi", "length", "tension", "energy", "deflection", "chord_length", "range_rate")}
    for _ in range(80):
        current = float(rng.uniform(-1.75, 1.75))
        tension = None if preset_name == "case2" else float(rng.uniform(0.0, 30.0))
        vel = tuple(float(v) for v in rng.uniform(-3.0, 3.0, 2))
        st = sim.advance(5.0, current=current, tension=tension, attachment_velocity=vel)
        if not st.ok:
            break
        m = sim.measure()
        for k in out:
            out[k].append(getattr(m, k))
    if model == "flexible":
        out["positions"] = [sim.node_positions()]
        budget = sim.energy_budget()
        out["budget"] = [[budget[k] for k in ("lorentz", "attachment", "reel", "events", "delta_energy")]]
    return {k: np.asarray(v) for k, v in out.items()}


SIM_CASES = [("sim_flex_case2", "flexible", "case2"), ("sim_flex_deployment", "flexible", "deployment"),
             ("sim_rigid_retrieval", "rigid", "retrieval")]


def record_all() -> dict:
    data = {}
    for name, kwargs, seed, source, steps in ENV_CASES:
        for k, v in run_env_case(kwargs, seed, source, steps).items():
            data[f"{name}/{k}"] = v
    for name, model, pre in SIM_CASES:
        for k, v in run_simulator_case(model, pre).items():
            data[f"{name}/{k}"] = v
    return data


if __name__ == "__main__":
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "trajectories.npz")
    np.savez_compressed(path, **record_all())
    print(f"wrote {path}")

"""One success rule: the training costs that follow a task's success criterion (``agents.envs``:
``vec_success_cost``'s flags, ``vec_final_length_penalty``, ``FinalAnglePenalty``) use the criterion's
own predicates, so that they agree with ``SuccessCriterion.evaluate`` and ``episode_metrics`` on
recorded episodes and at the limits themselves."""
from __future__ import annotations

import numpy as np
import pytest


def _success_flags(crit, infos):
    """The per-step flags of ``agents.envs.vec_success_cost`` over the step infos of one episode."""
    from agents.envs import success_cost_flags

    reached = broken = False
    out = []
    for info in infos:
        reached, broken = success_cost_flags(crit, info, reached, broken)
        out.append((reached, broken))
    return np.array(out, dtype=bool).reshape(-1, 2)


def _check_flags_against_the_rule(spec, history, terminated):
    """The flags after each step agree with :meth:`SuccessCriterion.limit_broken` and
    :meth:`~SuccessCriterion.arrival_mask` on the history (its sample 0 the reset, seen by no step), and the
    flags at the end with :meth:`~SuccessCriterion.evaluate` and ``episode_metrics``'s time to the target."""
    from tether_env.tasks import episode_metrics

    crit = spec.success
    keys = ("theta", "phi", "deflection", "length")
    infos = [{**{k: history[k][j] for k in keys}, "target_length": spec.target_length}
             for j in range(1, len(history["time_s"]))]
    flags = _success_flags(crit, infos)
    broken_at = crit.limit_broken(history["theta"], history["phi"], history["deflection"])
    arrived_at = crit.arrival_mask(history, spec.target_length)
    assert not broken_at[0] and not arrived_at[0]  # the reset: no step's flag can hold it
    np.testing.assert_array_equal(flags[:, 1], np.logical_or.accumulate(broken_at[1:]))
    np.testing.assert_array_equal(flags[:, 0], np.logical_or.accumulate(arrived_at[1:]))
    m = episode_metrics(history, spec, terminated)
    tau = np.asarray(history["time_s"], dtype=float) * spec.tether.orbit_rate
    if flags[:, 0].any():
        assert m["time_to_target_rad"] == tau[1 + int(np.argmax(flags[:, 0]))]
    else:
        assert m["time_to_target_rad"] >= tau[-1]
    ok, why = crit.evaluate(history, spec.target_length, spec.tether.orbit_rate, terminated)
    assert ok == m["success"]
    if not terminated and flags[-1, 1]:
        assert not ok and ("angle beyond" in why or "deflection beyond" in why)
    expected = not terminated and not flags[-1, 1] and not crit.final_broken(history["theta"][-1],
                                                                              history["phi"][-1])
    if crit.length_tolerance_m is not None and crit.reach_by_rad is not None:  # reached by the rule, in time
        expected = expected and bool((flags[:, 0] & (tau[1:] <= crit.reach_by_rad + 1e-12)).any())
    elif crit.length_tolerance_m is not None:
        expected = expected and bool(crit.arrived(history["length"][-1], spec.target_length))
    assert ok == expected, why
    return flags


@pytest.mark.parametrize("name", ["retrieval", "stationkeeping"])
def test_success_cost_flags_follow_the_success_rule_on_recorded_episodes(name):
    """The training cost's flags (``vec_success_cost``: limit broken, target reached) are the task's own rule:
    on benchmark episodes of the reference, of the swing retrieval law and of random actions they agree
    step by step with the criterion's predicates, and at the end with ``SuccessCriterion.evaluate`` and
    ``episode_metrics``'s time to the target."""
    from dataclasses import replace

    import tether_env
    from agents.residual import make_reference

    laws = ["reference", "random"] + (["swing_retrieval"] if name == "retrieval" else [])
    keys = ("time_s", "theta", "phi", "current", "control_current", "length", "deflection", "impulse")
    seen = {"reached": 0, "broken": 0, "neither": 0, "broken by a tight limit": 0}
    for law in laws:
        for seed in (20000, 20001):
            env = tether_env.make_env(name, duration=8.0 if law == "random" else 20.0)
            obs, info = env.reset(seed=seed)
            env.action_space.seed(seed)
            policy = None if law == "random" else make_reference(env, base=law)
            hist = {k: [np.copy(info[k])] for k in keys if k in info}
            terminated = truncated = False
            k = 0
            while not (terminated or truncated):
                a = env.action_space.sample() if policy is None else \
                    policy.predict(obs, episode_start=np.array([k == 0]), deterministic=True)[0]
                obs, _, terminated, truncated, info = env.step(a)
                for key in hist:
                    hist[key].append(np.copy(info[key]))
                k += 1
            spec = env.unwrapped.config.task_spec
            env.close()
            history = {key: np.asarray(v) for key, v in hist.items()}
            flags = _check_flags_against_the_rule(spec, history, terminated)
            seen["reached" if flags[-1, 0] else "broken" if flags[-1, 1] else "neither"] += 1
            # the same episode under a limit between the reset's value and a later step's larger one (the
            # angle's, the deflection's), which that step breaks
            angle = np.degrees(np.maximum(np.abs(history["theta"]), np.abs(history["phi"])))
            deflection = np.hypot(history["deflection"][:, 0], history["deflection"][:, 1])
            for key, values in (("max_angle_deg", angle), ("max_deflection_m", deflection)):
                if values[1:].max() > values[0]:
                    tight = replace(spec, success=replace(spec.success, **{key: 0.5 * (values[0] + values[1:].max())}))
                    assert _check_flags_against_the_rule(tight, history, terminated)[-1, 1], key
                    seen["broken by a tight limit"] += 1
    assert seen["broken by a tight limit"] >= 4, seen
    assert name != "retrieval" or (seen["reached"] >= 1 and seen["broken"] >= 1), seen


def test_success_cost_flags_at_the_limits_built_by_hand():
    """Samples at a limit: the angle at 60 deg (the last float within it) and the deflection at 1 km hold (at
    most), the length at the tolerance's edge has arrived; one step past a limit breaks it; arriving while
    breaking a limit is no arrival. The flags agree with the criterion's predicates, ``evaluate`` and the time
    to the target."""
    from tether_env.tasks import task

    spec = task("retrieval")
    crit = spec.success
    assert (crit.max_angle_deg, crit.max_deflection_m, crit.length_tolerance_m) == (60.0, 1000.0, 40.0)
    at_angle = np.radians(60.0)  # the largest angle within the limit: the next float up is beyond 60 deg
    while not crit.angle_broken(np.nextafter(at_angle, np.inf), 0.0):
        at_angle = np.nextafter(at_angle, np.inf)
    assert np.degrees(np.nextafter(at_angle, np.inf)) > 60.0 >= np.degrees(at_angle)
    edge = spec.target_length + crit.length_tolerance_m

    def history(samples):
        n = len(samples)
        return {"time_s": np.arange(n) * 10.0, "theta": np.array([s[0] for s in samples]),
                "phi": np.zeros(n), "current": np.zeros(n), "length": np.array([s[2] for s in samples]),
                "deflection": np.array([[s[1], 0.0] for s in samples]), "impulse": np.zeros((n, 3))}

    far = 20000.0
    cases = {  # (theta [rad], deflection [m], length [m]) at the reset and after each step; expected flags
        "at the limits, arriving at the edge": ([(0.0, 0.0, far), (at_angle, 1000.0, far), (at_angle, 1000.0, edge),
                                                 (0.0, 0.0, edge)], [(0, 0), (1, 0), (1, 0)]),
        "arrived, then past the deflection limit": ([(0.0, 0.0, far), (0.0, 0.0, edge), (0.0, 1000.001, edge)],
                                                    [(1, 0), (1, 1)]),
        "arriving while past the angle limit": ([(0.0, 0.0, far), (np.nextafter(at_angle, np.inf), 0.0, edge),
                                                 (0.0, 0.0, edge)], [(0, 1), (0, 1)]),
        "one metre short of the edge": ([(0.0, 0.0, far), (0.0, 0.0, edge + 1.0)], [(0, 0)]),
    }
    for what, (samples, expected) in cases.items():
        flags = _check_flags_against_the_rule(spec, history(samples), terminated=False)
        assert flags.astype(int).tolist() == [list(e) for e in expected], what


def test_end_of_episode_penalties_start_where_the_rule_at_half_its_limit_breaks():
    """``vec_final_length_penalty`` and ``FinalAnglePenalty`` cost nothing where the criterion with half its
    limit holds, a failure's penalty at the limit itself, linearly between."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    import tether_env
    from agents.envs import FinalAnglePenalty, vec_final_length_penalty
    from tether_env.tasks import SuccessCriterion

    class Ends(DummyVecEnv):  # one copy whose every step ends at the time limit with the given info
        def __init__(self, infos):
            super().__init__([lambda: tether_env.make_env("deployment", duration=0.05)])
            self.infos = list(infos)

        def step_wait(self):
            obs, rewards, dones, infos = super().step_wait()
            info = {**self.infos.pop(0), "TimeLimit.truncated": True}
            return obs, np.zeros_like(rewards), np.ones_like(dones), [info]

    crit = SuccessCriterion(length_tolerance_m=400.0)
    misses = [0.0, 200.0, 300.0, 400.0, 600.0]
    venv = vec_final_length_penalty(Ends([{"length": 20000.0 + m, "target_length": 20000.0} for m in misses]), 10.0,
                                    crit)
    venv.reset()
    costs = [-float(venv.step(np.zeros((1, 2), dtype=np.float32))[1][0]) for _ in misses]
    assert costs == pytest.approx([0.0, 0.0, 5.0, 10.0, 20.0])
    with pytest.warns(DeprecationWarning, match="pass the task's SuccessCriterion"):
        vec_final_length_penalty(Ends([]), 10.0, 400.0)

    env = tether_env.make_env("stationkeeping", duration=0.2)  # final_angle_deg 2
    wrapped = FinalAnglePenalty(env, 10.0)
    assert wrapped.margin.final_angle_deg == 1.0 and not wrapped.margin.final_broken(np.radians(1.0), 0.0)
    env.close()


def test_an_early_end_is_charged_the_time_left():
    """With ``episode_steps`` an episode that terminates before reaching the target pays the time cost of the
    decisions it did not take (so ending early is never cheaper in time than going on); one that reaches the
    time limit, or the target, pays nothing more."""
    import gymnasium as gym
    from stable_baselines3.common.vec_env import VecEnv

    from agents.envs import vec_success_cost
    from tether_env.tasks import task

    spec = task("retrieval")
    far = {"theta": 0.0, "phi": 0.0, "deflection": np.zeros(2), "length": 20000.0, "target_length": spec.target_length}

    class Scripted(VecEnv):
        """One copy whose episode ends at step ``end`` (terminated unless ``limit``)."""
        def __init__(self, end, limit):
            super().__init__(1, gym.spaces.Box(-1, 1, (1,)), gym.spaces.Box(-1, 1, (1,)))
            self.end, self.limit, self.t = end, limit, 0

        def reset(self):
            self.t = 0
            return np.zeros((1, 1), dtype=np.float32)

        def step_async(self, actions):
            pass

        def step_wait(self):
            self.t += 1
            done = self.t == self.end
            info = dict(far, **({"TimeLimit.truncated": True} if done and self.limit else {}))
            return np.zeros((1, 1), dtype=np.float32), np.zeros(1), np.array([done]), [info]

        def close(self): pass
        def get_attr(self, name, indices=None): return [None]
        def set_attr(self, name, value, indices=None): pass
        def env_method(self, name, *args, indices=None, **kwargs): return [None]
        def env_is_wrapped(self, wrapper_class, indices=None): return [False]
        def seed(self, seed=None): return [None]

    def total(end, limit, episode_steps):
        venv = vec_success_cost(Scripted(end, limit), spec, 1.0, 0.0, 0.01, episode_steps)
        venv.reset()
        return sum(float(venv.step(np.zeros((1, 1)))[1][0]) for _ in range(end))

    assert total(30, False, None) == pytest.approx(-0.30)  # the former cost: the steps taken only
    assert total(30, False, 100) == pytest.approx(-1.00)  # terminated at 30 of 100: charged the 70 left
    assert total(100, True, 100) == pytest.approx(-1.00)  # the time limit: nothing more

"""What limits learning from scratch on a task: measurements on the reference's own episodes.

    python tools/learning_diagnostics.py credit --task stationkeeping [--seeds 5] [--steps 0,40,...]
                                         [--values -1,0,1] [--channel current] [--shaping 1.0]
    python tools/learning_diagnostics.py tradeoff --task stationkeeping [--k5 2e9,2e8,...] [--seeds 10]
    python tools/learning_diagnostics.py actions --task stationkeeping [--agent RUN ...] [--seeds 10]
    python tools/learning_diagnostics.py swap --task deployment --agent RUN [--seeds 10]

* ``credit``: the credit of one decision. On each seed the reference flies the episode; at each
  chosen decision ``k`` the environment is copied and the decision replaced by each of
  ``--values`` (in action units, one channel; the others the reference's), the reference flying on
  from there. The return's change ``dR`` (the env's own reward, summed to the end) is the
  advantage of the replaced decision under the reference, ``A(s_k, a) - A(s_k, a_ref)``; printed
  with the part of it that arrives within 1, 10, 51 (one libration period at 60 s) and 100
  decisions, the immediate reward's change, and with ``--shaping W`` the change of the
  potential-shaped immediate reward (``Phi = -W E_lib``, ``agents.envs.vec_libration_shaping``):
  how often it ranks the two decisions as the whole return does. The spread of the reference's
  returns over the seeds says how loud the other decisions and the initial state are beside one
  decision's effect.
* ``tradeoff``: the reference with its current gain ``k5`` scaled (a linear zone before the
  saturation): J_theta+J_phi against J_I, the reference's own trade-off curve between libration
  and current.
* ``actions``: how often each policy's current sits at the saturation limit (|a| >= 0.99) and how
  often its sign agrees with the reference's at the same state (the reference's action computed on
  the policy's own observations).
* ``swap``: which action channel holds an agent back. The agent flies with one channel replaced by
  the reference's action at the same observation (each channel in turn): if handing over a channel
  brings the agent to the reference's score, that channel is what it has not learnt. Printed with
  the reference's own action spread per channel after the first quarter of the episode (how fine
  the modulation is that the agent must find under its exploration noise).

Seeds: the tuning seeds (``tether_env.tasks.seeds.TUNING``) by default; never the held-out ones.
Prints one JSON document.
"""
from __future__ import annotations

import argparse
import copy
import json
import os
import sys

import gymnasium as gym
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # the project's packages

from agents.agent_policy import agent_factory  # noqa: E402
from agents.envs import libration_energy  # noqa: E402
from baselines.controllers import CONTROLLERS, make_controller  # noqa: E402
from tether_env import ENV_ID  # noqa: E402
from tether_env.benchmark.harness import record  # noqa: E402
from tether_env.env.rewards import REWARD_TERMS  # noqa: E402
from tether_env.tasks import episode_metrics, task  # noqa: E402
from tether_env.tasks.seeds import TUNING  # noqa: E402

HORIZONS = (1, 10, 51, 100)


def _env(task_name: str, env_kwargs: dict | None = None):
    return gym.make(ENV_ID, **task(task_name).env_kwargs(**(env_kwargs or {})))


def _fly(env, policy, obs, first: bool = True, snapshot_at=()) -> tuple[list, list, dict]:
    """Fly ``policy`` from ``obs`` to the episode's end: ``(rewards, observations after each step,
    {k: (a copy of the env, its observation) before decision k, for k in snapshot_at})``."""
    rewards, observations, snapshots = [], [], {}
    done = False
    while not done:
        if len(rewards) in snapshot_at:
            snapshots[len(rewards)] = (copy.deepcopy(env), obs.copy())
        a, _ = policy.predict(obs, episode_start=np.array([first]), deterministic=True)
        first = False
        obs, r, term, trunc, _ = env.step(a)
        rewards.append(float(r))
        observations.append(obs)
        done = term or trunc
    return rewards, observations, snapshots


def decision_effects(task_name: str, seed: int, steps, values, channel: str = "current", shaping: float = 0.0,
                     gamma: float = 0.99, env_kwargs: dict | None = None) -> list[dict]:
    """The effect of replacing the reference's decision ``k`` (each of ``steps``) by ``values`` on channel
    ``channel`` of the task's benchmark env on ``seed``, the reference flying on from there.

    One dict per (step, value): ``step``, ``value``, ``reference_action`` (the channel's), ``dR`` (the
    return's change to the end), ``dR_within`` (``{h: change of the first h rewards}`` for
    :data:`HORIZONS`), ``dr`` (the immediate reward's change) and, with ``shaping`` > 0,
    ``dr_shaped`` (the change of ``r + gamma Phi(s') - Phi(s)``, ``Phi = -shaping E_lib``).
    """
    env = _env(task_name, env_kwargs)
    policy = make_controller("reference", env.unwrapped.config, wave_absorbing=True)
    ch = list(env.unwrapped.config.action_names).index(channel)
    obs, _ = env.reset(seed=int(seed))
    ref_rewards, ref_obs, snapshots = _fly(env, policy, obs, snapshot_at={int(k) for k in steps})
    out = []
    for k, (snap, o) in snapshots.items():
        ref_a, _ = policy.predict(o, episode_start=np.array([k == 0]), deterministic=True)
        for v in values:
            e = copy.deepcopy(snap)
            a = np.array(ref_a, dtype=np.float32).copy()
            a[ch] = float(v)
            o1, r1, term, trunc, _ = e.step(a)
            rest = [] if (term or trunc) else _fly(e, policy, o1, first=False)[0]
            alt = np.array([float(r1)] + rest)
            ref = np.array(ref_rewards[k:])
            n = max(len(alt), len(ref))
            diff = np.pad(alt, (0, n - len(alt))) - np.pad(ref, (0, n - len(ref)))
            row = {"step": k, "value": float(v), "reference_action": float(ref_a[ch]), "dR": float(diff.sum()),
                   "dR_within": {h: float(diff[:h].sum()) for h in HORIZONS}, "dr": float(diff[0])}
            if shaping:
                e_ref, e_alt = libration_energy(ref_obs[k])[0], libration_energy(o1)[0]
                row["dr_shaped"] = float(diff[0] - shaping * gamma * (e_alt - e_ref))
            out.append(row)
    return out


def credit_summary(rows: list[dict], returns: list[float]) -> dict:
    """What :func:`decision_effects`'s rows say about credit assignment: the median |dR|, the median
    share of dR that arrives within each horizon, how often the immediate (and shaped) reward's
    change has dR's sign, and |dR| over the spread (std) of the reference's returns."""
    rows = [r for r in rows if abs(r["dR"]) > 0.0]
    d = np.array([r["dR"] for r in rows])
    summary = {"decisions": len(rows), "median_abs_dR": float(np.median(np.abs(d))),
               "return_std": float(np.std(returns, ddof=1)) if len(returns) > 1 else None,
               "share_within": {h: float(np.median([r["dR_within"][h] / r["dR"] for r in rows])) for h in HORIZONS},
               "immediate_sign_agrees": float(np.mean([np.sign(r["dr"]) == np.sign(r["dR"]) for r in rows]))}
    if rows and "dr_shaped" in rows[0]:
        summary["shaped_sign_agrees"] = float(np.mean([np.sign(r["dr_shaped"]) == np.sign(r["dR"]) for r in rows]))
    if summary["return_std"]:
        summary["median_abs_dR_over_return_std"] = summary["median_abs_dR"] / summary["return_std"]
    return summary


def episode(task_name: str, seed: int, factory, env_kwargs: dict | None = None) -> dict:
    """One episode of the policy ``factory(config)``: the task's metrics, the return, the actions, the
    reference's actions at the same observations and ``reward_terms`` (``{term: -w c}`` summed over the
    episode, the return's split into :data:`REWARD_TERMS`)."""
    env = _env(task_name, env_kwargs)
    config = env.unwrapped.config
    policy, reference = factory(config), make_controller("reference", config, wave_absorbing=True)
    obs, info = env.reset(seed=int(seed))
    history: dict[str, list] = {}
    record(info, history)
    actions, ref_actions, total, first = [], [], 0.0, True
    weights = dict(zip((t.name for t in REWARD_TERMS), config.weights))
    terms = dict.fromkeys(weights, 0.0)
    term = trunc = False
    while not (term or trunc):
        a, _ = policy.predict(obs, episode_start=np.array([first]), deterministic=True)
        ra, _ = reference.predict(obs, episode_start=np.array([first]), deterministic=True)
        first = False
        actions.append(np.asarray(a, dtype=float).reshape(-1))
        ref_actions.append(np.asarray(ra, dtype=float).reshape(-1))
        obs, r, term, trunc, info = env.step(a)
        total += float(r)
        for t in REWARD_TERMS:
            terms[t.name] -= weights[t.name] * float(info[t.info_key])
        record(info, history)
    metrics = episode_metrics({k: np.asarray(v) for k, v in history.items()}, config.task_spec, bool(term))
    return {"metrics": metrics, "return": total, "actions": np.array(actions), "reference_actions": np.array(ref_actions),
            "reward_terms": terms, "terminated": bool(term)}


def swapped(factory, channel: int, partner=None):
    """A policy factory: the policy of ``factory`` with action ``channel`` taken from ``partner`` (a
    policy factory; the reference by default)."""
    partner = partner or _reference

    def make(config):
        policy, reference = factory(config), partner(config)

        class Swapped:
            def predict(self, obs, state=None, episode_start=None, deterministic=True):
                a, _ = policy.predict(obs, episode_start=episode_start, deterministic=deterministic)
                ra, _ = reference.predict(obs, episode_start=episode_start, deterministic=deterministic)
                a = np.array(a, dtype=np.float32, copy=True)
                a[..., channel] = np.asarray(ra, dtype=np.float32)[..., channel]
                return a, None
        return Swapped()
    return make


def _mean_terms(eps: list[dict]) -> dict:
    return {t: float(np.mean([e["reward_terms"][t] for e in eps])) for t in eps[0]["reward_terms"]}


def _reference(config, **gains):
    return make_controller("reference", config, wave_absorbing=True, **gains)


def _controller(name: str):
    """The policy factory of the controller ``name`` (``baselines.controllers``; the reference with its
    wave-absorbing law)."""
    return _reference if name == "reference" else (lambda config: make_controller(name, config))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("what", choices=("credit", "tradeoff", "actions", "swap"))
    p.add_argument("--task", default="stationkeeping")
    p.add_argument("--seeds", type=int, default=5, help="episodes, on the tuning seeds TUNING.first + k")
    p.add_argument("--seed0", type=int, default=TUNING.first)
    p.add_argument("--steps", default="0,20,40,60,80,100,140,180,220,260", help="credit: the decisions replaced")
    p.add_argument("--values", default="-1,0,1", help="credit: the replacing actions of the channel")
    p.add_argument("--channel", default="current")
    p.add_argument("--shaping", type=float, default=1.0, help="credit: the libration shaping weight W")
    p.add_argument("--gamma", type=float, default=0.99)
    p.add_argument("--k5", default="2e9,2e8,1e8,5e7,2e7,1e7", help="tradeoff: the reference's current gains")
    p.add_argument("--agent", nargs="*", default=[], help="actions, swap: run directories of agents")
    p.add_argument("--partner", default="reference", choices=sorted(CONTROLLERS),
                   help="swap: the controller whose channel replaces the agent's (default the reference; e.g. "
                        "swing_retrieval on the retrieval, where the reference never arrives)")
    a = p.parse_args(argv)
    seeds = [a.seed0 + i for i in range(a.seeds)]
    out = {"task": a.task, "seeds": seeds, "what": a.what}
    if a.what == "credit":
        steps = [int(s) for s in a.steps.split(",")]
        values = [float(v) for v in a.values.split(",")]
        rows = []
        for s in seeds:
            rows += decision_effects(a.task, s, steps, values, a.channel, a.shaping, a.gamma)
        returns = [episode(a.task, s, _reference)["return"] for s in seeds]
        out.update({"summary": credit_summary(rows, returns), "shaping": a.shaping, "rows": rows})
    elif a.what == "tradeoff":
        out["curve"] = []
        for k5 in (float(k) for k in a.k5.split(",")):
            eps = [episode(a.task, s, lambda c, k5=k5: _reference(c, k5=k5)) for s in seeds]
            out["curve"].append({"k5": k5, **{m: float(np.mean([e["metrics"][m] for e in eps]))
                                              for m in ("J_phi_theta", "J_I")},
                                 "return": float(np.mean([e["return"] for e in eps])),
                                 "reward_terms": _mean_terms(eps)})
    elif a.what == "swap":
        channels = _env(a.task).unwrapped.config.action_names
        out["channels"] = list(channels)
        partner = _controller(a.partner)
        out["partner"] = a.partner
        named = [(a.partner, partner)]
        for run in a.agent:
            agent, base = agent_factory(run), os.path.basename(os.path.normpath(run))
            named += [(base, agent)] + [(f"{base} with the {a.partner}'s {c}", swapped(agent, i, partner))
                                        for i, c in enumerate(channels)]
        out["policies"] = []
        for name, factory in named:
            eps = [episode(a.task, s, factory) for s in seeds]
            row = {"name": name, **{m: float(np.mean([e["metrics"][m] for e in eps]))
                                    for m in ("J_phi_theta", "J_I", "final_length_m")},
                   "successes": int(sum(bool(e["metrics"].get("success")) for e in eps)),
                   "early_ends": int(sum(e["terminated"] for e in eps)),
                   "return": float(np.mean([e["return"] for e in eps]))}
            if name == a.partner:  # how finely it modulates each channel once under way
                row["action_std_after_first_quarter"] = {
                    c: float(np.mean([np.std(e["actions"][len(e["actions"]) // 4:, i]) for e in eps]))
                    for i, c in enumerate(channels)}
            out["policies"].append(row)
    else:
        out["policies"] = []
        for name, factory in [("reference", _reference)] + [(os.path.basename(os.path.normpath(r)), agent_factory(r))
                                                            for r in a.agent]:
            eps = [episode(a.task, s, factory) for s in seeds]
            act = np.concatenate([e["actions"][:, 0] for e in eps])
            ref = np.concatenate([e["reference_actions"][:, 0] for e in eps])
            out["policies"].append({"name": name, "saturated": float(np.mean(np.abs(act) >= 0.99)),
                                    "sign_agrees_with_reference": float(np.mean(np.sign(act) == np.sign(ref))),
                                    "mean_abs_action": float(np.mean(np.abs(act))),
                                    **{m: float(np.mean([e["metrics"][m] for e in eps])) for m in ("J_phi_theta", "J_I")},
                                    "return": float(np.mean([e["return"] for e in eps])),
                                 "reward_terms": _mean_terms(eps)})
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()

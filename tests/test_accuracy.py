"""The accuracy report (``tools/accuracy.py``) and the facts the accuracy page states.

The order test is independent of the tool: the implicit step is the midpoint rule, second order
for smooth forcing with the reel locked, so the tip position's error against a run at a 64 times
smaller step falls by 4 per halving. The slow tests hold the reel-running numbers the accuracy
page quotes (docs/physics/accuracy.md): if the scheme is improved they fail, and the page must be
updated with them.
"""
from __future__ import annotations

import json
import math
import os
import sys

import numpy as np
import pytest

from tether_env.sim.flexible import FlexibleSimulator
from tether_env.sim.params import InitialConditions, NumericsParams

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tools"))

import accuracy  # noqa: E402
import reel_accuracy  # noqa: E402


def _tip(dt: float, duration: float = 1200.0) -> np.ndarray:
    """Tip position [m] after ``duration`` under ``I = 0.5 sin(w t)`` A held 10 s, reel locked, 10 elements."""
    sim = FlexibleSimulator(numerics=NumericsParams(n_elements=10, time_step=dt),
                            initial=InitialConditions.from_degrees(theta_deg=10.0, phi_deg=5.0))
    w = sim.tether.orbit_rate
    for k in range(int(duration / 10.0)):
        sim.advance(10.0, current=0.5 * math.sin(w * 10.0 * k))
    return sim.node_positions()[-1]


def test_the_implicit_step_is_second_order_with_the_reel_locked():
    ref = _tip(1.0 / 32)
    errors = [float(np.linalg.norm(_tip(dt) - ref)) for dt in (2.0, 1.0, 0.5)]
    ratios = [a / b for a, b in zip(errors, errors[1:])]
    assert errors[1] > 1e-5  # a real error, not round-off
    assert all(3.3 < r < 4.7 for r in ratios), (errors, ratios)


def test_the_horizon_is_where_the_perturbed_run_overtakes_the_step_error():
    err = np.array([0.0, 1.0, 2.0, 3.0, 4.0, 5.0])
    spread = np.array([1e-9, 1e-3, 0.5, 2.5, 9.0, 20.0])
    assert accuracy.horizon_index(err, spread) == 4  # running max 9 > 4, first
    assert accuracy.horizon_index(err, np.full(6, 1e-9)) == 5  # never grows: the whole run
    # a start value larger than the error (an angle's 1e-9 rad) does not count until it has grown
    assert accuracy.horizon_index(np.array([0.0, 1e-12, 2e-12, 3e-9]), np.array([1e-9, 1e-9, 1.5e-9, 4e-9])) == 3


def test_quick_report(tmp_path):
    path = tmp_path / "accuracy.json"
    report = accuracy.main(["--quick", "--json", str(path)])
    stored = json.loads(path.read_text())
    assert stored["command"] and stored["machine"]["cpu"]
    assert [c["case"] for c in stored["cases"]] == ["random", "stationkeeping"]
    for case in report["cases"]:
        assert set(case["quantities"]) == {q[0] for q in accuracy.QUANTITIES}
        for q in case["quantities"].values():
            assert 0.0 <= q["horizon_s"] <= case["duration_s"]
            assert all(math.isfinite(e) and e >= 0.0 for e in q["errors"].values())
    random_case, keeping = report["cases"]
    # the stationkeeping reel is locked: the same length at every step
    assert set(keeping["quantities"]["length"]["errors"].values()) == {0.0}
    # the step-size control's rows: its work counted against the default step's, its steps at most the default
    for r in accuracy.TOLERANCES:
        key = f"rtol={r:g}"
        assert keeping["cost"][key] > 1.0 and keeping["tolerance_steps"][key]["accepted"] >= keeping["duration_s"]
    # random tension commands run the reel: the energy change errs, less at smaller steps than at the default
    e = random_case["quantities"]["energy_change"]["errors"]
    assert e["1"] > max(e["2"], e["4"]) and min(e["2"], e["4"]) > 0.0
    assert "| random | energy_change [J] |" in accuracy.markdown(report)
    assert "| stationkeeping | rtol=1e-07 |" in accuracy.markdown(report)


def test_every_task_has_a_shipped_agent_to_replay():
    from agents.io import shipped_agents
    from tether_env.tasks import benchmark_tasks

    assert set(accuracy.AGENTS) == set(benchmark_tasks())
    shipped = {os.path.basename(p) for p in shipped_agents()}
    for name, path in zip(accuracy.AGENTS, accuracy.default_agents()):
        assert os.path.basename(path) in shipped
        assert accuracy.step_convergence.agent_task(path)[0] == name  # trained for the task it stands for


def test_quick_agents_report_replays_the_agent_in_its_own_env(tmp_path):
    path = tmp_path / "agents.json"
    report = accuracy.main(["--quick", "--agents", "--tasks", "deployment", "--json", str(path)])
    assert json.loads(path.read_text())["policy"] == "agents"
    [case] = report["cases"]
    assert case["task"] == "deployment" and case["agent"] == accuracy.AGENTS["deployment"]
    # the agent decides every 10 s (its control_dt), so three of its actions span 30 s
    assert case["duration_s"] == pytest.approx(30.0)
    q = case["quantities"]
    assert set(q) == {n for n, _, _ in accuracy.QUANTITIES}
    # the reel runs under the agent's tension: the length errs at the default step, and less at half of it
    assert q["length"]["errors"]["1"] > q["length"]["errors"]["2"] > 0.0
    assert "cost" not in case
    assert f"| deployment: {accuracy.AGENTS['deployment']} | length [m] |" in accuracy.markdown(report)


def test_the_step_convergence_tool_runs_an_agent_in_its_task(tmp_path, capsys):
    tool = accuracy.step_convergence
    with pytest.raises(SystemExit):
        tool.main(["--agent", accuracy.default_agents(["deployment"])[0], "--task", "retrieval"])
    assert "differs from the task 'deployment'" in capsys.readouterr().err
    with pytest.raises(OSError):
        tool.agent_task(str(tmp_path / "missing"))
    (tmp_path / "config.yaml").write_text("task: no_such_task\n")
    (tmp_path / "model.zip").write_bytes(b"")
    with pytest.raises(ValueError, match="not trained for a benchmark task"):
        tool.agent_task(str(tmp_path))


def test_the_reel_events_are_located_within_the_step():
    # deployment under 0.8 T_eq for 400 s (8 insertions): against dt/64 the default step errs by 0.1 m in the
    # length; an insertion taken at the end of the step that crossed h* erred by 1.8 m (first order)
    ref = reel_accuracy.reel_run(1.0 / 64, 400.0)
    assert abs(reel_accuracy.reel_run(1.0, 400.0) - ref) < 0.3


def test_a_small_damping_does_not_hold_back_the_pay_out():
    # deployment under 0.8 T_eq for 400 s: a Kelvin-Voigt damping of 30 N s (its strain rate l'/h - l h'/h^2)
    # moves the deployed length by 0.008 m; with the strain rate taken as l'/h alone, paying out at constant
    # strain was damped as stretching and the length fell short by 392 m
    assert abs(reel_accuracy.reel_run(1.0, 400.0, axial_damping=30.0) - reel_accuracy.reel_run(1.0, 400.0)) < 0.1


def test_the_reel_length_error_is_not_carried_by_undamped_axial_waves():
    # the retrieval's tension law alone for 200 s (docs/physics/accuracy.md): the deployed length at the default
    # step errs by 2.4 m against dt/32, and a Kelvin-Voigt damping of 300 N s (which damps the element-scale
    # axial waves and barely the librations) leaves most of it: 1.9 m. So the reel's first-order error is not
    # the undamped element-scale waves. If the scheme comes to remove it, the first number falls and the page
    # must say so; if a damping comes to remove it, the second.
    w = accuracy.TetherParams().orbit_rate

    def error(eta):
        ref = accuracy.retrieval_run(1.0 / 32, 200.0 * w, law_current=False, wave=False, axial_damping=eta)[2]
        return float(np.abs(accuracy.retrieval_run(1.0, 200.0 * w, law_current=False, wave=False,
                                                   axial_damping=eta)[2] - ref).max())

    undamped, damped = error(0.0), error(300.0)
    assert undamped > 1.0 and damped > 0.5 * undamped, (undamped, damped)


def test_a_command_step_holds_every_scheme_to_first_order_and_a_smooth_command_does_not():
    # the model problem (docs/physics/accuracy.md): a linear chain with the tether's parameters pulled by a 7.5 N
    # force step, against its exact modal solution. The axial wave front the step launches keeps node 1's error
    # first order in dt for the implicit midpoint rule and for the dissipative TR-BDF2 alike (5.9 and 7.6 m at
    # 1 s, orders 0.7-1.3 down to 1/8 s); the same force rising smoothly over 60 s is second order
    mass, stiffness = reel_accuracy.chain_model(reel_accuracy.task("retrieval").tether)
    exact = 7.5 * reel_accuracy.chain_exact_step(mass, stiffness, np.arange(1.0, 301.0))
    # the modal solution agrees with a fine run of the scheme over the first second
    first_second = reel_accuracy.chain_integrate(mass, stiffness, 1024, 1.0, lambda t: 7.5)[0]
    assert exact[0] == pytest.approx(first_second, rel=1e-4)
    for scheme in ("midpoint", "tr-bdf2"):
        e = [np.abs(reel_accuracy.chain_integrate(mass, stiffness, k, 300.0, lambda t: 7.5 if t > 0 else 0.0, scheme)
                    - exact).max() for k in (1, 8)]
        assert e[0] > 3.0 and math.log2(e[0] / e[1]) / 3 < 1.4, (scheme, e)

    def smooth(t):
        return 7.5 * reel_accuracy.smoothstep(t / 60.0)

    fine = reel_accuracy.chain_integrate(mass, stiffness, 256, 300.0, smooth)
    e = [np.abs(reel_accuracy.chain_integrate(mass, stiffness, k, 300.0, smooth) - fine).max() for k in (2, 8)]
    assert e[0] < 0.05 and math.log2(e[0] / e[1]) / 2 > 1.8, e


def test_the_reel_converges_at_second_order_under_a_smooth_command():
    # the full model, the retrieval's start, the command rising smoothly by 7.5 N over 60 s from the measured
    # tension: the deployed length errs by 0.022 m at 1 s against dt/128 and falls at order 1.8-2.1; from the
    # rigid model's equilibrium tension (a 1.6 N step at t = 0) by 0.56 m, at orders 0.6-1.4
    ref = reel_accuracy.smooth_haul_in_run(128, 95.0)
    e = [np.abs(reel_accuracy.smooth_haul_in_run(k, 95.0) - ref).max() for k in (1, 2, 8)]
    assert e[0] < 0.05 and math.log2(e[1] / e[2]) / 2 > 1.7, e
    stepped = np.abs(reel_accuracy.smooth_haul_in_run(1, 95.0, from_measured=False)
                     - reel_accuracy.smooth_haul_in_run(128, 95.0, from_measured=False)).max()
    assert stepped > 10 * e[0], (stepped, e)


@pytest.mark.slow
def test_the_late_retrieval_agrees_up_to_its_deterministic_horizon():
    # docs/physics/accuracy.md: a 1e-9 rad start change moves the deflection by 1 % of its peak from about
    # 15.4 rad on; up to there the default step and its half agree within 5 % of the peak (1.6 %), the length
    # within 2 % (0.08 %); beyond it they differ by some 23 %, which no step can be asked to remove
    r = accuracy.late_retrieval(divisors=(1, 2, 8), tolerances=())
    peak = r["peak_deflection_m"]
    assert 14.5 < r["horizon_rad"] < 16.5, r
    assert r["deflection_to_horizon_m"]["2"] < 0.05 * peak, r
    assert r["length_to_horizon_m"]["2"] < 0.02 * r["final_length_m"], r
    assert r["spread_after_horizon_m"] > 0.03 * peak, r  # the horizon is real: a 1e-9 rad change matters after it


@pytest.mark.slow
def test_the_reel_running_error_is_what_the_docs_state():
    # docs/physics/accuracy.md: 0.13 m at the default step against the converged run, below 1 m
    r = reel_accuracy.reel_running()
    e = r["errors_m"]
    assert 0.05 < e["1"] < 1.0, e
    # once the step resolves the deployer element's axial waves the error falls at about second order
    assert e["0.0078125"] < 0.25 * e["0.03125"], e

"""Environment options of the task suite: mission current, inner wave-absorbing law, actuator lag,
domain randomization and the Lorentz impulse."""
from __future__ import annotations

import math

import numpy as np
import pytest

from tether_env.core.envstep import SYSTEM_FIELDS, system_row, with_system
from tether_env.env import TetherLibrationEnv
from tether_env.sim.params import TetherParams

W = TetherParams().orbit_rate
QUIET = dict(theta_range_deg=0.0, phi_range_deg=0.0, rate_range=0.0)


def test_mission_current_adds_to_the_control_current_within_the_limit():
    env = TetherLibrationEnv(actuators=("current",), mission_current=1.0, **QUIET)
    obs, info = env.reset(seed=0)
    assert info["current"] == 1.0 and info["control_current"] == 0.0  # flowing before the first action
    _, _, _, _, info = env.step(np.array([0.2], np.float32))
    assert info["current"] == pytest.approx(1.0 + 0.2 * 1.75) and info["control_current"] == pytest.approx(0.35)
    _, _, _, _, info = env.step(np.array([1.0], np.float32))
    assert info["current"] == 1.75  # clipped at the limit
    _, _, _, _, info = env.step(np.array([-1.0], np.float32))
    assert info["current"] == pytest.approx(-0.75)
    with pytest.raises(ValueError, match="mission_current"):
        TetherLibrationEnv(mission_current=2.0)


@pytest.mark.parametrize("model", ["flexible", "rigid"])
def test_impulse_of_a_steady_current_on_a_vertical_tether(model):
    """F = I l (t x B): on the vertical tether the along-track force is -I l B_z = -I l B0 cos i."""
    env = TetherLibrationEnv(model=model, actuators=("current",), control_dt=10.0, **QUIET)
    env.reset(seed=0, options={"initial": {"theta_deg": 0.0, "phi_deg": 0.0}})
    for _ in range(30):
        _, _, _, _, info = env.step(np.array([0.5], np.float32))
    tether = env.config.tether
    expected = -0.5 * 1.75 * info["length"] * tether.field_scale * math.cos(math.radians(tether.inclination_deg)) * 300.0
    assert info["impulse"][1] == pytest.approx(expected, rel=0.01)


def test_wave_absorbing_law_inside_long_steps():
    """With attachment_law='wave_absorbing' the agent keeps the current (here 0) every 60 s while the
    law absorbs a 5 m first-mode bow inside the step as it does at 1 s control steps."""
    results = {}
    for law, dt in (("wave_absorbing", 60.0), ("agent", 60.0)):
        env = TetherLibrationEnv(actuators=("current",), attachment_law=law, control_dt=dt, **QUIET)
        env.reset(seed=0, options={"initial": {"theta_deg": 0.0, "phi_deg": 0.0}})
        env.sim.add_transverse_shape(5.0, 1)
        env.sim.add_transverse_shape(5.0, 2)
        e0 = env.sim.energy()
        eq = TetherLibrationEnv(actuators=("current",), **QUIET)
        eq.reset(seed=0, options={"initial": {"theta_deg": 0.0, "phi_deg": 0.0}})
        e_eq = eq.sim.energy()
        for _ in range(20):  # 1200 s
            env.step(np.zeros(env.action_space.shape, np.float32))
        results[law] = (env.sim.energy() - e_eq) / (e0 - e_eq)
    assert env.action_space.shape == (1,)
    assert results["wave_absorbing"] < 0.01 < 0.5 < results["agent"]  # absorbed vs persisting


def test_actuator_lag_is_a_first_order_response():
    tau = 10.0
    env = TetherLibrationEnv(actuators=("current",), actuator_lag_s=tau, **QUIET)
    env.reset(seed=0)
    for k in range(1, 31):
        _, _, _, _, info = env.step(np.array([1.0], np.float32))
        assert info["control_current"] == pytest.approx(1.75 * (1.0 - math.exp(-k / tau)), rel=1e-12)
    with pytest.raises(ValueError, match="actuator_lag_s"):
        TetherLibrationEnv(actuator_lag_s=-1.0)


def test_domain_randomization_draws_a_system_per_episode():
    spec = {"subsatellite_mass": 0.2, "axial_stiffness": 0.3, "linear_density": 0.1, "dipole_tilt_deg": 5.0,
            "dipole_right_ascension_deg": 90.0, "node_deg": 30.0}
    env = TetherLibrationEnv(randomize=spec, dipole="tilted")
    env.reset(seed=1)
    first = env.sim.tether
    env.reset(seed=2)
    second = env.sim.tether
    assert first.subsatellite_mass != second.subsatellite_mass
    for t in (first, second):
        assert 160.0 <= t.subsatellite_mass <= 240.0 and 28e3 <= t.axial_stiffness <= 52e3
        assert abs(t.dipole_tilt_deg - 10.3) <= 5.0 and env.sim.kp.m2 == second.subsatellite_mass
    again = TetherLibrationEnv(randomize=spec, dipole="tilted")
    again.reset(seed=2)
    assert again.sim.tether == second  # the same seed draws the same system
    assert env.config.codec.tether.subsatellite_mass == 200.0  # the agent's scales stay nominal
    for bad, match in (({"subsatellite_mass": 1.5}, "subsatellite_mass"), ({"gravity": 0.1}, "randomize keys"),
                       ([0.1], "randomize must be")):
        with pytest.raises(ValueError, match=match):
            TetherLibrationEnv(randomize=bad)


def test_system_row_round_trip():
    kp = TetherLibrationEnv().sim.kp
    assert with_system(kp, system_row(kp)) == kp
    row = system_row(kp)
    row[SYSTEM_FIELDS.index("m2")] = 321.0
    assert with_system(kp, row).m2 == 321.0 and with_system(kp, row)._replace(m2=kp.m2) == kp

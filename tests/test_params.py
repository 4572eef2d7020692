"""Parameter sets against Table 1 and the derived numbers of the physics notes."""
import math

import pytest

from tether_env import TASKS, InitialConditions, NumericsParams, TetherParams, analysis, task
from tether_env.core.envstep import SYSTEM_FIELDS
from tether_env.core.params import KernelParams
from tether_env.sim.params import RANDOMIZABLE, default_time_step, kernel_params, stable_time_step_limit


def test_seed_parameters_and_orbit():
    t = TetherParams()
    assert (t.full_length, t.subsatellite_mass, t.linear_density, t.axial_stiffness) == (20e3, 200.0, 1e-3, 40e3)
    assert t.orbit_rate == pytest.approx(1.1775e-3, rel=1e-4)
    assert t.orbit_period == pytest.approx(5336.0, abs=1.0)
    assert (t.current_limit, t.offset_limit, t.inclination_deg) == (1.75, 10.0, 51.2)


def test_table1_tasks():
    w = TetherParams().orbit_rate
    expected = {
        "case1": ((10, 0, 10, 0, 1.0, 0.0), 1.0),
        "stationkeeping": ((0, 0, 10, 0, 1.0, 0.0), 1.0),
        "deployment": ((0, 0, 30, 0, 0.02, 15.0 / (20e3 * w)), 1.0),
        "retrieval": ((0, 0, 15, 0, 1.0, 0.0), 0.02),  # 20 km -> 0.4 km
    }
    # the two tasks beyond the paper start from Case 2's state on the nominal system
    derived = {"electrodynamic": 30.0, "robust_stationkeeping": 20.0}
    assert set(TASKS) == set(expected) | set(derived)
    for name, ((th, thr, ph, phr, lam, lamr), target) in expected.items():
        p = task(name)
        ic = p.initial
        assert (math.degrees(ic.theta), ic.theta_rate, math.degrees(ic.phi), ic.phi_rate) == pytest.approx((th, thr, ph, phr))
        assert (ic.length_ratio, ic.length_ratio_rate) == pytest.approx((lam, lamr))
        assert p.target_length_ratio == target
        assert p.numerics.n_elements == 45 and p.tether.axial_stiffness == 40e3
        assert p.reference_gains.target_length_ratio == target and p.duration == 20.0
    for name, duration in derived.items():
        p = task(name)
        assert p.initial == task("stationkeeping").initial and p.tether == TetherParams()
        assert p.reference_gains == task("stationkeeping").reference_gains and p.duration == duration
    # Table 1 gains k1..k5
    assert [tuple(getattr(task(n).reference_gains, k) for k in ("k1", "k2", "k3", "k4", "k5"))
            for n in ("case1", "stationkeeping", "deployment", "retrieval")] == [
        (0, 0, 0, 0, 2e9), (0, 0, 0, 0, 2e9), (1, 0, 4, 0.5, 2e9), (0.95, 1.5, 3, 2.5, 2e9)]
    assert task("case2") is task("stationkeeping")  # the paper's name
    with pytest.raises(ValueError, match="task must be one of"):
        task("case4")


def test_current_limit_from_bare_tether_short_circuit():
    """Notes 2.10: E_m sigma A = 1.81 A at 51.2 deg; the paper caps the current at 1.75 A."""
    assert analysis.short_circuit_current(51.2) == pytest.approx(1.81, abs=0.01)
    assert TetherParams().current_limit < analysis.short_circuit_current(51.2)


def test_wave_speeds_and_stability_limit():
    """Notes 2.5 and 2.7: c = sqrt(T/rho) about 132 m/s, transit 151 s; axial 6325 m/s gives a step
    of order 0.07-0.1 s for 444 m elements; the default step sits below the limit."""
    t, n = TetherParams(), NumericsParams(integrator="explicit")
    c = math.sqrt(analysis.equilibrium_tension(t) / t.linear_density)
    assert c == pytest.approx(132.0, rel=0.01)
    assert t.full_length / c == pytest.approx(151.0, rel=0.01)
    c_axial = math.sqrt(t.axial_stiffness / t.linear_density)
    assert c_axial == pytest.approx(6325.0, rel=1e-3)
    h = t.full_length / n.n_elements
    assert 2.0 / (2.0 * c_axial / h) == pytest.approx(0.0703, rel=0.01)  # uniform chain
    assert 0.05 < stable_time_step_limit(t, n) <= 0.0703
    assert default_time_step(t, n) < stable_time_step_limit(t, n)
    assert default_time_step(t, NumericsParams()) == 1.0  # the implicit integrator: chosen by accuracy


def test_tilted_dipole_epoch():
    """Notes 3: a_m0 = Greenwich sidereal angle 280.7 deg + pole longitude -71.7 deg = 209 deg; tilt
    = 90 - 79.7 deg."""
    t = TetherParams(dipole="tilted")
    assert t.dipole_right_ascension_deg == pytest.approx((280.7 - 71.7) % 360.0, abs=0.1)
    assert t.dipole_tilt_deg == pytest.approx(90.0 - 79.7, abs=1e-9)


def test_initial_conditions_si_conversion():
    t = TetherParams()
    ic = InitialConditions.from_si(t, theta_deg=5.0, theta_rate=1e-4, length_m=400.0, length_rate_mps=15.0)
    assert ic.theta_rate == pytest.approx(1e-4 / t.orbit_rate)
    assert ic.length_ratio == pytest.approx(0.02)
    assert ic.length_ratio_rate * t.full_length * t.orbit_rate == pytest.approx(15.0)
    with pytest.raises(ValueError, match="length_ratio"):
        InitialConditions(length_ratio=1.5)


def test_randomizable_fields_set_the_kernels_system_row():
    """Each randomizable TetherParams field changes exactly the KernelParams field its entry names,
    and those are the fields of the kernels' system row (core.envstep.SYSTEM_FIELDS), each once."""
    assert sorted(r.kernel_field for r in RANDOMIZABLE) == sorted(SYSTEM_FIELDS)
    base = TetherParams(dipole="tilted")
    for r in RANDOMIZABLE:
        value = getattr(base, r.name)
        changed = base.replace(**{r.name: 0.5 * value if r.relative else value + 1.0})
        a, b = kernel_params(base), kernel_params(changed)
        assert [f for f in KernelParams._fields if getattr(a, f) != getattr(b, f)] == [r.kernel_field], r.name

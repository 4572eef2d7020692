"""Physics of the flexible continuum model against independent facts.

Each test compares the simulator with an analytic result (physics notes, section 2), a
conservation law, the rigid-rod model, or a convergence study.
"""
import math

import numpy as np
import pytest

from tether_env import InitialConditions, NumericsParams, TetherParams, analysis
from tether_env.sim.analysis import crossing_period, spectral_peak
from tether_env.core.state import AUX_W_EVENTS
from tether_env.sim.flexible import FlexibleSimulator
from tether_env.sim.rigid import RigidSimulator

TETHER = TetherParams()
W = TETHER.orbit_rate
ORBIT = TETHER.orbit_period
RHO, M2, L, EA = TETHER.linear_density, TETHER.subsatellite_mass, TETHER.full_length, TETHER.axial_stiffness
MT = RHO * L


def equilibrium_tension(length):
    return analysis.equilibrium_tension(TETHER, length)


@pytest.fixture(scope="module")
def free_libration():
    """Two orbits of 1 deg in- and out-of-plane libration, fixed length, no current."""
    sim = FlexibleSimulator(initial=InitialConditions.from_degrees(theta_deg=1.0, phi_deg=1.0))
    return sim.run(2.5 * ORBIT, control_dt=5.0)


def test_small_libration_periods(free_libration):
    h = free_libration
    in_plane = crossing_period(h["time_s"], h["theta"])
    out_of_plane = crossing_period(h["time_s"], h["phi"])
    assert in_plane == pytest.approx(2 * math.pi / (math.sqrt(3) * W), rel=0.03)  # 3081 s
    assert out_of_plane == pytest.approx(2 * math.pi / (2 * W), rel=0.03)  # 2668 s
    assert in_plane == pytest.approx(3081.0, rel=0.03) and out_of_plane == pytest.approx(2668.0, rel=0.03)


def test_jacobi_integral_conserved(free_libration):
    """Notes 2.3: attachment fixed, no reeling, no current: J conserved (drift < 1e-5 rel.)."""
    e = free_libration["energy"]
    assert np.ptp(e) / abs(e[0]) < 1e-5
    # a sharper statement: relative to the libration energy J - J_equilibrium as well
    j_eq = -1.5 * W * W * (M2 * L**2 + MT * L**2 / 3.0)
    assert np.ptp(e) / abs(e[0] - j_eq) < 1e-3


def test_energy_budget_closes_with_current_and_attachment_motion():
    """dJ/dt = int I (r' x B) . r_t ds - T(0) . s0_t (notes 2.3), integrated over 1000 s."""
    rng = np.random.default_rng(7)
    sim = FlexibleSimulator(initial=InitialConditions.from_degrees(theta_deg=5.0, phi_deg=5.0))
    for _ in range(500):
        sim.advance(2.0, current=rng.uniform(-1.75, 1.75), attachment_velocity=rng.uniform(-1.0, 1.0, 2))
    b = sim.energy_budget()
    scale = abs(b["lorentz"]) + abs(b["attachment"])
    assert abs(b["lorentz"]) > 1.0 and abs(b["attachment"]) > 1.0  # both inputs did work
    assert abs(b["residual"]) < 1e-3 * scale


def test_energy_budget_closes_while_reeling():
    """Reel work (pay-out against tension, mass flux) closes the budget too, events included."""
    sim = FlexibleSimulator(initial=InitialConditions.from_degrees(theta_deg=2.0, phi_deg=2.0, length_ratio=0.5))
    for _ in range(100):
        sim.advance(5.0, current=0.5, tension=0.6 * equilibrium_tension(sim.measure().length))
    for _ in range(100):
        sim.advance(5.0, current=-0.5, tension=1.4 * equilibrium_tension(sim.measure().length))
    b = sim.energy_budget()
    assert b["n_events"] >= 2
    assert abs(b["residual"]) < 1e-3 * (abs(b["reel"]) + abs(b["lorentz"]))


def test_equilibrium_tension_and_axial_mode():
    """Notes 2.4 and 2.6: start at half the static stretch on the vertical and let it ring.

    The time-averaged deployer tension is the static 17.47 N, the mean stretch about 8.7 m,
    and the tension oscillates at sqrt(EA/(L (m2 + mt/3)) + 3 w^2) = 0.098 rad/s.
    """
    sim = FlexibleSimulator(initial=InitialConditions())
    sim.scale_stretch(0.5)  # half the static stretch: it rings about equilibrium without going slack
    h = sim.run(4000.0, control_dt=1.0)
    settled = slice(200, None)
    assert equilibrium_tension(L) == pytest.approx(17.47, rel=2e-3)
    assert h["tension"][settled].mean() == pytest.approx(17.47, rel=0.02)
    assert (h["chord_length"][settled] - L).mean() == pytest.approx(8.7, rel=0.1)
    axial = analysis.longitudinal_frequency(TETHER)
    assert axial == pytest.approx(0.098, rel=0.01)
    assert spectral_peak(h["tension"][settled], 1.0, low=0.02) == pytest.approx(axial, rel=0.05)


def test_static_tension_profile_and_stretch():
    """Notes 2.4: T(s) = 3 w^2 [m2 L + rho (L^2 - s^2)/2]: 17.47 N at the deployer, 16.64 N at the
    tip, strain 4.4e-4 at the deployer and about 8.7 m of stretch; the straight start holds it."""
    sim = FlexibleSimulator(initial=InitialConditions())
    tip, deployer = [], []
    for _ in range(600):
        sim.advance(1.0)
        tensions = sim.element_tensions()
        deployer.append(tensions[0])
        tip.append(tensions[-1])
    assert 3 * W * W * M2 * L == pytest.approx(16.64, rel=2e-3)
    assert np.mean(tip) == pytest.approx(16.64, rel=0.01)
    assert np.mean(deployer) == pytest.approx(17.47, rel=0.01)
    assert np.ptp(deployer) < 0.05  # the discrete static state is an equilibrium: it barely rings
    assert equilibrium_tension(L) / EA == pytest.approx(4.4e-4, rel=0.01)
    assert sim.measure().chord_length - L == pytest.approx(8.7, abs=0.2)


def test_offset_limit_stops_only_outward_motion():
    """Erratum of Eq. 38: at the limit outward motion stops, inward motion is free at once."""
    sim = FlexibleSimulator(initial=InitialConditions())
    sim.advance(20.0, attachment_velocity=(1.0, -1.0))
    assert sim.measure().offset == pytest.approx([10.0, -10.0], abs=1e-12)
    sim.advance(5.0, attachment_velocity=(2.0, -2.0))  # pushing further: stays at the limit
    assert sim.measure().offset == pytest.approx([10.0, -10.0], abs=1e-12)
    assert sim.measure().offset_rate == pytest.approx([0.0, 0.0], abs=1e-12)
    sim.advance(1.0, attachment_velocity=(-1.0, 1.0))  # inward: leaves the limit immediately
    assert sim.measure().offset == pytest.approx([9.0, -9.0], abs=1e-9)
    assert sim.measure().offset_rate == pytest.approx([-1.0, 1.0], abs=1e-12)


def test_second_transverse_mode():
    """Notes 2.5: the second string mode (third root of kL tan kL = mt/m2) near 0.0417 rad/s."""
    expected = analysis.transverse_mode_frequency(TETHER, mode=2)
    assert expected == pytest.approx(0.0417, rel=0.03)
    # the midpoint is a node of this mode: follow the node at a quarter of the length
    sim2 = FlexibleSimulator(initial=InitialConditions())
    sim2.add_transverse_shape(50.0, 2, half_waves=2)
    quarter = sim2.n_deployed // 4
    z = []
    for _ in range(2000):
        sim2.advance(2.0)
        z.append(sim2.state.pos[quarter, 2])
    assert spectral_peak(np.array(z), 2.0, low=0.01) == pytest.approx(expected, rel=0.05)


@pytest.mark.parametrize("component", [1, 2], ids=["in-plane", "out-of-plane"])
def test_first_transverse_mode(component):
    """Notes 2.5: a half-sine transverse shape rings at the first string mode, 0.0210 rad/s."""
    sim = FlexibleSimulator(initial=InitialConditions())
    sim.add_transverse_shape(50.0, component)
    h = sim.run(6000.0, control_dt=2.0)
    # independent value: kL tan(kL) = mt/m2 on its second root, omega = k c with c = sqrt(T/rho)
    expected = analysis.transverse_mode_frequency(TETHER)
    assert expected == pytest.approx(0.0210, rel=0.03)
    peak = spectral_peak(h["deflection"][:, component - 1], 2.0, low=0.01)
    assert peak == pytest.approx(expected, rel=0.05)


_history = analysis.libration_history


@pytest.mark.parametrize("integrator,base", [("explicit", 1.0 / 33.0), ("implicit", 1.0)])
def test_time_step_convergence_second_order(integrator, base):
    """Halving dt shrinks the change of a one-orbit libration history by 4 (both schemes are second
    order: Strang splitting, implicit midpoint)."""
    ic = InitialConditions.from_degrees(theta_deg=5.0, phi_deg=5.0)
    runs = [_history(FlexibleSimulator(numerics=NumericsParams(integrator=integrator, time_step=base / 2**k),
                                       initial=ic)) for k in range(3)]
    e1 = np.abs(runs[0] - runs[1]).max()
    e2 = np.abs(runs[1] - runs[2]).max()
    assert e1 / e2 == pytest.approx(4.0, rel=0.15)


@pytest.mark.parametrize("integrator,dt", [("explicit", 1 / 88), ("implicit", 0.25)])
def test_element_count_convergence_second_order(integrator, dt):
    """Doubling N shrinks the change of a one-orbit history by about 4 (central differences)."""
    ic = InitialConditions.from_degrees(theta_deg=5.0, phi_deg=5.0)
    runs = [_history(FlexibleSimulator(numerics=NumericsParams(n_elements=n, time_step=dt, integrator=integrator),
                                       initial=ic)) for n in (15, 30, 60)]
    e1 = np.abs(runs[0] - runs[1]).max()
    e2 = np.abs(runs[1] - runs[2]).max()
    assert 3.0 < e1 / e2 < 5.5


@pytest.mark.parametrize("current", [0.0, 1.0])
def test_stiff_flexible_follows_rigid(current):
    """With EA x 100 the continuum's chord angles follow the rigid rod within 0.2 deg for an orbit."""
    ic = InitialConditions.from_degrees(theta_deg=10.0, phi_deg=10.0)
    flexible = _history(FlexibleSimulator(tether=TETHER.replace(axial_stiffness=100 * EA), initial=ic), current)
    rigid = _history(RigidSimulator(initial=ic), current)
    assert np.degrees(np.abs(flexible - rigid).max()) < 0.2


@pytest.mark.parametrize("numerics", [NumericsParams(integrator="explicit"), NumericsParams(time_step=0.1)],
                         ids=["explicit", "implicit"])
def test_deployment_length_follows_rigid_model(numerics):
    """Same tension history (a feedback law on the rigid model's state) applied to both models.

    From 0.4 km at 15 m/s: the stiff flexible model's natural length follows the rigid model's
    within 0.5 % over 3000 s (8 elements inserted and more), and the angles within 0.2 deg. (EA x 100
    puts the axial mode at a 6.4 s period: the implicit step resolves it at 0.1 s; at its default
    1 s step, chosen for the real tether's 64 s mode, the lengths differ by 1.8 %.)
    """
    ic = InitialConditions.from_degrees(phi_deg=5.0, length_ratio=0.02, length_ratio_rate=15.0 / (L * W))
    flexible = FlexibleSimulator(tether=TETHER.replace(axial_stiffness=100 * EA), numerics=numerics, initial=ic)
    rigid = RigidSimulator(initial=ic)
    rows = []
    for _ in range(300):
        m = rigid.measure()
        tension = max(0.0, equilibrium_tension(m.length)
                      * (1.0 + 2.4 * (m.length - 10_000.0) / L + 4.0 * m.length_rate / (L * W)))
        flexible.advance(10.0, tension=tension)
        rigid.advance(10.0, tension=tension)
        mf, mr = flexible.measure(), rigid.measure()
        rows.append((mf.length, mr.length, mf.theta - mr.theta, mf.phi - mr.phi, mf.tension - tension))
    rows = np.array(rows)
    assert rows[-1, 1] > 10_000.0 and flexible.n_deployed > 20
    assert np.max(np.abs(rows[:, 0] - rows[:, 1]) / rows[:, 1]) < 5e-3
    assert np.degrees(np.abs(rows[:, 2:4]).max()) < 0.2
    # the deployer holds the commanded tension (the implicit step's mean, to its Newton tolerance)
    assert np.abs(rows[:, 4]).max() < (1e-9 if numerics.integrator == "explicit" else 1e-6)


def test_equatorial_orbit_keeps_phi_zero():
    """Notes 2.9: i = 0, non-tilted dipole, phi = phi' = 0: phi stays 0 for any current."""
    rng = np.random.default_rng(3)
    sim = FlexibleSimulator(tether=TETHER.replace(inclination_deg=0.0),
                            initial=InitialConditions.from_degrees(theta_deg=5.0))
    thetas = []
    for _ in range(300):
        sim.advance(10.0, current=rng.choice([-1.75, 1.75]), attachment_velocity=(rng.uniform(-1, 1), 0.0))
        m = sim.measure()
        assert abs(m.phi) < 1e-12 and abs(m.phi_rate) < 1e-12
        thetas.append(m.theta)
    free = _history(FlexibleSimulator(tether=TETHER.replace(inclination_deg=0.0),
                                      initial=InitialConditions.from_degrees(theta_deg=5.0)), 0.0, 3000.0, 300)
    assert np.abs(np.array(thetas) - free[:, 0]).max() > 1e-3  # the current did act in plane


def test_insertion_and_removal_conserve_mass_and_length_without_energy_kick():
    """Deploy then retrieve: every event keeps the tether mass and natural length.

    The jump of J at an event is bounded by moving the new node's mass rho h_1 through at most
    h* in the gravity-gradient potential near the deployer, 1.5 w^2 rho h* (h*)^2 (about 0.6 J);
    summed over all events it stays a small fraction of the reel work.
    """
    sim = FlexibleSimulator(initial=InitialConditions.from_degrees(theta_deg=2.0, length_ratio=0.3))
    h_star = 1.5 * L / 45
    bound = 1.5 * W * W * RHO * h_star**3
    events = 0
    steps_per_interval = int(round(5.0 / sim.dt))
    for k in range(400):
        tension = equilibrium_tension(sim.measure().length) * (0.7 if k < 200 else 1.3)
        for _ in range(steps_per_interval):  # step by step, to look at each event alone
            n_before = sim.n_deployed
            length_before = sim.state.natural[1: n_before + 1].sum()
            mass_before = sim.total_mass()
            jump_before = sim.state.aux[AUX_W_EVENTS]
            sim.advance(sim.dt, tension=tension)
            if sim.n_deployed != n_before:
                events += 1
                assert abs(sim.state.aux[AUX_W_EVENTS] - jump_before) < bound
                # natural length and mass change only by this step's reel travel
                travel = sim.state.natural[1: sim.n_deployed + 1].sum() - length_before
                assert abs(travel) <= TETHER.reel_speed_limit * sim.dt + 1e-9
                assert sim.total_mass() - mass_before == pytest.approx(RHO * travel, abs=1e-12)
        assert sim.total_mass() == pytest.approx(M2 + RHO * sim.measure().length, rel=1e-14)
    assert events >= 10
    b = sim.energy_budget()
    assert abs(b["events"]) < 0.01 * abs(b["reel"])
    assert abs(b["residual"]) < 1e-3 * abs(b["reel"])


def test_divergence_stops_with_reason_and_no_nan():
    """An explicit step far above its stability limit blows up: the run stops, the state stays finite."""
    sim = FlexibleSimulator(numerics=NumericsParams(time_step=0.5, integrator="explicit"),
                            initial=InitialConditions.from_degrees(theta_deg=5))
    status = None
    for _ in range(200):
        status = sim.advance(10.0)
        if not status.ok:
            break
    assert not status.ok and status.reason and status.time_s > 0.0
    m = sim.measure()
    assert all(np.all(np.isfinite(np.atleast_1d(v))) for v in m.as_dict().values())
    with pytest.raises(RuntimeError, match="stopped"):
        sim.advance(1.0)


def test_tumbling_stops_with_reason():
    sim = FlexibleSimulator(initial=InitialConditions.from_degrees(theta_deg=60.0, theta_rate=2.0))
    status = sim.advance(3000.0)
    assert not status.ok and "tumbling" in status.reason


@pytest.mark.parametrize("kwargs, name", [
    ({"subsatellite_mass": -1.0}, "subsatellite_mass"),
    ({"axial_stiffness": 0.0}, "axial_stiffness"),
    ({"inclination_deg": 200.0}, "inclination_deg"),
    ({"current_limit": float("nan")}, "current_limit"),
    ({"dipole": "quadrupole"}, "dipole"),
])
def test_bad_tether_parameters(kwargs, name):
    with pytest.raises(ValueError, match=name):
        TetherParams(**kwargs)


@pytest.mark.parametrize("kwargs, name", [
    ({"n_elements": 1}, "n_elements"), ({"n_elements": 4.5}, "n_elements"), ({"time_step": -0.1}, "time_step"),
    ({"insert_ratio": 5.0}, "insert_ratio"),
])
def test_bad_numerics(kwargs, name):
    with pytest.raises(ValueError, match=name):
        NumericsParams(**kwargs)


@pytest.mark.parametrize("kwargs, name", [
    ({"duration_s": -1.0}, "duration_s"), ({"duration_s": 1.0, "current": float("inf")}, "current"),
    ({"duration_s": 1.0, "tension": -2.0}, "tension"),
    ({"duration_s": 1.0, "attachment_velocity": (1.0, float("nan"))}, "attachment_velocity"),
])
def test_bad_controls(kwargs, name):
    sim = FlexibleSimulator()
    with pytest.raises(ValueError, match=name):
        sim.advance(**kwargs)


def test_axial_material_damping_rate_and_budget():
    """Kelvin-Voigt damping eta: the fundamental axial mode (uniform strain, tip mass) decays at
    sigma = eta omega^2 / (2 EA); the dissipated work closes the energy budget."""
    eta = 2.0e4
    tether = TETHER.replace(axial_damping=eta)
    sim = FlexibleSimulator(tether=tether, initial=InitialConditions())
    sim.scale_stretch(0.5)
    h = sim.run(1500.0, control_dt=0.5)
    x = h["chord_length"] - L
    x = x - x[-400:].mean()
    t = h["time_s"]
    peaks = [i for i in range(1, len(x) - 1) if x[i] > x[i - 1] and x[i] >= x[i + 1] and x[i] > 0]
    slope = np.polyfit(t[peaks], np.log(x[peaks]), 1)[0]
    omega = analysis.longitudinal_frequency(tether)
    assert -slope == pytest.approx(eta * omega**2 / (2.0 * EA), rel=0.05)
    b = sim.energy_budget()
    assert b["damping"] < 0.0
    assert abs(b["residual"]) < 1e-3 * abs(b["damping"])


def test_kelvin_voigt_damps_the_strain_rate_not_the_pay_out():
    """The Kelvin-Voigt tension is eta d(eps)/dt with eps = l/h - 1: nothing for the deployer element paid
    out or hauled in at constant strain (l following h), eta (l1 - l0)/(h dt) for a fixed natural length;
    the explicit right-hand side likewise damps element 1 not at all when node 1 moves away from the
    attachment at (1 + eps) times the reel rate."""
    from tether_env.core.continuum import compute_accelerations
    from tether_env.core.gradients import kelvin_voigt
    from tether_env.core.state import AUX_SIZE, FlexibleState, new_work
    from tether_env.sim.numpy_reference import naive_forces
    from tether_env.sim.params import kernel_params

    eps, h0, dt, eta = 2e-4, 120.0, 0.5, 3000.0
    for h1 in (h0 + 3.0, h0 - 3.0):  # paid out, hauled in
        sd, dsd = kelvin_voigt((1 + eps) * h0, (1 + eps) * h1, h0, h1, 1.0 / (1 + eps), dt, eta)
        assert abs(sd) < 1e-9 * eta and abs(dsd) < 1e-9 * eta
    sd, dsd = kelvin_voigt(100.02, 100.05, 100.0, 100.0, 0.0, dt, eta)
    assert sd == pytest.approx(eta * 0.03 / (100.0 * dt), rel=1e-9) and dsd == pytest.approx(eta / (100.0 * dt))
    h, dhdl = 100.0 + 2.0, 0.9
    num = (kelvin_voigt(100.02, 100.05 + 1e-6, 100.0, h + dhdl * 1e-6, dhdl, dt, eta)[0]
           - kelvin_voigt(100.02, 100.05 - 1e-6, 100.0, h - dhdl * 1e-6, dhdl, dt, eta)[0]) / 2e-6
    assert kelvin_voigt(100.02, 100.05, 100.0, h, dhdl, dt, eta)[1] == pytest.approx(num, rel=1e-6)

    tether = TETHER.replace(axial_damping=eta)
    numerics = NumericsParams(n_elements=5)
    natural = np.array([0.0, 50.0, 400.0, 400.0, 400.0, 400.0])
    n, rate = 5, 4.0  # reel rate dh_1/dt [m/s]
    pos = np.zeros((6, 3))
    pos[1:, 0] = -(1 + eps) * np.cumsum(natural[1:])  # uniformly strained, along -x
    vel = np.zeros((6, 3))
    vel[1:, 0] = -(1 + eps) * rate  # node 1 and all beyond it move out as element 1 is paid out
    damped, _ = naive_forces(pos, natural, n, 0.0, np.zeros(3), rate, tether, vel)
    undamped, _ = naive_forces(pos, natural, n, 0.0, np.zeros(3), rate, TETHER, vel)
    assert np.abs(damped - undamped).max() < 1e-9 * eta
    state = FlexibleState(pos, vel, natural, np.array([n], dtype=np.int64), np.zeros(AUX_SIZE))
    work = new_work(5)
    kp = kernel_params(tether, numerics)
    compute_accelerations(state, work, kp, 0.0, 0.0, 0.0, 0.0, rate)
    assert work.tension[1] == pytest.approx(TETHER.axial_stiffness * eps, rel=1e-9)

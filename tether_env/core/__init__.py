"""The numba core: small compiled functions of plain floats, arrays and NamedTuples.

Nothing here knows a Python object of the layers above (no dataclasses, no Gymnasium); every
kernel is ``@njit(cache=True)`` and allocation-free in its loops. Parameters arrive as
:class:`tether_env.sim.params.KernelParams`, the continuum state as :class:`state.FlexibleState` and its
scratch arrays as :class:`state.FlexibleWork` (both modified in place).

* :mod:`.params` -- :class:`~.params.KernelParams`, the kernels' parameters.
* :mod:`.status` -- the status codes every kernel returns.
* :mod:`.state` -- the state containers and the layout of their auxiliary vector.
* :mod:`.field` -- the geomagnetic field at the mother satellite.
* :mod:`.continuum` -- the discretized Eqs. 15-19: node masses, forces, the Jacobi integral,
  element insertion and removal, the moving attachment and the deployer servo.
* :mod:`.explicit` -- the explicit Strang-splitting integrator over the continuum model.
* :mod:`.gradients` -- the element energy and its discrete gradients (for the implicit integrator).
* :mod:`.implicit` -- the energy-consistent implicit integrator (the default).
* :mod:`.integrate` -- the integrator the parameters choose.
* :mod:`.sensors` -- the measurement vector (what the deployer and subsatellite sensors see).
* :mod:`.rigid` -- the rigid-rod model: Eqs. 1-3, its RK4, its interval and measurement.
* :mod:`.wavelaw` -- the wave-absorbing law of the attachment point.
* :mod:`.envstep` -- one environment step of either model in one compiled call: action map,
  integration, measurement, observation encoding and cost terms.
"""
from numba import typeof


def entry_point(dispatcher, *args):
    """The compiled entry point of the numba ``dispatcher`` for the types of ``args``.

    Calling it skips numba's per-call type dispatch, which for NamedTuple arguments costs several
    times the work of a short step. The arguments of every later call must have exactly these
    types (same NamedTuple classes, array dtypes, dimensions and layouts, scalar kinds).
    """
    signature = tuple(typeof(a) for a in args)
    dispatcher.compile(signature)
    return dispatcher.overloads[signature].entry_point

"""The numba core: small compiled functions of plain floats, arrays and NamedTuples.

Nothing here knows a Python object of the layers above (no dataclasses, no Gymnasium); every
kernel is ``@njit(cache=True)`` and allocation-free in its loops. Parameters arrive as
:class:`tether_env.sim.params.KernelParams`, the continuum state as :class:`state.FlexibleState` and its
scratch arrays as :class:`state.FlexibleWork` (both modified in place).

* :mod:`.status` -- the status codes every kernel returns.
* :mod:`.state` -- the state containers and the layout of their auxiliary vector.
* :mod:`.continuum` -- the discretized Eqs. 15-19: node masses, forces, the Jacobi integral,
  element insertion and removal, the moving attachment and the deployer servo.
* :mod:`.explicit` -- the explicit Strang-splitting integrator over the continuum model.
* :mod:`.sensors` -- the measurement vector (what the deployer and subsatellite sensors see).
* :mod:`.envstep` -- one environment step in one compiled call: action map, integration,
  measurement, observation encoding and cost terms.
"""


def entry_point(dispatcher, *args):
    """The compiled entry point of the numba ``dispatcher`` for the types of ``args``.

    Calling it skips numba's per-call type dispatch, which for NamedTuple arguments costs several
    times the work of a short step. The arguments of every later call must have exactly these
    types (same NamedTuple classes, array dtypes, dimensions and layouts, scalar kinds).
    """
    from numba import typeof

    signature = tuple(typeof(a) for a in args)
    dispatcher.compile(signature)
    return dispatcher.overloads[signature].entry_point

"""The simulator API: parameters in SI units, the two models behind one interface, analysis helpers.

* :mod:`.params` -- ``TetherParams``, ``NumericsParams``, ``InitialConditions`` (validated, SI),
  ``RANDOMIZABLE`` (the fields domain randomization draws);
* :mod:`.simulation` -- the ``Simulator`` interface (the environment's calls included), ``Controls``,
  ``Measurements``;
* :mod:`.flexible` -- the continuum model (Eqs. 15-19), :mod:`.rigid` -- the rigid rod (Eqs. 1-5);
* :mod:`.models` -- ``make_simulator``, the one way to build either model;
* :mod:`.magnetic` -- the geomagnetic field for given parameters;
* :mod:`.analysis` -- analytic reference values, spectra, the cost integrals of Eqs. 43-46;
* :mod:`.numpy_reference` -- a plain-NumPy implementation of the continuum model, written apart
  from the kernels, that the tests and the benchmark compare them with.
"""

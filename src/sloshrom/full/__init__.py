"""Numerics of the full model (5)/(8), with no averaging.

Modules: :mod:`.simulation` (time integration), :mod:`.periodic_orbits` (2pi-periodic orbits, Floquet
multipliers, continuation of the periodic branch), :mod:`.regimes` (the response-regime classifier).
"""

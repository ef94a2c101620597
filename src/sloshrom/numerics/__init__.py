"""Numerical methods with no physics in them, below the model's layers (rank 0, like :mod:`sloshrom.model`).

Modules: :mod:`.continuation` (the one pseudo-arclength continuation engine: predictor, corrector, step
control, turning points, events; it serves the fold and Hopf curves of (11) and the full model's fold and
Neimark–Sacker curves) and :mod:`.multilinear` (complex extensions of real multilinear forms, for the
Lyapunov coefficients).
"""

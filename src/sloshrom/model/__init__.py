"""The model: parameters (6), the equations of motion (5), (7), (8), and linear sloshing theory (Fig. 2).

Modules: :mod:`.params` (the parameter set and its validation), :mod:`.equations_of_motion` ((5), (7), (8)),
:mod:`.linear_sloshing` (modal masses of a cylindrical tank).
"""

"""The averaged analysis of section 3: the slow flow (9)-(11) and what the paper derives from it.

Modules: :mod:`.slow_flow` ((9)-(11), App. B), :mod:`.fixed_points` (periodic responses, the fixed points of
(11): (12)-(14), App. A), :mod:`.stability` ((22), (23), App. C), :mod:`.saddle_node` ((15)-(20)),
:mod:`.hopf` ((24), (25)), :mod:`.slow_invariant_manifold` ((26)-(45)), :mod:`.branch_scan` (root search
along the fixed-point branch), :mod:`.bifurcation_diagram` (Fig. 8), :mod:`.defining_systems` ((11) as a
vector field with exact derivatives, its fold and Hopf defining systems), :mod:`.continuation` (fold and Hopf
curves of (11) continued in (λ, A): the public API), :mod:`.codim2` (their codimension-two points) and
:mod:`.criticality` (the first Lyapunov coefficient of a Hopf point).
"""

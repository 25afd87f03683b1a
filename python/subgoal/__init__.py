"""subgoal: a planner for sequential manipulation puzzles.

A disk agent must bring a goal object onto a goal region through walls, narrow passages and
movable obstacles. ``solve`` plans a puzzle by the forward search over easier pick-and-place
subproblems (Rnd, Btl or Hum subgoals with Filter / Prio / Reject) or by the MBTS-style baseline;
``ForwardSearch`` steps through the same search one iteration at a time.

    import subgoal
    p = subgoal.load("puzzles/walled-goal.toml")
    r = subgoal.solve(p, method="rnd", seed=1, timeout=30)
    if r.solved:
        print(r.plan.carries, "pick-places,", r.plan.length, "m")

``solve`` runs the plan optimizer on the plan it finds (fewer pick-places, a shorter path;
``optimize=False`` returns the search's plan as it is, also kept as ``raw_plan``).
Units are meters and radians. Every plan returned has passed the independent validator.
"""

from ._subgoal import (
    ForwardSearch,
    LoadError,
    Plan,
    PlanError,
    Puzzle,
    Segment,
    SolveResult,
    load,
    optimize,
    record,
    solve,
    validate,
)

__all__ = [
    "ForwardSearch",
    "LoadError",
    "Plan",
    "PlanError",
    "Puzzle",
    "Segment",
    "SolveResult",
    "load",
    "optimize",
    "record",
    "solve",
    "validate",
]

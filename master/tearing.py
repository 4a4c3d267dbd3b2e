"""The torn signals of a Gauss-Seidel group: the coupling signals whose guess a pass uses.

In one pass of a Gauss-Seidel group the members step in order, each reading what the members
before it produced in this pass. A coupling signal read only by members after its producer (a
forward edge) is never read at its guessed value: the pass overwrites the guess before anyone
reads it, so whether that guess agreed with the result says nothing about the pass. A signal
read by a member at or before its producer (a back edge) is read at its guess: these are the
tear variables of the pass. When every torn signal agrees with its guess within its measure,
every input of the pass was the current output of its producer within that measure (the
forward ones exactly), which is what convergence means; the fixed point x = G(x) of the torn
signals alone is the group's coupled solution, and the accelerator and the predictor need no
other signals. In a Jacobi group every member reads the window-start copy: every signal is torn.
(Plan key ``iterate_on = "torn"``, :class:`master.plan_coupling.IterateOn`.)
"""
from __future__ import annotations

import numpy as np

from .plan import Group, Jacobi


def member_position(members, parent_of, path_of, group: Group, leaf: str) -> int:
    """The position in ``members`` (``group``'s members in its stepping order) of the member
    that holds component ``leaf`` (the component itself, or the subgroup it is in)."""
    names = [m.name if isinstance(m, Group) else m for m in members]
    parent = parent_of[leaf]
    if parent is group:
        return names.index(leaf)
    path = path_of(parent)
    return names.index(path[path.index(group) + 1].name)


def torn_signals(engine, group: Group) -> np.ndarray:
    """The indices of ``group``'s coupling signals (``engine.coupled[group.name]``) that some
    member reads before their producer steps in a pass (module docstring); every coupling
    signal for a Jacobi group."""
    coupled = engine.coupled[group.name]
    if isinstance(group.order, Jacobi):
        return coupled
    members = engine.members[group.name]
    index = {s: k for k, s in enumerate(engine.signals)}
    torn = set()
    for ln in engine.links:
        if engine._common_group(ln.start_element, ln.end_element) is not group:
            continue
        producer = member_position(members, engine.parent_of, engine._path, group,
                                   ln.start_element)
        consumer = member_position(members, engine.parent_of, engine._path, group,
                                   ln.end_element)
        if consumer <= producer:
            torn.add(index[(ln.start_element, ln.start_connector)])
    return np.array([k for k in coupled if k in torn], dtype=np.intp)


def iterated_signals(engine, group: Group) -> np.ndarray:
    """The signals ``group``'s window iterates on (tests, accelerates, predicts): every coupling
    signal, or with ``iterate_on = "torn"`` the torn ones (:func:`torn_signals`)."""
    from .plan_coupling import IterateOn
    if group.coupling.iterate_on is IterateOn.TORN:
        return torn_signals(engine, group)
    return engine.coupled[group.name]

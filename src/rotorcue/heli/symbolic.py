"""Symbolic equations to CasADi: the one converter both models' equations go through."""

import casadi as ca
import sympy as sp

_FUNCTIONS = {sp.sin: ca.sin, sp.cos: ca.cos, sp.tan: ca.tan}


def to_casadi(expr, leaves, cache):
    """A sympy expression as CasADi, walking its DAG once (shared subexpressions converted once).

    ``leaves`` maps each free symbol to a CasADi symbol or a number; ``cache`` carries converted
    subexpressions between calls (the equations share most of theirs). This replaces
    ``sympy.lambdify``, whose code printing took seconds for the quadrature sums.
    """
    stack = [expr]
    while stack:
        e = stack[-1]
        if e in cache:
            stack.pop()
            continue
        if e.is_Symbol:
            cache[e] = leaves[e]
        elif e.is_Number or e is sp.pi:
            cache[e] = float(e)
        else:
            pending = [a for a in e.args if a not in cache]
            if pending:
                stack.extend(pending)
                continue
            args = [cache[a] for a in e.args]
            if e.is_Add or e.is_Mul:
                value = args[0]
                for a in args[1:]:
                    value = value + a if e.is_Add else value * a
            elif e.is_Pow:
                value = ca.sqrt(args[0]) if e.args[1] == sp.Rational(1, 2) else args[0] ** args[1]
            elif e.func in _FUNCTIONS:
                value = _FUNCTIONS[e.func](args[0])
            else:
                raise TypeError(f"no CasADi form for {e.func}")
            cache[e] = value
        stack.pop()
    return cache[expr]

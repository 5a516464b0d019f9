"""Helicopter model: symbolic equations, inflow, trim, linearisation, Padfield comparison."""

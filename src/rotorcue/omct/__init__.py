"""Objective Motion Cueing Test: signals, analytic and time-domain runs, sweeps, criteria."""

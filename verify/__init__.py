"""Numerical checks of the paper's properties on the generated functions."""

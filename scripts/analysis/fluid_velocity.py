#!/usr/bin/python3
"""Thin caller of ibdem.analyses.fluid_velocity (python/ibdem, docs/python.md): run as a script it is that module's
command line (`fluid_velocity.py --help`); imported (`import fluid_velocity`) it is that module."""
import importlib
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
_m = importlib.import_module("ibdem.analyses.fluid_velocity")
if __name__ == "__main__":
    sys.exit(_m.main() if hasattr(_m, "main") else 0)
sys.modules[__name__] = _m

#!/usr/bin/python3
"""Thin caller of ibdem.analyses.steady_state (python/ibdem, docs/python.md): run as a script it is that module's
command line (`steady_state.py --help`); imported (`import steady_state`) it is that module."""
import importlib
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
_m = importlib.import_module("ibdem.analyses.steady_state")
if __name__ == "__main__":
    sys.exit(_m.main() if hasattr(_m, "main") else 0)
sys.modules[__name__] = _m

#!/usr/bin/python3
"""Thin caller of ibdem.analyses.void_fraction (python/ibdem, docs/python.md): run as a script it is that module's
command line (`void_fraction.py --help`); imported (`import void_fraction`) it is that module."""
import importlib
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
_m = importlib.import_module("ibdem.analyses.void_fraction")
if __name__ == "__main__":
    sys.exit(_m.main() if hasattr(_m, "main") else 0)
sys.modules[__name__] = _m

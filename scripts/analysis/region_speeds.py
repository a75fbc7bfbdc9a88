#!/usr/bin/python3
"""Thin caller of ibdem.analyses.region_speeds (python/ibdem, docs/python.md): run as a script it is that module's
command line (`region_speeds.py --help`); imported (`import region_speeds`) it is that module."""
import importlib
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
_m = importlib.import_module("ibdem.analyses.region_speeds")
if __name__ == "__main__":
    sys.exit(_m.main() if hasattr(_m, "main") else 0)
sys.modules[__name__] = _m

#!/usr/bin/python3
"""Thin caller of ibdem.analyses.analyze_run (python/ibdem, docs/python.md): run as a script it is that module's
command line (`analyze_run.py --help`); imported (`import analyze_run`) it is that module."""
import importlib
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
_m = importlib.import_module("ibdem.analyses.analyze_run")
if __name__ == "__main__":
    sys.exit(_m.main() if hasattr(_m, "main") else 0)
sys.modules[__name__] = _m

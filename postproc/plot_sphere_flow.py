#!/usr/bin/env python3
"""Error-vs-h figure of the sphere-flow validation: plot_sphere_flow.py FILE.h5 [--png OUT.png]"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from activesurf.sphere_flow import main  # noqa: E402

if __name__ == "__main__":
    main()

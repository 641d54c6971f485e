#!/usr/bin/env python3
"""Work-precision figure: plot_work_precision.py FILE.h5 [--png OUT.png]"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from activesurf.work_precision import main  # noqa: E402

if __name__ == "__main__":
    main()

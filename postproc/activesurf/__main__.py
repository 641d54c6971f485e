"""python3 -m activesurf COMMAND ...: the same as activesurf-plot (activesurf/plot.py)."""
import sys

from activesurf.plot import main

sys.exit(main())

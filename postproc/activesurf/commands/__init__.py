"""The subcommands of activesurf-plot (activesurf/plot.py), one module each."""

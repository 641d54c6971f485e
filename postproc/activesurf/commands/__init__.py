"""The subcommands of activesurf-plot (activesurf/plot.py), one module each."""
import sys


def open_or_exit(command, path, reader):
    """reader(path), or one line 'activesurf-plot COMMAND: PATH: why' and exit 1 when the file
    cannot be read as that kind of output."""
    try:
        return reader(path)
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"activesurf-plot {command}: {path}: {e}")

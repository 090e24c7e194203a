"""Runs a command (argv[1:]) while holding a connection to $DISPLAY, and exits
with its status. Used for the GUI test: the X server (Xvfb) resets when its
last client disconnects, and a client connecting during the reset fails.
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils  # noqa: F401  (opens and holds the display)

sys.exit(subprocess.call(sys.argv[1:]))

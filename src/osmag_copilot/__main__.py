"""``python3 -m osmag_copilot``: the command-line interface (see cli.py)."""
import sys

from .cli import main

sys.exit(main())

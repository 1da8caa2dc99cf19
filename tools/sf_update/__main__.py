"""python tools/sf_update ...: see cli.py (or --help)."""
import sys

from sf_update.cli import main

sys.exit(main())

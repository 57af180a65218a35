"""python -m plumbago.batch: the command line of plumbago.batch.cli."""
import sys

from . import cli

sys.exit(cli())

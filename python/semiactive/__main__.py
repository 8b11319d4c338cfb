"""``python -m semiactive``: the command-line interface (see :mod:`semiactive.cli`)."""

import sys

from semiactive.cli import main

if __name__ == "__main__":
    sys.exit(main())

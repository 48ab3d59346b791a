"""``python -m facerig``: the command line."""

import sys

from facerig.cli import main

sys.exit(main())

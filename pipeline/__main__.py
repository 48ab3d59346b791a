"""``python -m facerig``: the command line."""

import sys

from facerig import interrupts
from facerig.cli import main

code = main()
if code in (130, 143):  # interrupted: exit with the code, not killed by the signal at exit
    interrupts.forget_unhandled()
sys.exit(code)

"""``python -m verify`` runs the same CLI as the ``verify`` script."""

import sys

from verify.cli import main

sys.exit(main(sys.argv[1:]))

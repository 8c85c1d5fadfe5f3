"""``python -m lib.grading.fingerprints``: write (or ``--check``) the fingerprints file."""

import sys

from lib.grading.fingerprints import main

sys.exit(main())

"""``python -m lib.grading.fingerprints``: write (or ``--check``) the fingerprints file."""

import sys

from lib.grading.fingerprints import main

if __name__ == "__main__":  # importing this module (pkgutil, doctest collection) runs nothing
    sys.exit(main())

"""``python -m sloshrom.derivation --output PATH``: the derivation, computed once for the workflow
(:func:`sloshrom.derivation.cache.main`, rule ``derivation``)."""

import sys

from .cache import main

sys.exit(main())

"""``python -m offline``: the same as ``python -m offline.build_plans``."""
import sys

from .build_plans import main

sys.exit(main())

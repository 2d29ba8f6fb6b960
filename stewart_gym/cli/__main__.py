"""``python -m stewart_gym.cli``: the ``stewart-gym`` command."""

import sys

from stewart_gym.cli import main

sys.exit(main())

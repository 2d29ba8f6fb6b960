"""``python -m stewart_gym.testing ENV_ID [PYTEST ARGS ...]``: see :mod:`stewart_gym.testing`."""

from __future__ import annotations

import sys

from stewart_gym.testing import run_contract


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if not args or args[0] in ("-h", "--help"):
        print(__doc__.strip() if __doc__ else "", file=sys.stderr)
        return 0 if args else 2
    return run_contract(args[0], args[1:])


if __name__ == "__main__":
    raise SystemExit(main())

"""Print command N of the README's quick start, so that CI runs what the README says.

    python .ci/readme_command.py 1     # install, then the main job (compare)
    python .ci/readme_command.py 2     # install, then the test suite

The quick start is the first ```bash block under the README's "## Quick start" heading; its
commands are its lines that are not comments, numbered from 1.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

README = Path(__file__).resolve().parent.parent / "README.md"


def quick_start_commands(text: str) -> list[str]:
    """The command lines of the first bash block after the ``## Quick start`` heading."""
    section = text.split("\n## Quick start\n", 1)
    if len(section) != 2:
        raise SystemExit("README.md has no '## Quick start' heading")
    block = re.search(r"```bash\n(.*?)```", section[1], re.S)
    if block is None:
        raise SystemExit("README.md's quick start has no ```bash block")
    return [line.strip() for line in block.group(1).splitlines() if line.strip() and not line.startswith("#")]


def main(argv: list[str]) -> int:
    commands = quick_start_commands(README.read_text(encoding="utf-8"))
    if len(argv) != 1 or not argv[0].isdigit() or not 1 <= int(argv[0]) <= len(commands):
        print(f"usage: readme_command.py N (1..{len(commands)})", file=sys.stderr)
        return 2
    print(commands[int(argv[0]) - 1])
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

"""Speed-up of ``stewart-gym compare`` fanned out over local processes and over Ray, every env.

    python -m benchmarks.parallel_speedup [--episodes 3] [--workers 2] [--envs A,B] [--no-ray]

For each env it times, in one run and one after the other, the same ``compare`` (every baseline,
every scenario, ``--episodes`` seeded episodes per cell) in one process, with ``--workers N`` and
with ``--ray --workers N`` (a local Ray instance of N CPUs, started by the command). Each is a
fresh ``python -m stewart_gym.cli`` process, so a time includes what a user waits for: imports,
spawning the workers, starting Ray. It checks that the three JSON results are identical and prints
the ratios: speed-up = serial time / parallel time, Ray overhead = Ray time / pool time. Run it on
a quiet machine: a loaded one measures the other jobs.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from stewart_gym.envs import ENV_IDS


def _compare(env_id: str, episodes: int, extra: list[str], out: Path) -> float:
    """Wall time of one ``compare`` in a fresh process, s; its JSON lands in ``out``."""
    command = [sys.executable, "-m", "stewart_gym.cli", "compare", env_id, "--episodes", str(episodes)]
    start = time.perf_counter()
    done = subprocess.run([*command, "--json", str(out), *extra], capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(command)} {' '.join(extra)} failed:\n{done.stderr}")
    return elapsed


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--envs", help="comma-separated env ids (default: all)")
    parser.add_argument("--no-ray", action="store_true", help="skip the Ray runs")
    args = parser.parse_args(argv)
    env_ids = args.envs.split(",") if args.envs else list(ENV_IDS)
    modes = {"serial": [], f"workers={args.workers}": ["--workers", str(args.workers)]}
    if not args.no_ray:
        modes["ray"] = ["--ray", "--workers", str(args.workers)]
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(
        f"[parallel-speedup] {os.cpu_count()} CPUs, load average {load:.2f} at the start; "
        f"compare --episodes {args.episodes}, every baseline and scenario",
        file=sys.stderr,
    )
    results = []
    with tempfile.TemporaryDirectory() as folder:
        for env_id in env_ids:
            times, outputs = {}, {}
            for mode, extra in modes.items():
                out = Path(folder) / f"{env_id.replace('/', '_')}_{mode}.json"
                times[mode] = _compare(env_id, args.episodes, extra, out)
                outputs[mode] = json.loads(out.read_text())
                print(f"[parallel-speedup] {env_id} {mode}: {times[mode]:.1f} s", file=sys.stderr, flush=True)
            same = all(o == outputs["serial"] for o in outputs.values())
            results.append((env_id, times, same))
    pool = f"workers={args.workers}"
    for env_id, times, same in results:
        print(f"env                          {env_id}")
        print(f"serial time                  {times['serial']:.1f} s")
        print(f"speed-up --workers {args.workers}         {times['serial'] / times[pool]:.2f}x")
        if "ray" in times:
            print(f"speed-up --ray               {times['serial'] / times['ray']:.2f}x")
            print(f"Ray / local pool time        {times['ray'] / times[pool]:.2f}")
        print(f"results identical            {'yes' if same else 'NO'}")
        print()
    total = {mode: sum(t[mode] for _, t, _ in results) for mode in modes}
    print(f"all envs: speed-up --workers {args.workers} {total['serial'] / total[pool]:.2f}x", end="")
    if "ray" in total:
        print(f", --ray {total['serial'] / total['ray']:.2f}x (Ray / pool {total['ray'] / total[pool]:.2f})")
    else:
        print()
    return 0 if all(same for _, _, same in results) else 1


if __name__ == "__main__":
    raise SystemExit(main())

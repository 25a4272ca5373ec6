"""Run every benchmark in this folder and print its figures against their targets.

    .venv/bin/python tests/benchmarks/run.py            # all of them
    .venv/bin/python tests/benchmarks/run.py core       # only bench_core.py

Each ``bench_*.py`` here defines ``run()`` returning rows ``(name, value, unit, target, ok)``,
each value measured against a peer in the same run (a ratio) or a median of repeated calls.
Not part of the test run: this machine is noisy, so figures are reported, not asserted. The
exit status is 1 if a target was missed, so a human notices.
"""

import importlib.util
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent


def main(argv):
    names = argv[1:]
    files = sorted(HERE.glob("bench_*.py"))
    if names:
        files = [f for f in files if f.stem.removeprefix("bench_") in names]
    missed = 0
    for f in files:
        spec = importlib.util.spec_from_file_location(f.stem, f)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        print(f"== {f.name}")
        for name, value, unit, target, ok in mod.run():
            missed += not ok
            print(f"  {name:58s} {value:10.4g} {unit:5s} target {target:10s} "
                  f"{'ok' if ok else 'MISSED'}")
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

"""Make the sample records of notebook 10: a simulated impact test, as CSV and as UFF.

    .venv/bin/python data/make_samples.py

Writes ``impact_test.csv`` and ``impact_test.uff`` beside this script (formats in README.md),
from the same seeded simulation, so the files are the same on every run: the report's chain
with a tenth of its Rayleigh damping (alpha = 0.01 1/s, beta = 0.02 s), two hammer hits on
mass 1, displacements of all six masses, 2 % noise on every channel.
"""

import pathlib

import vibelib as vl
from vibelib import measurement

HERE = pathlib.Path(__file__).resolve().parent

#: The simulation the files hold (data/README.md repeats it).
SAMPLE = dict(alpha=0.01, beta=0.02, at=1, noise=0.02, seed=10, averages=2,
              duration=150.0, fs=6.0, pulse=0.8, amplitude=10.0)


def sample_test():
    """The simulated impact test of the sample files (an ImpactTest)."""
    p = SAMPLE
    system = vl.rayleigh(vl.report_system(), p["alpha"], p["beta"])
    return measurement.impact_test(system, at=p["at"], noise=p["noise"], seed=p["seed"],
                                   averages=p["averages"], duration=p["duration"],
                                   fs=p["fs"], pulse=p["pulse"], amplitude=p["amplitude"])


def main():
    test = sample_test()
    measurement.save_csv(test, HERE / "impact_test.csv", digits=5)
    measurement.save_uff(test, HERE / "impact_test.uff")
    for name in ("impact_test.csv", "impact_test.uff"):
        print(name, (HERE / name).stat().st_size, "bytes")


if __name__ == "__main__":
    main()

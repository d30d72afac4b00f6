"""The Python call overhead of `wingrock.predict` on one small case (issue 11, performance).

Runs `wingrock._predict_timed(case)` many times: it returns the result and the seconds spent in
the Rust library call (`wingrock_cli::predict` with `--json`: parse, compute, JSON text), while
the wall time around the Python call gives the total. The overhead is what the Python layer
adds: taking the case argument, releasing and retaking the GIL, and turning the JSON into
Python objects. Prints the medians (and the 10 % and 90 % quantiles), the problem size and the
machine. A benchmark, not a test: run it by hand,

    python benches/python_overhead.py [--repeat N]

with the package installed (README "Python package"). Target: overhead under 50 us.
"""

import argparse
import os
import pathlib
import platform
import statistics
import time

import wingrock

REPO = pathlib.Path(__file__).resolve().parents[1]
CASE = REPO / "fixtures" / "delta80_derivatives.toml"


def quantiles(xs):
    xs = sorted(xs)
    return xs[len(xs) // 10], statistics.median(xs), xs[(9 * len(xs)) // 10]


def measure(case, repeat):
    total, inside = [], []
    for _ in range(repeat):
        t0 = time.perf_counter_ns()
        _, rust = wingrock._predict_timed(case)
        t1 = time.perf_counter_ns()
        total.append((t1 - t0) / 1e3)
        inside.append(rust * 1e6)
    overhead = [t - r for t, r in zip(total, inside)]
    return total, inside, overhead


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5000)
    args = parser.parse_args()
    text = CASE.read_text()
    result = wingrock.predict(text)
    print(f"machine: {cpu_model()}, {os.cpu_count()} cores, {platform.machine()}, {platform.platform()}")
    if hasattr(os, "getloadavg"):
        print("load average: %.2f %.2f %.2f" % os.getloadavg())
    print(f"python {platform.python_version()}, wingrock {wingrock.__version__}")
    print(
        f"problem: {CASE.relative_to(REPO)}, {len(result)} angle of attack, 1-DOF closed form (Eq. 9), "
        f"{len(text.encode())} bytes of TOML; {args.repeat} calls each"
    )
    for label, case in [("TOML text", text), ("path", CASE), ("dict", None)]:
        if case is None:
            import tomllib

            with open(CASE, "rb") as f:
                case = tomllib.load(f)
        for _ in range(200):  # warm up
            wingrock._predict_timed(case)
        total, inside, overhead = measure(case, args.repeat)
        print(f"{label:>9}: medians (10 %, 90 %) in us")
        for name, xs in [("total", total), ("rust", inside), ("overhead", overhead)]:
            lo, med, hi = quantiles(xs)
            print(f"           {name:>8} {med:8.2f}  ({lo:.2f}, {hi:.2f})")


if __name__ == "__main__":
    main()

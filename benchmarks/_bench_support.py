"""Helpers shared by the benchmark scripts of this directory (bench_python.py, bench_ensemble.py):
the timing of repeated calls and the note on the machine printed with every table."""
import os
import platform
import statistics
import time


def median_time(fn, budget, min_samples=5):
    """fn() once (warm-up), then timed calls until `budget` seconds have passed and at least
    min_samples were taken: (median, min) of the calls [s]."""
    fn()
    times, t_end = [], time.perf_counter() + budget
    while len(times) < min_samples or time.perf_counter() < t_end:
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), min(times)


def cpu_note():
    """The CPU model, the number of CPUs, the load averages and Python's version, on one line."""
    cpu = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    load = os.getloadavg() if hasattr(os, "getloadavg") else ("?",)
    return f"{cpu}, {os.cpu_count()} CPUs, load {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}, Python {platform.python_version()}"

#!/usr/bin/env python3
"""`fieldlens info` on one whole game as a whole process (exec to exit), as issue #16 times
librcsc's rcgresultprinter: several builds (or flags) alternated round by round, so each
meets the same machine load. A .gz log is inflated to a temp file first (the plain text is
what is timed). Prints each command's median, min and max wall and CPU (user + sys of the
child) over the rounds, and the load average before and after.
  scripts/info_speed.py ROUNDS LOG NAME=COMMAND...
e.g. scripts/info_speed.py 7 ../shared/fixtures/game1_v6.rcg.gz now="build/app/fieldlens info" \\
       full="build/app/fieldlens info --full" before="../old/build/app/fieldlens info"
"""
import gzip, os, resource, shlex, statistics, subprocess, sys, tempfile, time

if len(sys.argv) < 4:
    sys.exit(__doc__)
rounds, log, entries = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
commands = [(e.split("=", 1)[0], shlex.split(e.split("=", 1)[1])) for e in entries]
with tempfile.TemporaryDirectory() as tmp:
    if log.endswith(".gz"):
        plain = os.path.join(tmp, os.path.basename(log)[:-3])
        with gzip.open(log) as src, open(plain, "wb") as dst:
            dst.write(src.read())
        log = plain
    print(f"log {log}: {os.path.getsize(log) / 1e6:.1f} MB; load before {os.getloadavg()[0]:.2f}")
    times = {name: ([], []) for name, _ in commands}
    for name, argv in commands:  # one untimed run each: the log and the binary in the page cache
        subprocess.run(argv + [log], stdout=subprocess.DEVNULL, check=True)
    for _ in range(rounds):
        for name, argv in commands:
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            t0 = time.perf_counter()
            subprocess.run(argv + [log], stdout=subprocess.DEVNULL, check=True)
            wall = time.perf_counter() - t0
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            times[name][0].append(wall * 1e3)
            times[name][1].append(cpu * 1e3)
    for name, (wall, cpu) in times.items():
        print(f"{name}: wall median {statistics.median(wall):.1f} ms (min {min(wall):.1f}, max {max(wall):.1f}); "
              f"CPU median {statistics.median(cpu):.1f} ms (min {min(cpu):.1f}, max {max(cpu):.1f}); {rounds} runs")
    print(f"load after {os.getloadavg()[0]:.2f}")

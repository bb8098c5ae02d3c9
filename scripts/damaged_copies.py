#!/usr/bin/env python3
"""Issue #13's check: N damaged copies of a real log (inflated, cut at a random point, then
1-40 random bytes set to random values), each through `fieldlens info LOG --json`.
Counts the copies whose run dies by a signal (SIGABRT was the bug) and those whose stdout
is not JSON. Deterministic for a given seed; copies go to a temp dir and are removed.
  scripts/damaged_copies.py BINARY [LOG] [N] [SEED]
e.g. scripts/damaged_copies.py build/app/fieldlens ../shared/fixtures/game1_v6.rcg.gz 50 13"""
import gzip, json, os, random, subprocess, sys, tempfile

binary = sys.argv[1]
log = sys.argv[2] if len(sys.argv) > 2 else "../shared/fixtures/game1_v6.rcg.gz"
n = int(sys.argv[3]) if len(sys.argv) > 3 else 50
seed = int(sys.argv[4]) if len(sys.argv) > 4 else 13
data = gzip.open(log).read()
rng = random.Random(seed)
died, not_json, codes = 0, 0, {}
with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "damaged.rcg")
    for k in range(n):
        copy = bytearray(data[: rng.randrange(len(data) // 10, len(data))])
        for _ in range(rng.randint(1, 40)):
            copy[rng.randrange(len(copy))] = rng.randrange(256)
        with open(path, "wb") as f:
            f.write(copy)
        r = subprocess.run([binary, "info", path, "--json"], capture_output=True)
        codes[r.returncode] = codes.get(r.returncode, 0) + 1
        if r.returncode < 0:
            died += 1
            print(f"copy {k}: signal {-r.returncode}: {r.stderr.decode(errors='replace').strip()[-160:]}")
            continue
        try:
            json.loads(r.stdout)
        except ValueError:
            not_json += 1
            print(f"copy {k}: exit {r.returncode}, stdout is not JSON")
print(f"{died} of {n} died by a signal, {not_json} printed no JSON; exit codes {codes}")

#!/usr/bin/env bash
# Start-up of `mrtsltp` measured from outside (README, "Performance"): wall time and peak memory
# of `mrtsltp plan --help`, of a 1000-point plan, of `mrtsltp check` on a bundled scenario and of
# `mrtsltp run --help` (handed over to mrtsltp-sim), the best of N runs. The time is from Python's
# spawn to the child's exit (an upper bound: it includes the spawn); the memory is the maximum
# resident set size as /usr/bin/time (Debian package `time`) reports it, since a child spawned
# by Python inherits Python's peak in its own. hyperfine, when installed, times `plan --help` too. Not part of CI: timings on a shared
# machine vary.
# Usage: scripts/bench-startup.sh [BUILD_DIR] [N]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
runs="${2:-50}"
bin="$build/bin/mrtsltp"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python3 - "$bin" "$work" "$runs" <<'PY'
import math, os, subprocess, sys, time
binary, work, runs = sys.argv[1], sys.argv[2], int(sys.argv[3])
with open(f"{work}/in.csv", "w") as f:
    f.write("q1,q2,q3\n")
    for i in range(1000):
        s = i / 999
        f.write(f"{math.cos(6 * s)},{math.sin(6 * s)},{s}\n")

def measure(name, argv):
    best_ms, best_mib = math.inf, math.inf
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        best_ms = min(best_ms, (time.perf_counter() - start) * 1e3)
        if os.path.exists("/usr/bin/time"):
            subprocess.run(["/usr/bin/time", "-f", "%M", "-o", f"{work}/rss"] + argv,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            best_mib = min(best_mib, int(open(f"{work}/rss").read().split()[-1]) / 1024)
    print(f"{name}: best of {runs}: {best_ms:.1f} ms, max RSS {best_mib:.1f} MiB")

measure("mrtsltp plan --help", [binary, "plan", "--help"])
measure("mrtsltp plan, 1000 points", [binary, "plan", f"{work}/in.csv", "-o", f"{work}/out.csv",
                                      "--vmax", "2", "--amax", "20"])
if os.path.exists(os.path.join(os.path.dirname(binary), "mrtsltp-sim")):
    measure("mrtsltp check scenarios/paper-5.2-line.yaml (the bundled model, no MuJoCo)",
            [binary, "check", "scenarios/paper-5.2-line.yaml"])
    measure("mrtsltp run --help (mrtsltp-sim)", [binary, "run", "--help"])
PY
if command -v hyperfine >/dev/null; then
  hyperfine --warmup 3 -N "$bin plan --help"
fi

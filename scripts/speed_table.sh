#!/usr/bin/env bash
# Measures the testbed's speed figures side by side in one run and prints
# them as Markdown (with --update-readme, rewrites the README's "Speed"
# tables between their markers):
#  - every bundled scene (models/*.xml): bare mj_step steps per second at
#    its own timestep, as MuJoCo's testspeed reports them, and the real-time
#    factor that gives (bench/scene_speed_bench);
#  - every scenario (scenarios/*.yaml, one thread): the simulated seconds of
#    its first trial against the wall-clock time of its steps (real-time
#    factor), trials per second on one core, and peak memory (RSS);
#  - the YuMi controller's tick against its 4 ms budget at 250 Hz
#    (bench/yumi_controller_bench).
# Takes about five minutes on two cores. Figures vary with the machine and
# its load: the table names the CPU it was measured on.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build}
update=0
[ "${1:-}" = "--update-readme" ] && update=1

cmake --build --preset default --target testbed scene_speed_bench yumi_controller_bench >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$build/bench/scene_speed_bench" --benchmark_format=json > "$work/scenes.json"
"$build/bench/yumi_controller_bench" --benchmark_filter='BM_HeadFollowControllerStep$' \
  --benchmark_format=json > "$work/yumi.json"
for scenario in scenarios/*.yaml; do
  name=$(basename "$scenario" .yaml)
  # Exit 1 (a missed expectation) still measured; exit 2 leaves no timings.
  /usr/bin/time -f "%M" -o "$work/$name.rss" \
    "$build/testbed" run "$scenario" --no-render -j 1 --out "$work/out" >/dev/null 2>&1 || true
  [ -f "$work/out/timings.json" ] && cp "$work/out/timings.json" "$work/$name.timings.json"
  rm -rf "$work/out"
done

python3 - "$work" > "$work/table.md" <<'PY'
import glob, json, os, platform, sys
work = sys.argv[1]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.machine())
print(f"<!-- speed-table begin: scripts/speed_table.sh --update-readme README.md; {cpu}, {os.cpu_count()} cores -->")
print("| scene (models/) | bodies | DoFs | timestep | bare mj_step steps/s | real-time factor |")
print("|---|---|---|---|---|---|")
for b in json.load(open(f"{work}/scenes.json"))["benchmarks"]:
    print(f"| `{b['name'].split('/')[1]}.xml` | {b['bodies']:.0f} | {b['dofs']:.0f} | {b['timestep_ms']:g} ms "
          f"| {b['items_per_second']:,.0f} | {b['real_time_factor']:,.0f}× |")
print()
print("| scenario | simulated | steps' wall time | real-time factor | trials/s on one core | peak RSS |")
print("|---|---|---|---|---|---|")
for f in sorted(glob.glob(f"{work}/*.timings.json")):
    name = os.path.basename(f)[: -len(".timings.json")]
    t = json.load(open(f))
    steps = sum(t.get("steps", {}).values())
    rss = open(f"{work}/{name}.rss").read().split()[-1]
    sim = t.get("simulated_s", 0.0)
    # Kinematic steps (calibrations move the arm by setting its joints) step no physics.
    factor = f"{t['real_time_factor']:.1f}×" if sim > 0 else "— (kinematic)"
    print(f"| `{name}` | {sim:.1f} s | {steps:.2f} s | {factor} "
          f"| {t['trials_per_s']:.2f} | {int(rss) / 1024:.0f} MB |")
print()
tick = json.load(open(f"{work}/yumi.json"))["benchmarks"][0]
print(f"YuMi controller tick (`BM_HeadFollowControllerStep`): {tick['cpu_time'] / 1e3:.1f} µs CPU "
      f"against the 4 ms budget of its 250 Hz loop ({tick['cpu_time'] / 4e6 * 100:.2f} %).")
print("<!-- speed-table end -->")
PY
cat "$work/table.md"
if [ "$update" = 1 ]; then
  python3 - "$work/table.md" README.md <<'PY'
import re, sys
table = open(sys.argv[1]).read().strip()
readme = open(sys.argv[2]).read()
pattern = re.compile(r"<!-- speed-table begin.*?<!-- speed-table end -->", re.S)
if not pattern.search(readme):
    sys.exit("README.md has no speed-table markers")
open(sys.argv[2], "w").write(pattern.sub(lambda _: table, readme))
PY
fi

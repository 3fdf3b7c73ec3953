#!/usr/bin/env bash
# Regenerates the figures of BENCHMARKS.md's table that do not depend on the machine's load:
# instructions per call, counted by callgrind as the difference of a run with N calls and one
# with none (so start-up is subtracted). With `--compare SECONDS` it also runs `hardpoint
# compare` on both shipped problems (wall clock: depends on the machine and its load).
#
#   benches/run.sh                  # instruction counts (needs valgrind)
#   benches/run.sh --compare 10     # and ten-second backend comparisons
#
# Prints a Markdown table with the commit and the machine.
set -euo pipefail
cd "$(dirname "$0")/.."

compare_seconds=""
if [ "${1:-}" = "--compare" ]; then
    compare_seconds="${2:?--compare needs a number of seconds}"
fi
command -v valgrind >/dev/null || { echo "valgrind is needed (apt-get install valgrind)" >&2; exit 2; }

cargo build --release -q -p hardpoint-cli
cargo build --release -q -p hardpoint-benches --example sweep_count --example loads_count \
    --example packaging_count
target="${CARGO_TARGET_DIR:-target}"
bin=$target/release/hardpoint
sweep=$target/release/examples/sweep_count
loads=$target/release/examples/loads_count
packaging=$target/release/examples/packaging_count

# Instructions of one run of the command.
ir() {
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 |
        sed -n 's/.*Collected : *\([0-9]*\).*/\1/p'
}
# Instructions per call: (ir with N calls - ir with none) / N. Arguments: N, then the command
# with `@N@` where the count goes.
per_call() {
    local n=$1
    shift
    local with=("${@//@N@/$n}") without=("${@//@N@/0}")
    local a b
    a=$(ir "${with[@]}")
    b=$(ir "${without[@]}")
    echo $(((a - b) / n))
}

row() { printf '| %s | %s | %s |\n' "$1" "$2" "$3"; }

echo "commit $(git rev-parse --short HEAD)$(git diff --quiet || echo ' (with uncommitted changes)'), $(date -u +%Y-%m-%d)"
echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -n 1), $(nproc) cores"
echo
echo "| what | instructions (AVX2 where the processor has it) | SSE2 (HARDPOINT_SIMD=baseline) |"
echo "|---|---:|---:|"
declare -A eval_one eval_ride eval_four eval_car objective sweep61 loads7 loads1 check45
for isa in dispatch baseline; do
    if [ $isa = baseline ]; then export HARDPOINT_SIMD=baseline; else unset HARDPOINT_SIMD; fi
    eval_one[$isa]=$(per_call 20000 $bin bench examples/vulpes-r/suspension.toml --evals @N@)
    eval_ride[$isa]=$(per_call 20000 $bin bench examples/vulpes-r/suspension.toml --ride --evals @N@)
    eval_four[$isa]=$(per_call 20000 $bin bench examples/vulpes-r/suspension.toml --batch --evals @N@)
    eval_car[$isa]=$(per_call 200 $bin bench examples/vulpes-r/car.toml --evals @N@)
    objective[$isa]=$(per_call 20000 $bin bench examples/vulpes-r/wide.toml --evals @N@)
    sweep61[$isa]=$(per_call 2000 $sweep @N@)
    loads7[$isa]=$(per_call 2000 $loads all @N@)
    loads1[$isa]=$(per_call 2000 $loads one @N@)
    check45[$isa]=$(per_call 200 $packaging @N@)
done
unset HARDPOINT_SIMD
row "corner evaluation: prepare + down/reference/up in roll + every characteristic (\`hardpoint bench suspension.toml\`)" "${eval_one[dispatch]}" "${eval_one[baseline]}"
row "the same with the linkage (pushrod, rocker, damper, bar) and every ride characteristic at the three positions (\`--ride\`)" "${eval_ride[dispatch]}" "${eval_ride[baseline]}"
row "the same, per design, four designs per call (\`--batch\`)" "${eval_four[dispatch]}" "${eval_four[baseline]}"
row "car evaluation: prepare both axles + 3 positions (roll -2°, 0, +2°) of all four wheels with ride characteristics + roll and pitch balance (\`hardpoint bench car.toml\`)" "${eval_car[dispatch]}" "${eval_car[baseline]}"
row "wide objective and constraints at the start point (\`hardpoint bench wide.toml\`)" "${objective[dispatch]}" "${objective[baseline]}"
row "61-position roll sweep, every characteristic (\`sweep_count\`)" "${sweep61[dispatch]}" "${sweep61[baseline]}"
row "member forces and safety factors of the 7 default load cases at the reference (\`loads_count all\`)" "${loads7[dispatch]}" "${loads7[baseline]}"
row "the same, one case (\`loads_count one\`)" "${loads1[dispatch]}" "${loads1[baseline]}"
row "packaging check of the example over its 9 × 5 grid, every item (\`packaging_count\`)" "${check45[dispatch]}" "${check45[baseline]}"

if [ -n "$compare_seconds" ]; then
    for problem in wide narrow; do
        echo
        echo "\`hardpoint compare examples/vulpes-r/$problem.toml --time $compare_seconds --threads 2 --seed 1\`:"
        echo
        $bin compare "examples/vulpes-r/$problem.toml" --time "$compare_seconds" --threads 2 \
            --seed 1 --format markdown
    done
fi

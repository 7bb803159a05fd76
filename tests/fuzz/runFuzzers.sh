#!/bin/bash
# Run the libFuzzer targets of a -DOPENFVP_FUZZ=ON build (docs/testing.md, "Fuzzing").
#   tests/fuzz/runFuzzers.sh <build dir> <seconds per target> [target ...]
# Default targets: fuzzDictionary fuzzStateReader. Environment:
#   FUZZ_SEED=1        libFuzzer -seed (CI fixes it; 0 = a new seed every run)
#   FUZZ_JOBS=1        parallel fuzzing processes per target (-fork=N when > 1)
#   FUZZ_ARGS=...      more libFuzzer flags
# The working corpus grows in <build>/fuzz/corpus/<target> (seeded from the seed corpus and
# tests/fuzz/regressions/<target>) and is kept between runs; a crash, leak, timeout or
# out-of-memory input is written to <build>/fuzz/artifacts/<target>/ and fails the script.
set -euo pipefail
build=$(cd "${1:?usage: runFuzzers.sh <build dir> <seconds> [target ...]}" && pwd)
seconds=${2:?usage: runFuzzers.sh <build dir> <seconds> [target ...]}
shift 2
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzzDictionary fuzzStateReader)
src=$(cd "$(dirname "$0")/../.." && pwd)

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
OPENFVP_MAKE_STATE_SEEDS=$build/bin/makeStateSeeds "$src/tests/fuzz/makeSeeds.sh" "$src" \
    "$build/fuzz/seeds" >/dev/null

status=0
for t in "${targets[@]}"; do
    corpus=$build/fuzz/corpus/$t
    artifacts=$build/fuzz/artifacts/$t
    mkdir -p "$corpus" "$artifacts"
    fork=()
    [ "${FUZZ_JOBS:-1}" -gt 1 ] && fork=(-fork="$FUZZ_JOBS")
    echo "== $t: ${seconds} s, seed ${FUZZ_SEED:-1}, corpus $corpus"
    # -timeout: one input may take at most 10 s (a hang is a finding); -rss_limit_mb: 2 GB.
    # shellcheck disable=SC2086
    if ! "$build/bin/$t" -seed="${FUZZ_SEED:-1}" -max_total_time="$seconds" -timeout=10 \
        -rss_limit_mb=2048 -print_final_stats=1 "${fork[@]}" ${FUZZ_ARGS:-} \
        -artifact_prefix="$artifacts/" "$corpus" "$build/fuzz/seeds/$t" \
        "$src/tests/fuzz/regressions/$t" > "$build/fuzz/$t.log" 2>&1; then
        echo "== $t FAILED: reproducer in $artifacts/, log $build/fuzz/$t.log"
        tail -40 "$build/fuzz/$t.log"
        status=1
    else
        grep -E "stat::number_of_executed_units|stat::peak_rss_mb|^Done" "$build/fuzz/$t.log" || true
        echo "== $t: corpus $(ls "$corpus" | wc -l) inputs"
    fi
done
exit $status

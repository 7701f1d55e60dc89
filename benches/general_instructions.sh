#!/usr/bin/env bash
# Instructions per 2 ms control period of the general closed loop (callgrind: independent of the
# machine's load), for the shipped hands and fingers_around_sphere(2..16):
# (instructions of N periods - instructions of 0 periods) / N; and per sample of the general
# controller alone on the paper's hand (benches/general's general_controller_sample). Needs valgrind (scripts/install-
# system-deps installs it). Run from the repository's root: benches/general_instructions.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cargo bench --bench general_instructions --no-run 2>/dev/null
driver=$(ls -t target/release/deps/general_instructions-* | grep -v '\.d$' | head -1)
periods=200
count() {
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$driver" "$@" 2>&1 |
        awk '/refs:/ { gsub(",", "", $NF); print $NF }'
}
echo "| hand | instructions per period |"
echo "|---|---|"
for hand in examples/hands/spatial-three-finger.toml examples/hands/kim-two-finger.toml \
    examples/hands/planar-three-finger.toml fingers:2 fingers:3 fingers:4 fingers:8 fingers:16; do
    echo "| $hand | $(( ($(count "$hand" "$periods") - $(count "$hand" 0)) / periods )) |"
done
samples=1000
echo "| paper's hand, one controller sample | $(( ($(count controller "$samples") - $(count controller 0)) / samples )) |"

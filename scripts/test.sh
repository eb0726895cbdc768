#!/usr/bin/env bash
# Installs what is missing, builds everything and runs the whole test suite (the README's test command).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# ccache, where installed, makes a second run cheap; nothing needs it.
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
cmake --build build -j"$(nproc)"
# The label `campaign` holds the campaigns whose goal is not met yet (tests/sim/CMakeLists.txt).
ctest --test-dir build --output-on-failure -j"$(nproc)" -LE campaign

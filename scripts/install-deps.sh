#!/usr/bin/env bash
# Installs, from Debian's packages, whatever the build, the tests and the figures need and is missing.
# Used by both set-up commands of the README, so a fresh machine and CI take the same path.
set -euo pipefail

packages=(
  build-essential cmake pkg-config   # the toolchain
  libeigen3-dev                      # fixed-size linear algebra in the runtime
  coinor-libipopt-dev                # the offline reference optimizer
  libgtest-dev                       # unit tests
  libbenchmark-dev                   # benchmarks
  libfmt-dev                         # exact number formatting in emitted code
  libkainjow-mustache-dev            # templates for the generated files
  libcli11-dev                       # the ocpgen command line
  libboost-dev                       # Boost.Odeint: the plant's adaptive integrator
  python3-matplotlib                 # figures of the scenarios
  valgrind                           # callgrind instruction counts in the benchmarks
  nlohmann-json3-dev                 # the simulator's result files and the tests that read them
  parallel                           # campaign shards in parallel (scripts/campaign.sh)
  gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib libnewlib-arm-none-eabi   # the Cortex-M7 image
  qemu-system-arm                    # runs that image on the mps2-an500 board in the tests
  clang libclang-rt-14-dev           # libFuzzer and the sanitizers' runtimes (scripts/fuzz.sh)
  universal-ctags                    # function lengths for the layout test (tests/layout)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

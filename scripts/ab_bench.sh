#!/usr/bin/env bash
# A/B benchmark of one Google Benchmark target: the working tree against an earlier revision, run
# alternately in one session so that the machine's load falls on both alike (compare the ratio,
# not the times). Usage:
#   scripts/ab_bench.sh REV TARGET [ROUNDS] [-- benchmark flags...]
#   scripts/ab_bench.sh HEAD~1 ocpgen_bench 5 -- --benchmark_filter=BM_QP/aircraft_N20
# REV is built in build-ab/<rev> from a git worktree of REV (no effect on the checkout); the working
# tree in build-ab/work. Extra CMake flags (an instruction set, say) come from $AB_CMAKE_FLAGS.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { sed -n '2,9p' "$0" >&2; exit 2; }
rev=$1 target=$2 rounds=${3:-5}
shift $(( $# >= 3 ? 3 : 2 ))
[ "${1:-}" != "--" ] || shift
sha=$(git rev-parse --short "$rev")
top=$PWD/build-ab
mkdir -p "$top"
[ -d "$top/src-$sha" ] || git worktree add -q --detach "$top/src-$sha" "$sha"

build() {  # source folder, build folder
  # shellcheck disable=SC2086
  cmake -S "$1" -B "$2" -DCMAKE_BUILD_TYPE=Release ${AB_CMAKE_FLAGS:-} >/dev/null
  cmake --build "$2" -j"$(nproc)" --target "$target" >/dev/null
  find "$2" -type f -name "$target" -perm -u+x | head -n 1
}
a=$(build "$top/src-$sha" "$top/$sha")
b=$(build "$PWD" "$top/work")
for ((i = 1; i <= rounds; ++i)); do
  for side in "$sha:$a" "work:$b"; do
    "${side#*:}" --benchmark_format=csv "$@" 2>/dev/null | sed -n 's/^"\([^"]*\)",[0-9]*,\([0-9.e+-]*\),\([0-9.e+-]*\),\([a-z]*\),.*$/\1 \3 \4/p' |
      awk -v side="${side%%:*}" '{print side, $1, $2, $3}'
  done
done | awk '
  { t[$1 " " $2] = t[$1 " " $2] " " $3; unit[$2] = $4; names[$2] = 1; sides[$1] = 1 }
  function median(list,   n, v, i, j, x) {
    n = split(list, v, " ")
    for (i = 2; i <= n; ++i) { x = v[i]; for (j = i - 1; j >= 1 && v[j] > x; --j) v[j + 1] = v[j]; v[j + 1] = x }
    return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
  }
  END {
    for (name in names) {
      ra = ""; rb = ""
      for (s in sides) if (s == "work") rb = median(t[s " " name]); else { ra = median(t[s " " name]); base = s }
      printf "%-50s %s %12.1f  work %12.1f %s  ratio work/%s %.3f\n", name, base, ra, rb, unit[name], base, rb / ra
    }
  }' | sort

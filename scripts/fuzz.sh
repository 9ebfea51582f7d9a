#!/usr/bin/env bash
# Fuzzes vtkConfocalStackReader with libFuzzer (clang-14, AddressSanitizer and
# UndefinedBehaviorSanitizer), building what is missing first. See docs/hardening.md.
#
#   scripts/fuzz.sh [--seconds N | --runs N] [--target tiff|description|all] [--jobs J]
#                   [--build DIR]
#
#   --seconds N   fuzz each target for N seconds (default 60)
#   --runs N      or for N executions each
#   --target T    tiff (arbitrary bytes as a TIFF), description (the bytes as the
#                 ImageDescription/IJMetadata of a valid TIFF) or all (default)
#   --jobs J      parallel fuzzing processes per target (default 1; the machine is shared)
#   --build DIR   the clang build (default build/fuzz), configured with
#                 CONFOCAL_SANITIZE=address,undefined,fuzzer-no-link and CONFOCAL_FUZZ=ON
#
# The corpus grows in DIR/corpus/<target> (kept between runs), seeded from Testing/Data and the
# test fixtures, ImageJ-written palettes included when ImageJ is installed (DIR/seeds, remade
# when missing: delete it to reseed). Limits: -timeout=10 (a hang), -rss_limit_mb=2048
# and CONFOCAL_MEMORY_LIMIT=256M for the reader (a huge declared size must be refused before it
# is allocated), LeakSanitizer on. A crash, hang, leak or broken promise leaves the input in
# DIR/artifacts/<target>/ and makes the script exit 1: minimise it (the command is printed),
# fix the bug, and keep the input in Testing/Fuzz/regressions/<target>/.
# Prints executions, time and peak memory per target.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=60
runs=
targets=(tiff description)
jobs=1
build=build/fuzz
usage() { sed -n '2,22p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="${2:?--seconds needs a number}"; runs=; shift 2 ;;
    --runs) runs="${2:?--runs needs a number}"; shift 2 ;;
    --target)
      case "${2:-}" in
        tiff | description) targets=("$2") ;;
        all) targets=(tiff description) ;;
        *) echo "fuzz.sh: --target must be tiff, description or all" >&2; exit 2 ;;
      esac
      shift 2 ;;
    --jobs) jobs="${2:?--jobs needs a number}"; shift 2 ;;
    --build) build="${2:?--build needs a directory}"; shift 2 ;;
    -h | --help) usage; exit 0 ;;
    *) echo "fuzz.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for n in "$seconds" ${runs:+"$runs"} "$jobs"; do
  [[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: '$n' is not a positive number" >&2; exit 2; }
done

for tool in clang++-14 clang-14; do
  command -v "$tool" >/dev/null 2>&1 || {
    echo "fuzz.sh: $tool is missing: run scripts/setup-debian.sh (clang-14, libclang-rt-14-dev)" >&2
    exit 1
  }
done

# 1. The clang build: only the IO module and the fuzz targets.
if [ ! -f "$build/CMakeCache.txt" ]; then
  echo "+ configuring $build (clang-14, address,undefined,fuzzer-no-link)"
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCONFOCAL_SANITIZE=address,undefined,fuzzer-no-link -DCONFOCAL_FUZZ=ON \
    -DCONFOCAL_WITH_PARAVIEW=OFF >"$build.configure.log" 2>&1 ||
    { cat "$build.configure.log"; exit 1; }
  rm -f "$build.configure.log"
fi
echo "+ cmake --build $build -j $(nproc) --target FuzzStackReader FuzzStackDescription"
cmake --build "$build" -j "$(nproc)" --target FuzzStackReader FuzzStackDescription

# 2. Seeds: Testing/Data and the fixtures as the tests write them: write_fixtures.py (tifffile,
# oiiotool, by hand: plain, OME, ImageJ, palette and LSM stacks, bad files) and, when ImageJ is
# installed (java, xvfb-run, ij.jar), the palette stacks ImageJ saves (write_imagej_fixtures.py).
python=/usr/bin/python3
if [ ! -d "$build/seeds/tiff" ]; then
  echo "+ writing the fixtures and the seeds into $build/seeds"
  "$python" Testing/Fixtures/write_fixtures.py --out "$build/seeds-fixtures" \
    --oiiotool "$(command -v oiiotool)" >/dev/null
  ij_jar="${CONFOCAL_IMAGEJ_JAR:-/usr/share/java/ij.jar}"
  if command -v java >/dev/null 2>&1 && command -v xvfb-run >/dev/null 2>&1 && [ -f "$ij_jar" ]; then
    "$python" Testing/Fixtures/write_imagej_fixtures.py --out "$build/seeds-fixtures/imagej" \
      --xvfb-run "$(command -v xvfb-run)" --java "$(command -v java)" --ij-jar "$ij_jar"
  else
    echo "fuzz.sh: no ImageJ (java, xvfb-run, $ij_jar): seeds without ImageJ-written palettes"
  fi
  "$python" Testing/Fuzz/make_seeds.py --fixtures "$build/seeds-fixtures" --out "$build/seeds"
fi

# 3. Fuzz each target.
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$PWD/Testing/Hardening/lsan.supp:print_suppressions=0:${LSAN_OPTIONS:-}"
export CONFOCAL_MEMORY_LIMIT="${CONFOCAL_MEMORY_LIMIT:-256M}"
status=0
for target in "${targets[@]}"; do
  case "$target" in
    tiff) binary=FuzzStackReader; max_len=65536 ;;
    description) binary=FuzzStackDescription; max_len=8192 ;;
  esac
  corpus="$build/corpus/$target"
  artifacts="$build/artifacts/$target"
  mkdir -p "$corpus" "$artifacts"
  log="$build/fuzz-$target.log"
  limit=(-max_total_time="$seconds")
  [ -n "$runs" ] && limit=(-runs="$runs")
  options=(-timeout=10 -rss_limit_mb=2048 -max_len="$max_len" -print_final_stats=1
    -dict=Testing/Fuzz/tiff.dict -artifact_prefix="$artifacts/" "${limit[@]}")
  [ "$jobs" -gt 1 ] && options+=(-fork="$jobs" -ignore_crashes=0)
  echo "+ $build/bin/$binary ${options[*]} $corpus $build/seeds/$target"
  start=$SECONDS
  set +e
  "$build/bin/$binary" "${options[@]}" "$corpus" "$build/seeds/$target" >"$log" 2>&1
  result=$?
  set -e
  elapsed=$((SECONDS - start))
  stat() { sed -n "s/^stat::$1: *//p" "$log" | tail -1; }
  executions=$(stat number_of_executed_units)
  if [ -z "$executions" ]; then # -fork mode reports "#N DONE" lines instead
    executions=$(sed -n 's/^#\([0-9]*\).*DONE.*/\1/p' "$log" | tail -1)
  fi
  echo "fuzz.sh: $target: ${executions:-?} executions in ${elapsed} s," \
    "$(stat average_exec_per_sec) exec/s, peak RSS $(stat peak_rss_mb) MB," \
    "corpus $(find "$corpus" -type f | wc -l) inputs, log $log"
  if [ "$result" -ne 0 ]; then
    status=1
    echo "fuzz.sh: $target: FAILED (exit status $result); the end of $log:" >&2
    grep -v '^#[0-9]' "$log" | tail -40 >&2
    for input in "$artifacts"/*; do
      [ -f "$input" ] || continue
      echo "fuzz.sh: saved input $input; minimise it with:" >&2
      echo "  $build/bin/$binary -minimize_crash=1 -runs=100000 $input" >&2
    done
  fi
done
exit "$status"

#!/usr/bin/env bash
# Marionette developer entry point.
#   tools/dev.sh run   [FILE]   install what is missing, build (release), open the editor
#   tools/dev.sh test           install, build, run every test (ctest), exit non-zero on failure
#   tools/dev.sh bench [ARGS]   install, build, run marionette-bench and marionette-viewport-bench
#   tools/dev.sh fuzz [SECONDS] install, build the libFuzzer targets, run each for SECONDS (300)
#   tools/dev.sh deps           only install the Debian packages that are missing
# Environment: JOBS (parallel build jobs, default: number of cores), SKIP_ASAN=1 (test: skip the
# AddressSanitizer pass over the file readers).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
jobs=${JOBS:-$(nproc)}

# One line of Debian 12 packages: build tools, Qt 6 (+ Qt3D, tools, translations), OpenMesh,
# Eigen, the cross-check libraries used by tests (Assimp, Orocos KDL), nanoflann, Google
# Benchmark, Mesa software GL + Xvfb for headless rendering, clang for the fuzz target.
packages=(
  cmake ninja-build g++ ccache pkg-config
  qt6-base-dev libqt6opengl6-dev qt6-3d-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  qt6-image-formats-plugins libqt6svg6
  libopenmesh-dev libeigen3-dev libnanoflann-dev libtinygltf-dev nlohmann-json3-dev
  libassimp-dev assimp-testmodels liborocos-kdl-dev libbenchmark-dev libmeshoptimizer-dev
  libgl1-mesa-dri libglx-mesa0 xvfb xauth
  clang libclang-rt-14-dev
)

install_deps() {
  local missing=()
  for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "dev.sh: installing ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    sudo=(sudo)
  fi
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Node tools the tests use (tools/package.json, pinned by tools/package-lock.json): Khronos' glTF
# validator, run by tools/validate-gltf.mjs. Installed with npm into tools/node_modules.
install_node_tools() {
  if ! command -v npm >/dev/null 2>&1; then
    echo "dev.sh: installing nodejs and npm"
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then
      sudo=(sudo)
    fi
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends nodejs npm
  fi
  if [ ! -f tools/node_modules/gltf-validator/package.json ] ||
     [ tools/package-lock.json -nt tools/node_modules/.package-lock.json ]; then
    (cd tools && npm ci --no-audit --no-fund --loglevel=error)
  fi
}

configure() {
  local preset=$1
  if [ ! -f "build/$preset/build.ninja" ]; then
    cmake --preset "$preset"
  fi
}

build() {
  local preset=$1
  shift
  configure "$preset"
  cmake --build --preset "$preset" -j "$jobs" "$@"
}

xvfb() {
  export QT3D_RENDERER=opengl
  if [ -z "${DISPLAY:-}" ]; then
    xvfb-run -a -s "-screen 0 1600x1000x24" "$@"
  else
    "$@"
  fi
}

cmd=${1:-run}
shift || true
case "$cmd" in
  deps)
    install_deps
    install_node_tools
    ;;
  run)
    install_deps
    build release --target marionette
    xvfb_needed=0
    [ -z "${DISPLAY:-}" ] && xvfb_needed=1
    if [ "$xvfb_needed" = 1 ] && [ $# -eq 0 ]; then
      echo "dev.sh: no DISPLAY; rendering a screenshot instead (build/release/marionette.png)"
      xvfb build/release/editor/marionette --screenshot build/release/marionette.png
    else
      QT3D_RENDERER=opengl exec build/release/editor/marionette "$@"
    fi
    ;;
  test)
    install_deps
    install_node_tools
    build release
    status=0
    (cd build/release && ctest --output-on-failure -j "$jobs" --timeout 600) || status=1
    if [ "${SKIP_ASAN:-0}" != 1 ]; then
      # The kinematics jobs, which work on caller buffers, run once more under AddressSanitizer
      # + UBSan (the asan preset). The file readers, JSON and the Marionette block already ran
      # under ASan + UBSan above, in the fuzz smoke tests (clang, label "fuzz"); building the
      # whole model a third time with sanitizers would not fit CI's 45 minutes.
      asan_tests=()
      for f in tests/kinematics/tst_*.cpp; do
        asan_tests+=("$(basename "$f" .cpp)")
      done
      build asan --target "${asan_tests[@]}"
      regex="^($(IFS='|'; echo "${asan_tests[*]}"))\$"
      (cd build/asan && ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j "$jobs" \
         -R "$regex" --timeout 900) || status=1
    fi
    if [ $status -ne 0 ]; then
      echo "dev.sh: TESTS FAILED" >&2
    else
      echo "dev.sh: all tests passed"
    fi
    exit $status
    ;;
  bench)
    install_deps
    build release --target marionette-bench marionette-viewport-bench
    build/release/tests/bench/marionette-bench "$@"
    # The 3D views need a display: under Xvfb unless one is there.
    xvfb build/release/tests/bench/marionette-viewport-bench "$@"
    ;;
  fuzz)
    # Every libFuzzer target (tests/fuzz) for SECONDS each, one after the other, on a corpus
    # kept in build/release/tests/fuzz/work/<target> (grown by earlier runs) plus the seeds in
    # tests/fuzz/corpus/<target>. Crashes are saved as build/release/tests/fuzz/crash-*; the
    # last lines of each run (executions, coverage) are printed.
    install_deps
    seconds=${1:-300}
    build release --target fuzz_targets
    fuzz_dir=build/release/tests/fuzz
    status=0
    for target in $(ls "$fuzz_dir"/clang/ | grep '^fuzz_' | grep -v '\.' ); do
      name=${target#fuzz_}
      mkdir -p "$fuzz_dir/work/$name"
      seeds=(tests/fuzz/corpus/"$name")
      if [[ $name == ms3d* ]] && [ -d ../shared/testdata/ms3d ]; then
        seeds+=(../shared/testdata/ms3d)
      fi
      echo "dev.sh: $target for ${seconds}s"
      (cd "$fuzz_dir" && MARIONETTE_FUZZ_SEED_DIR="work/$name" "clang/$target" \
         -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 -timeout=20 \
         -print_final_stats=1 "work/$name" "${seeds[@]/#/$here/}" 2>&1 |
         grep -E 'stat::number_of_executed_units|stat::peak_rss|cov:.*(DONE|exec/s)|ERROR|SUMMARY' |
         tail -n 4) || status=1
    done
    exit $status
    ;;
  *)
    echo "usage: tools/dev.sh run [FILE] | test | bench [benchmark args] | fuzz [SECONDS] | deps" >&2
    exit 2
    ;;
esac

#!/usr/bin/env bash
# Installs what palpebra needs from Debian 12's packages (and the Khronos glTF
# validator from npm), for one purpose or several:
#   scripts/install-deps.sh [GROUP...]        (default: all)
# Groups:
#   demo    build the `palpebra` command line and run `palpebra demo`
#           (toolchain, core, formats, headless renderer, video, compiler cache)
#   test    demo + the viewer, GoogleTest, Google Benchmark, Xvfb, gnuplot,
#           Slurm and munge, python3-yaml and -numpy, and the glTF validator: everything
#           `scripts/test.sh` builds and runs
#   fuzz    clang with libFuzzer and the sanitizer runtimes (scripts/fuzz.sh)
#   blender Debian's Blender 3.4 (headless), the client the `palpebra shapes`
#           test imports the shapes into (tests/blender); part of test and all
#   all     every group above
# Idempotent: packages already present are skipped, so running it again is cheap.
set -euo pipefail
cd "$(dirname "$0")/.."

groups=("$@")
[ ${#groups[@]} -gt 0 ] || groups=(all)

demo_packages=(
  # toolchain (ccache: scripts/build.sh uses it when present)
  build-essential cmake ninja-build pkg-config ccache
  # core library
  libeigen3-dev
  # file formats and command line (libssl-dev: SHA-256 of the dataset's files)
  libcli11-dev nlohmann-json3-dev libtomlplusplus-dev libtinygltf-dev libstb-dev libtbb-dev libssl-dev
  # headless renderer (EGL, Mesa's llvmpipe), its font, and video
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri fonts-dejavu-core ffmpeg
)
test_packages=(
  git
  # the viewer
  libglfw3-dev libimgui-dev
  # tests, benchmarks, the viewer's tests, plots
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth gnuplot-nox
  # glTF validator (npm)
  nodejs
  # a single-node Slurm cluster for the dataset job-array test (tests/slurm)
  slurm-wlm munge
  # the k8s manifest's shape check parses YAML, the dataset's loader example
  # runs on numpy (tests/deploy)
  python3-yaml python3-numpy
)
fuzz_packages=(clang libclang-rt-14-dev)
# Blender imports `palpebra shapes`' .glb and OBJ folder in the blender-labelled
# test (its glTF importer needs numpy; Blender's package already depends on it).
blender_packages=(blender python3-numpy)

packages=()
want_validator=0
for g in "${groups[@]}"; do
  case "$g" in
    demo) packages+=("${demo_packages[@]}") ;;
    test) packages+=("${demo_packages[@]}" "${test_packages[@]}" "${blender_packages[@]}"); want_validator=1 ;;
    fuzz) packages+=("${demo_packages[@]}" "${fuzz_packages[@]}") ;;
    blender) packages+=("${blender_packages[@]}") ;;
    all) packages+=("${demo_packages[@]}" "${test_packages[@]}" "${fuzz_packages[@]}" "${blender_packages[@]}"); want_validator=1 ;;
    *) echo "install-deps: unknown group '$g'; expected demo, test, fuzz, blender or all" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Debian's nodejs ships npm separately; other nodejs builds include it.
if [ "$want_validator" -eq 1 ] && ! command -v npm >/dev/null 2>&1; then missing+=(npm); fi
# Each package once (groups overlap).
if [ ${#missing[@]} -gt 0 ]; then
  mapfile -t missing < <(printf '%s\n' "${missing[@]}" | awk '!seen[$0]++')
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps (${groups[*]}): installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install-deps (${groups[*]}): all Debian packages present"
fi

# The Khronos glTF validator, pinned, installed into the project's own tools folder.
if [ "$want_validator" -eq 1 ] && [ ! -x tools/node_modules/.bin/gltf_validator ] &&
   [ ! -f tools/node_modules/gltf-validator/package.json ]; then
  mkdir -p tools
  (cd tools && npm install --no-audit --no-fund --silent gltf-validator@2.0.0-dev.3.10 >/dev/null) \
    || echo "install-deps: warning: npm could not install gltf-validator; glTF validation tests will fail under scripts/test.sh (PALPEBRA_REQUIRE_GLTF_VALIDATOR=1) and skip elsewhere" >&2
fi

# Sourced by run.sh and test.sh: install what is missing (Debian 12 packages), then configure
# and build. Idempotent: a second run installs nothing and rebuilds only what changed.
#
# Every package below is used; what for, so that the list can be audited against the build:
#   toolchain      cmake g++ gcc (C plugins) make pkg-config (epoxy, egl)
#   find_package   libglfw3-dev libglm-dev libopenimageio-dev libtomlplusplus-dev libcli11-dev
#                  libgtest-dev
#                  openimageio-tools: Debian's OpenImageIO CMake package exports targets for
#                  /usr/bin/iconvert, oiiotool …, and find_package(OpenImageIO) fails without them
#   pkg-config     libepoxy-dev libegl-dev
#   image I/O      libpng-dev libjpeg-dev: PNG and JPEG without OpenImageIO's ~255-library closure
#                  libdeflate-dev: the DEFLATE of every PNG Tamarin writes (faster than zlib)
#   models         libassimp-dev (OBJ, 3DS, PLY, glTF … in host/model/)
#   video          libavcodec-dev libavformat-dev libswscale-dev libavutil-dev (FFmpeg: replay
#                  --video and the window's recording encode, and the tests decode, .mp4 .webm
#                  .mkv .gif and animated .png in host/video/'s module only; Debian's libavcodec59
#                  brings the x264 and libvpx encoders and the FFV1 and APNG codecs)
#   window         libimgui-dev (Dear ImGui 1.86 and the sources of its GLFW and OpenGL 3
#                  backends, compiled by host/window/: the artist's panel of `tamarin run`)
#   importers      libpugixml-dev (RenderMonkey .rfx and Shader Designer .gdp in host/import/)
#   reports        nlohmann-json3-dev (header only: `report merge` and --shard-timings read the
#                  JSON reports replay writes)
#   at run time    libegl-mesa0 (Mesa's EGL, surfaceless platform) libgl1-mesa-dri (llvmpipe)
#                  fonts-dejavu-core (contact sheet labels) gnuplot-nox (bench.png, pngcairo)
#   tests          xvfb (test.sh starts one for the window tests)
#                  xdotool (the window tests move the pointer, click and type in the panel)
#                  xclip (the window tests read what a click on a console line copied)
#                  libx11-dev (the window tests read the window's pixels with XGetImage)
#                  clang-14 libclang-rt-14-dev (label fuzz: libFuzzer and ASan/UBSan need clang;
#                  clang-14 alone lacks the runtime libraries -fsanitize=fuzzer links)
#                  slurm-wlm munge (label slurm: the test starts munged, slurmctld and slurmd on
#                  this machine and runs docs/slurm/replay-array.sbatch as a real job array)
tamarin_packages=(
  cmake g++ gcc make pkg-config
  libglfw3-dev libglm-dev libopenimageio-dev openimageio-tools libepoxy-dev libtomlplusplus-dev
  libcli11-dev libpng-dev libjpeg-dev libdeflate-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libgtest-dev
  libassimp-dev libimgui-dev libpugixml-dev libavcodec-dev libavformat-dev libswscale-dev libavutil-dev nlohmann-json3-dev
  fonts-dejavu-core gnuplot-nox xvfb xdotool xclip libx11-dev clang-14 libclang-rt-14-dev
  slurm-wlm munge
)

tamarin_install_missing() {
  local missing=() p
  for p in "${tamarin_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || {
      echo "tamarin: error: these Debian packages are missing and installing them needs root or sudo: ${missing[*]}" >&2
      return 1
    }
    sudo=(sudo)
  fi
  echo "tamarin: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
  "${sudo[@]}" apt-get update -qq || {
    echo "tamarin: error: apt-get update failed: the Debian package archive must be reachable" >&2
    return 1
  }
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null || {
    echo "tamarin: error: apt-get install failed for: ${missing[*]}" >&2
    return 1
  }
}

# tamarin_build [TARGET]: configure, then build TARGET (default: everything, tests included).
# Progress is shown; the first build says what it is building and how long it took.
tamarin_build() {
  local target=${1:-all} werror=OFF first=""
  [ "${CI:-}" = "true" ] && werror=ON
  [ -f build/CMakeCache.txt ] || first=yes
  cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTAMARIN_WERROR="$werror" >/dev/null
  if [ -n "$first" ]; then
    if [ "$target" = all ]; then
      echo "tamarin: first build: executable, plugins and the test suite (about 5 minutes on 2 cores)" >&2
    else
      echo "tamarin: first build: the executable and its plugins (about 2 minutes on 2 cores; ./test.sh builds the tests)" >&2
    fi
  fi
  local start=$SECONDS
  cmake --build build -j "$(nproc)" --target "$target"
  [ -n "$first" ] && echo "tamarin: first build took $((SECONDS - start)) s" >&2
  return 0
}

# tamarin_unpack_samples: Debian's meshlab package carries 19 Shader Designer projects that the
# import tests read. The package is downloaded and unpacked (never installed) into build/samples
# once; without the archive the tests that need it skip and say why.
tamarin_unpack_samples() {
  local dest=build/samples/meshlab/usr/share/meshlab
  [ -d "$dest/shaders" ] && return 0
  local scratch
  scratch=$(mktemp -d)
  if (cd "$scratch" && apt-get download -qq meshlab >/dev/null 2>&1) &&
     dpkg-deb -x "$scratch"/meshlab_*.deb "$scratch/unpacked"; then
    mkdir -p "$dest"
    mv "$scratch/unpacked/usr/share/meshlab/shaders" "$dest/shaders"
  else
    echo "tamarin: note: Debian's meshlab package could not be downloaded; the Shader Designer import tests will skip" >&2
  fi
  rm -rf "$scratch"
  return 0
}

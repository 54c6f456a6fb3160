# Sourced by run.sh and test.sh: install what is missing (Debian 12 packages), then configure
# and build. Idempotent: a second run installs nothing and rebuilds only what changed.
tamarin_packages=(
  cmake g++ make pkg-config
  libglfw3-dev libglm-dev libopenimageio-dev libepoxy-dev libtomlplusplus-dev libcli11-dev
  libegl-dev libegl1-mesa-dev libgl1-mesa-dri libgtest-dev libbenchmark-dev libassimp-dev
  xvfb xauth fonts-dejavu-core gnuplot-nox
)

tamarin_install_missing() {
  local missing=()
  for p in "${tamarin_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "tamarin: installing ${missing[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

tamarin_build() {
  local werror=OFF
  [ "${CI:-}" = "true" ] && werror=ON
  cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTAMARIN_WERROR="$werror" >/dev/null
  cmake --build build -j "$(nproc)"
}

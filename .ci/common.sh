# Shared by .ci/setup and .ci/test: install missing Debian packages, configure and build.
set -euo pipefail
WALK_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
WALK_BUILD=${WALK_BUILD:-$WALK_ROOT/build}

walk_install_packages() {
  local missing=()
  while read -r pkg; do
    [[ -z "$pkg" || "$pkg" == \#* ]] && continue
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done < "$WALK_ROOT/.ci/packages"
  if ((${#missing[@]})); then
    echo "walk: installing ${missing[*]}"
    local sudo=""
    [[ $(id -u) -ne 0 ]] && sudo=sudo
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

walk_build() {
  cmake -S "$WALK_ROOT" -B "$WALK_BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$WALK_BUILD" -j"${WALK_JOBS:-2}"
}

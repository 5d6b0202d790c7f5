#!/bin/sh
# Executes every notebook in this folder in place and exports it to Markdown with its PNG figures.
#
#   notebooks_exported/export.sh [BUILD_DIR]      (BUILD_DIR default: <repo>/build)
#
# Installs the Python tools from Debian (apt-get), builds walk-pattern, walk-sim and walk-mpc,
# runs each notebook with `jupyter nbconvert --execute --inplace`, and writes
# md/<name>.md with its figures in md/<name>_files/. Run outputs (CSV, JSON) go to a scratch
# folder outside the repository (WALK_NB_SCRATCH, default a fresh mktemp -d).
# NOTEBOOKS="a.ipynb b.ipynb" limits the run to some notebooks.
set -eu

HERE=$(cd "$(dirname "$0")" && pwd)
REPO=$(cd "$HERE/.." && pwd)
BUILD=${1:-$REPO/build}
case $BUILD in /*) ;; *) BUILD=$(pwd)/$BUILD ;; esac

PACKAGES="python3-matplotlib python3-numpy python3-nbconvert python3-nbformat python3-ipykernel jupyter-nbconvert"
if ! /usr/bin/python3 -c 'import matplotlib, numpy, nbconvert, nbformat, ipykernel' 2>/dev/null ||
   ! command -v jupyter >/dev/null; then
  SUDO=; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get install -y --no-install-recommends $PACKAGES ||
    { $SUDO apt-get update && $SUDO apt-get install -y --no-install-recommends $PACKAGES; }
fi

[ -f "$BUILD/CMakeCache.txt" ] || cmake -S "$REPO" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD" -j2 --target walk-pattern walk-sim walk-mpc

SCRATCH=${WALK_NB_SCRATCH:-$(mktemp -d)}
export WALK_REPO="$REPO" WALK_BUILD_DIR="$BUILD" WALK_NB_SCRATCH="$SCRATCH" PYDEVD_DISABLE_FILE_VALIDATION=1

cd "$HERE"
for nb in ${NOTEBOOKS:-*.ipynb}; do
  name=${nb%.ipynb}
  echo "== $nb"
  jupyter nbconvert --to notebook --execute --inplace --ExecutePreprocessor.timeout=600 --ExecutePreprocessor.record_timing=False "$nb"
  rm -rf "md/${name}_files"
  jupyter nbconvert --to markdown --output-dir md "$nb"
done
echo "run outputs in $SCRATCH"

#!/usr/bin/env bash
# Installs every Debian 12 package that ConfocalDVR's build, tests and examples need.
# Idempotent: packages already installed are left alone, and nothing runs when none is missing.
#
#   scripts/setup-debian.sh --paraview  ParaView 5.11 SDK (bundles VTK 9.2): everything, plugin too
#   scripts/setup-debian.sh --vtk91     Debian's VTK 9.1 instead (no plugin). The two SDKs conflict
#                                       (python3-paraview vs python3-vtk9): choosing one removes
#                                       the other.
#   scripts/setup-debian.sh             the SDK already installed (as build.sh does), else ParaView
#   scripts/setup-debian.sh --list      print the package list and exit
set -euo pipefail

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed'; }

sdk=
list_only=0
for arg in "$@"; do
  case "$arg" in
    --paraview) sdk=paraview ;;
    --vtk91) sdk=vtk91 ;;
    --list) list_only=1 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "setup-debian.sh: unknown option '$arg'" >&2; exit 2 ;;
  esac
done
# Without a choice, keep the SDK that is there: build.sh and run-tests.sh must not switch it.
if [ -z "$sdk" ]; then
  if installed libvtk9-dev && ! installed paraview-dev; then sdk=vtk91; else sdk=paraview; fi
fi

# Build tools, image I/O, tests and benchmarks.
packages=(cmake ninja-build g++ make pkg-config git
  libopenimageio-dev openimageio-tools
  libopencv-core-dev # OpenImageIO's CMake target names /usr/include/opencv4
  libgtest-dev libbenchmark-dev
  xvfb xauth imagemagick xdotool # screenshots of the real GUI (Testing/ParaView/test_gui.py)
  python3 python3-numpy python3-tifffile python3-skimage python3-pil python3-matplotlib
  imagej
  clang-14 libclang-rt-14-dev) # libFuzzer and the sanitizers' runtime (scripts/fuzz.sh)
if [ "$sdk" = paraview ]; then
  # find_package(ParaView) also needs Qt5's CMake files and xmlpatterns (see docs/building.md).
  packages+=(paraview-dev python3-paraview qtbase5-dev qttools5-dev libqt5svg5-dev
    libqt5opengl5-dev qtxmlpatterns5-dev-tools
    mpi-default-bin) # mpirun for the MPI tests (Testing/Distributed, docs/distributed.md)
  # paraview-dev does not depend on the -dev packages its bundled VTK's CMake config looks for.
  packages+=(libhdf5-mpi-dev mpi-default-dev python3-mpi4py libnetcdf-dev libgdal-dev
    libavformat-dev libavcodec-dev libavutil-dev libswscale-dev libtheora-dev libgl2ps-dev
    libglew-dev libgl-dev libx11-dev libeigen3-dev libexpat1-dev libfreetype-dev libjpeg-dev
    libpng-dev libtiff-dev liblz4-dev liblzma-dev libxml2-dev libdouble-conversion-dev
    libutfcpp-dev)
  conflicting=(python3-vtk9 libvtk9-dev)
else
  packages+=(libvtk9-dev)
  conflicting=(python3-paraview paraview-dev)
fi

if [ "$list_only" = 1 ]; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

missing=()
for p in "${packages[@]}"; do
  if ! installed "$p"; then
    missing+=("$p")
  fi
done
# apt does not remove the other SDK by itself (its resolver gives up on the conflict): ask it to.
remove=()
for p in "${conflicting[@]}"; do
  if installed "$p"; then
    remove+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ] && [ ${#remove[@]} -eq 0 ]; then
  echo "setup-debian.sh: all ${#packages[@]} packages are installed ($sdk SDK)"
  exit 0
fi

sudo=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo=(sudo)
  else
    echo "setup-debian.sh: missing packages (${missing[*]}) and not root; run as root or install sudo" >&2
    exit 1
  fi
fi

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup-debian.sh: installing ${#missing[@]} missing package(s): ${missing[*]}"
fi
if [ ${#remove[@]} -gt 0 ]; then
  echo "setup-debian.sh: removing the other SDK: ${remove[*]}"
fi
apt_args=("${missing[@]}" "${remove[@]/%/-}") # "name-" tells apt-get install to remove it
export DEBIAN_FRONTEND=noninteractive
echo "+ apt-get update"
"${sudo[@]}" apt-get update -q
echo "+ apt-get install -y --no-install-recommends ${apt_args[*]}"
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${apt_args[@]}"
echo "setup-debian.sh: done"

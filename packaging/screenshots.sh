#!/bin/sh
# Regenerates the README's GUI screenshots (resources/screenshots/*.png) from a real workbench under Xvfb:
#   packaging/screenshots.sh [BUILD_DIR]   (default: build; needs the lb_screenshots target built)
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}
tool="$build/bin/lb_screenshots"
if [ ! -x "$tool" ]; then
  echo "screenshots.sh: $tool is missing; build it: cmake --build $build --target lb_screenshots" >&2
  exit 1
fi
unset WAYLAND_DISPLAY
exec xvfb-run -a -s "-screen 0 1920x1080x24" "$tool" "$here/resources/screenshots"

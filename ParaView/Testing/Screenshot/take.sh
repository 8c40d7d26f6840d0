#!/usr/bin/env bash
# Screenshot of ParaView's GUI with the "Piecewise Volume" representation,
# under Xvfb (no window manager: the window is placed by -geometry):
#   take.sh PLUGIN PYTHON3_PARAVIEW_ROOT OUT.png
# Needs x11-apps (xwd). The welcome dialog is turned off in a scratch HOME.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
plugin=$1 root=$2 out=$3
home=$(mktemp -d)
trap 'rm -rf "$home"; kill "$xvfb" 2>/dev/null || true' EXIT
mkdir -p "$home/.config/ParaView"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=0\n' > "$home/.config/ParaView/ParaView5.11.0.ini"
display=:$((90 + RANDOM % 100))
Xvfb "$display" -screen 0 1400x1100x24 -noreset >/dev/null 2>&1 &
xvfb=$!
sleep 2
HOME="$home" DISPLAY="$display" PYTHONPATH="$root/usr/lib/python3/dist-packages" \
  PIECEWISE_PLUGIN="$plugin" PIECEWISE_DATA="$here/../../../Testing/Data/post.vtk" \
  timeout 120 paraview -geometry 1400x1100+0+0 --script="$here/gui.py" >/dev/null 2>&1 &
sleep 40
DISPLAY="$display" xwd -root -silent > "$home/shot.xwd"
/usr/bin/python3 - "$home/shot.xwd" "$out" <<'PY'
import struct, sys
import numpy as np
from PIL import Image
b = open(sys.argv[1], "rb").read()
h = struct.unpack(">25I", b[:100])  # XWD header, big-endian
header, w, hgt, bytes_per_line, ncolors = h[0], h[4], h[5], h[12], h[19]
step = 4 if bytes_per_line >= 4 * w else 3
raw = np.frombuffer(b[header + 12 * ncolors:], dtype=np.uint8)
rgb = raw[:hgt * bytes_per_line].reshape(hgt, bytes_per_line)[:, :w * step]
rgb = rgb.reshape(hgt, w, step)[:, :, [2, 1, 0]]  # BGRx, least significant byte first
Image.fromarray(np.ascontiguousarray(rgb)).resize((w * 3 // 4, hgt * 3 // 4), Image.LANCZOS).save(sys.argv[2])
PY
pkill -f "paraview -geometry 1400x1100" || true
echo "wrote $out"

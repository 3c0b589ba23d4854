#!/usr/bin/env bash
# A screenshot of ParaView's GUI client with the QuadLayout pipeline: starts Xvfb, runs
# `paraview --script=gui_pipeline.py` (fresh settings, so the default layout), waits until the
# script has shown the pipeline, lets the GUI paint, saves the whole screen (grab_screen.py)
# and ends both processes.
#
# usage: gui_screenshot.sh PLUGIN MESH PNG      (PLUGIN: .../plugins/QuadLayout/QuadLayout.so)
# Needs paraview, Xvfb and python3 (all in .ci/paraview's packages).
set -u
here=$(cd "$(dirname "$0")" && pwd)
if [ ! -f "$2" ]; then
  echo "SKIPPED: $2 is absent (no shared folder)"
  exit 0
fi
plugin=$(realpath "$1") mesh=$(realpath "$2") png=$3
work=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

# Xvfb on a free display number that answers (a number's lock file can be stale or belong to
# a server of another process, e.g. outside a chroot).
display=
for attempt in 1 2 3 4 5; do
  number=$((100 + RANDOM % 800))
  [ -e "/tmp/.X$number-lock" ] && continue
  Xvfb ":$number" -screen 0 1600x1000x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
  xvfb=$!
  for i in $(seq 1 20); do
    DISPLAY=":$number" python3 "$here/grab_screen.py" --check && { display=":$number"; break; }
    sleep 0.5
  done
  [ -n "$display" ] && break
  kill "$xvfb" 2>/dev/null
done
[ -n "$display" ] || { echo "gui_screenshot: no X server came up"; exit 1; }
pids+=("$xvfb")

# Fresh user settings (the default layout), without the welcome dialog. -geometry is Qt's:
# the size and place of the first window (there is no window manager).
mkdir -p "$work/.config/ParaView"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=false\n' \
  >"$work/.config/ParaView/ParaView5.11.0.ini"  # a Qt setting, read by ParaViewMainWindow
HOME=$work DISPLAY=$display QUADLAYOUT_PLUGIN=$plugin \
  QUADLAYOUT_MESH=$mesh QUADLAYOUT_EXAMPLES=$here QUADLAYOUT_DONE=$work/done \
  paraview -geometry 1600x1000+0+0 --script="$here/gui_pipeline.py" >"$work/paraview.log" 2>&1 &
pids=("$!" "${pids[@]}")
for i in $(seq 1 480); do
  [ -e "$work/done" ] && break
  kill -0 "${pids[0]}" 2>/dev/null || break
  sleep 0.5
done
if [ "$(cat "$work/done" 2>/dev/null)" != shown ]; then
  cat "$work/paraview.log" "$work/done" 2>/dev/null
  echo "gui_screenshot: the GUI did not show the pipeline"
  exit 1
fi
# The script ran before the event loop painted the panels: grab until two grabs 2 s apart are
# the same picture (at most 30 s).
mkdir -p "$(dirname "$png")"
DISPLAY=$display python3 "$here/grab_screen.py" "$work/previous.png" >/dev/null
for i in $(seq 1 15); do
  sleep 2
  DISPLAY=$display python3 "$here/grab_screen.py" "$png" >/dev/null
  cmp -s "$png" "$work/previous.png" && break
  cp "$png" "$work/previous.png"
done
echo "grab_screen: wrote $png"

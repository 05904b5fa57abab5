#!/bin/sh
# Runs the Qt GUI test on the current display, or under xvfb-run when there is none.
# Exit code 77 (CTest: skipped) when neither a display nor xvfb-run is available.
xvfb_run="$1"
shift
if [ -n "$DISPLAY" ] || [ -n "$WAYLAND_DISPLAY" ]; then
  exec "$@"
fi
if [ -z "$xvfb_run" ] || [ ! -x "$xvfb_run" ]; then
  echo "ui_gui: skipped: no display and no xvfb-run (apt-get install xvfb xauth)"
  exit 77
fi
exec "$xvfb_run" -a -s "-screen 0 1600x1000x24" "$@"

#!/bin/sh
# The GUI's command line follows the README's exit-code table: 64 for bad flags, 66/65 for a
# scene that cannot be opened in --screenshot mode, 73 for a screenshot that cannot be saved
# (and no file left behind), 0 and a PNG otherwise. Runs under run_gui_test.sh (needs a display).
# Usage: test_gui_exit_codes.sh ATTACHE_BINARY SCENE
attache="$1"
scene="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

expect() {
  want="$1"
  shift
  "$attache" "$@" >"$tmp/out" 2>"$tmp/err"
  got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: attache $* exited $got, expected $want; stderr:"
    cat "$tmp/err"
    failures=$((failures + 1))
  elif [ "$want" -ne 0 ] && ! grep -q "attache: " "$tmp/err"; then
    echo "FAIL: attache $* exited $got without a message on stderr"
    failures=$((failures + 1))
  else
    echo "ok: attache $* -> $got"
  fi
}

expect 64 --no-such-flag
expect 64 "$scene" "$scene"
expect 64 --screenshot
expect 66 --screenshot "$tmp/missing.png" "$tmp/no-such-scene.yaml"
[ -e "$tmp/missing.png" ] && { echo "FAIL: screenshot written for a missing scene"; failures=$((failures + 1)); }
printf 'robot: [unclosed\n' >"$tmp/broken.yaml"
expect 65 --screenshot "$tmp/broken.png" "$tmp/broken.yaml"
expect 73 --screenshot "$tmp/no-such-dir/view.png" "$scene"
[ -e "$tmp/no-such-dir" ] && { echo "FAIL: the unwritable path was created"; failures=$((failures + 1)); }
expect 0 --screenshot "$tmp/view.png" "$scene"
if ! [ -s "$tmp/view.png" ] || [ "$(head -c 4 "$tmp/view.png" | tail -c 3)" != "PNG" ]; then
  echo "FAIL: no PNG written by a successful --screenshot"
  failures=$((failures + 1))
fi
[ "$failures" -eq 0 ]

#!/usr/bin/env bash
# Runs a command under xvfb-run, retrying (with another server number) when the X server did
# not come up: `xvfb-run -a` picks the display by lock files only, so a server of another
# process (or of the host, from a chroot) on the same number makes the client fail with
# "bad X server connection"; under load (a CI machine running other X tests beside it) three
# tries were seen to fail in a row, hence five with a pause.
# Usage: run-under-xvfb.sh XVFB_RUN COMMAND [ARGS...]
set -u
xvfb_run=$1
shift
for attempt in 1 2 3 4 5; do
  number=$((100 + (RANDOM % 800)))
  log=$(mktemp)
  "$xvfb_run" -a -n "$number" -s "-screen 0 1280x1024x24" "$@" > "$log" 2>&1
  status=$?
  if [ $status -eq 0 ] || ! grep -q "bad X server connection" "$log"; then
    cat "$log"
    rm -f "$log"
    exit $status
  fi
  echo "run-under-xvfb: X server $number did not come up (attempt $attempt), retrying" >&2
  rm -f "$log"
  sleep 1
done
exit 1

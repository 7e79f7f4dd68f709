#!/bin/bash
# teleop-launch --wrap 'STATION=THIS_SCRIPT MARKER': the first start of the station never becomes
# ready (it only sleeps, as a station whose DDS Security handshake stalled sends nothing); every
# later start runs the station. MARKER (a file path) records that the first start happened.
marker="$1"
shift
if [ ! -e "$marker" ]; then
  : >"$marker"
  exec sleep 120
fi
exec "$@"

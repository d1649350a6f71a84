#!/usr/bin/env bash
# Starts `deckhand station` (sim_core, tire_service, station) in DDS domain 99 on a free port,
# runs station_bench.mjs against it, then stops it with SIGTERM (launch's ProcessSet stops every
# child and removes the shared-memory files).
# Usage: bench/station/run_station_bench.sh [build-dir]   (needs node, chromium and
#        tests/station/browser/install.sh)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
build="${1:-$root/build}"
log="$(mktemp -d)/station_bench.log"
"$build/cli/deckhand" station "$root/data/scenarios/case3_straighten.yaml" --port 0 --domain 99 \
  --log-dir "$(dirname "$log")" > "$log" 2>&1 &
dpid=$!
trap 'kill -TERM $dpid 2>/dev/null; wait $dpid 2>/dev/null || true' EXIT
for _ in $(seq 1 300); do
  grep -q "station: open http" "$(dirname "$log")/station.log" 2>/dev/null && break
  sleep 0.1
done
port=$(sed -n 's/.*station: open http:\/\/127.0.0.1:\([0-9]*\)\/.*/\1/p' "$(dirname "$log")/station.log" | head -1)
spid=$(ps --ppid "$dpid" -o pid=,comm= | awk '$2 == "station" {print $1}')
echo "station on port $port (pid $spid)"
node "$here/station_bench.mjs" --port "$port" --station-pid "$spid" --chromium "${DECKHAND_CHROMIUM:-/usr/bin/chromium}" \
  --trials "${TRIALS:-10}"

#!/usr/bin/env bash
# Installs the pinned npm packages of the station's browser test (package-lock.json:
# puppeteer-core, which drives Debian's chromium; it downloads no browser) into
# tests/station/browser/node_modules with `npm ci`. Idempotent: returns at once when they are
# installed from the current lock file. Needs node and npm (Debian: nodejs, npm).
set -euo pipefail
cd "$(dirname "$0")"
if ! command -v npm >/dev/null 2>&1; then
  echo "station browser test: npm not found; the browser test will be skipped" >&2
  exit 0
fi
stamp=node_modules/.deckhand-lock
if [ -f "$stamp" ] && cmp -s package-lock.json "$stamp"; then
  exit 0
fi
PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error
cp package-lock.json "$stamp"
echo "station browser test: npm packages installed"

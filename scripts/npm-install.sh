#!/usr/bin/env bash
# Installs the pinned npm packages (package-lock.json) of one test folder into its
# node_modules with `npm ci`. Idempotent: returns at once when they are installed from the
# current lock file. Without npm it says what will be skipped and succeeds.
# usage: scripts/npm-install.sh <folder> <what uses them>
# npm is pointed at the system's CA bundle (unless NODE_EXTRA_CA_CERTS is set): a site's TLS
# proxy CA installed with update-ca-certificates then works, as it does for apt and git.
# No browser is downloaded (puppeteer-core drives Debian's chromium).
set -euo pipefail
dir=$1
what=$2
cd "$dir"
if ! command -v npm >/dev/null 2>&1; then
  echo "$what: npm not found; it will be skipped" >&2
  exit 0
fi
stamp=node_modules/.deckhand-lock
if [ -f "$stamp" ] && cmp -s package-lock.json "$stamp"; then
  exit 0
fi
if [ -z "${NODE_EXTRA_CA_CERTS:-}" ] && [ -f /etc/ssl/certs/ca-certificates.crt ]; then
  export NODE_EXTRA_CA_CERTS=/etc/ssl/certs/ca-certificates.crt
fi
PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error
cp package-lock.json "$stamp"
echo "$what: npm packages installed"

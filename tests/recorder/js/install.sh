#!/usr/bin/env bash
# Installs the pinned npm packages of the Node.js MCAP check (package-lock.json: @mcap/core)
# into tests/recorder/js/node_modules (scripts/npm-install.sh).
exec bash "$(dirname "$0")/../../../scripts/npm-install.sh" "$(dirname "$0")" "mcap js check"

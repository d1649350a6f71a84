#!/usr/bin/env bash
# Installs the pinned npm packages of the station's browser test (package-lock.json:
# puppeteer-core, which drives Debian's chromium) into tests/station/browser/node_modules
# (scripts/npm-install.sh).
exec bash "$(dirname "$0")/../../../scripts/npm-install.sh" "$(dirname "$0")" "station browser test"

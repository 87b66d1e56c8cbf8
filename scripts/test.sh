#!/usr/bin/env bash
# Runs every naoxcs test: installs what is missing, builds, runs ctest.
#   scripts/test.sh              the release build's tests
#   scripts/test.sh --sanitize   the AddressSanitizer + UBSan build's tests
set -euo pipefail
source "$(dirname "$0")/lib.sh"
naoxcs_ensure_packages
naoxcs_build "${1:-}"
export CYCLONEDDS_URI="file://$NAOXCS_ROOT/config/cyclonedds-loopback.xml"
naoxcs_log "running tests"
cd "$NAOXCS_BUILD"
ctest --output-on-failure -j "$(nproc)" --timeout 600

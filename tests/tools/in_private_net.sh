#!/usr/bin/env bash
# in_private_net.sh COMMAND...: runs COMMAND in a private network namespace
# with only loopback, multicast on, so LCM traffic of the test stays inside.
# Needs root; exits 77 (ctest SKIP_RETURN_CODE) otherwise.
set -euo pipefail
if [ "$(id -u)" != 0 ]; then echo "skipped: needs root for a private network namespace"; exit 77; fi
exec unshare -n sh -c 'ip link set lo up && ip link set lo multicast on &&
  ip route add 224.0.0.0/4 dev lo && exec "$@"' sh "$@"

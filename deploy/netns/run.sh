#!/usr/bin/env bash
# Runs a scenario with the three stations on three network-namespace "hosts" (docs/deployment.md,
# "Test bed: network namespaces"). The driver is deploy/netns/netns_run.py (--help); exec keeps
# this pid, which names the run's namespaces (tl<pid>_*).
exec /usr/bin/python3 "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")/netns_run.py" "$@"

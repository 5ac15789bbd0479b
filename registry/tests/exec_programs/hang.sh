#!/bin/sh
# An external triangulator that never ends, and starts a grandchild that never ends either.
# Usage: hang.sh PIDFILE INPUT OUTBASE. The grandchild's pid goes to PIDFILE and the input's
# path to PIDFILE.input, so that a test can check that neither outlives the run.
sleep 100000 &
echo $! >"$1.tmp" && mv "$1.tmp" "$1"
echo "$2" >"$1.input"
sleep 100000

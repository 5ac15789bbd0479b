#!/bin/sh
# An external triangulator that dies by SIGSEGV, as a crashing program does.
echo "segv: about to crash on $1" >&2
kill -SEGV $$

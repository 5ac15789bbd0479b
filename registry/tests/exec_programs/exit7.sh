#!/bin/sh
# An external triangulator that gives up with exit status 7 and says why on stderr.
echo "exit7: cannot triangulate $1" >&2
exit 7

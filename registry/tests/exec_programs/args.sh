#!/bin/sh
# Checks that its first two arguments arrived as single words, untouched by any shell
# ('two words' and '$HOME;*,x'), then runs the rest of its command line: PROGRAM INPUT OUTBASE.
if [ "$1" != "two words" ] || [ "$2" != '$HOME;*,x' ]; then
  echo "args.sh: got [$1] [$2]" >&2
  exit 9
fi
shift 2
exec "$@"

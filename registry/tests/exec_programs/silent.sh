#!/bin/sh
# An external triangulator that exits 0 without writing anything.
exit 0

#!/bin/sh
# An external triangulator that exits 0 after writing a .node and an .ele that is no mesh.
cp "$1" "$2.node"
echo "this is not a triangle list" >"$2.ele"

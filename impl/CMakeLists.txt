# The reference triangulators (and the constrained one, cdt), one folder and one library each. An implementation links
# core and predicates only: never oracle/, properties/, another implementation or CGAL.
foreach(part bowyer_watson dnc flip sweep lift cdt)
  add_subdirectory(${part})
endforeach()

# Unit tests of solver/physics: drag laws, terminal velocity (and its bracketed root finder), van der Waals and the
# modified cohesion model (eqs. 2.8-2.12), Table 1's characteristic quantities.
cgcm_add_gtest(test_physics LABELS unit
  SOURCES test_drag.cpp test_terminal_velocity.cpp test_modified_cohesion.cpp test_table1.cpp test_root_finding.cpp
  LIBS cgcm_physics)

# Physics against analytic results (design.md §5).
gw_add_test(verification_dem LABEL verification
  SOURCES dem/test_collision.cpp dem/test_conservation.cpp dem/test_static_packing.cpp
          dem/test_friction_rotation.cpp dem/test_stability.cpp
  LIBS gw_dem gw_common)

# DEM engine tests (issue 3). Default set: label physics (< ~1 min CPU in all);
# the larger validation runs carry the label slow.
cgcm_add_gtest(dem_binary_collision_test LABELS physics SOURCES binary_collision_test.cpp LIBS cgcm_dem)
cgcm_add_gtest(dem_oblique_collision_test LABELS physics SOURCES oblique_collision_test.cpp LIBS cgcm_dem)
cgcm_add_gtest(dem_cohesive_collision_test LABELS physics SOURCES cohesive_collision_test.cpp LIBS cgcm_dem)
cgcm_add_gtest(dem_periodic_test LABELS physics SOURCES periodic_test.cpp LIBS cgcm_dem)
cgcm_add_gtest(dem_haff_test LABELS physics SOURCES haff_test.cpp LIBS cgcm_accuracy)
cgcm_add_gtest(dem_haff_slow_test LABELS slow SOURCES haff_slow_test.cpp LIBS cgcm_accuracy TIMEOUT 1200)
cgcm_add_gtest(dem_hard_cases_test LABELS physics SOURCES hard_cases_test.cpp LIBS cgcm_dem)
cgcm_add_gtest(dem_contact_law_test LABELS unit SOURCES contact_law_test.cpp LIBS cgcm_dem)
cgcm_add_gtest(dem_history_store_test LABELS unit SOURCES history_store_test.cpp LIBS cgcm_dem)
# Frozen forces of a small configuration against tests/dem/frozen_forces.json (refactor guard)
cgcm_add_gtest(dem_frozen_forces_test LABELS unit SOURCES frozen_forces_test.cpp LIBS cgcm_dem nlohmann_json::nlohmann_json)
target_compile_definitions(dem_frozen_forces_test PRIVATE CGCM_FROZEN_FORCES_JSON="${CMAKE_CURRENT_SOURCE_DIR}/frozen_forces.json")
cgcm_add_gtest(dem_energy_conservation_test LABELS unit SOURCES energy_conservation_test.cpp LIBS cgcm_dem)
# Lees-Edwards sliding boundary (issue 16 §4): sheared images, contacts across the face,
# peculiar momentum, restart, viscous heating
cgcm_add_gtest(dem_lees_edwards_test LABELS physics SOURCES lees_edwards_test.cpp LIBS cgcm_dem)
# Homogeneous shear against Table 2 (eqs. 3.5, 3.10): a short run in the default set, the long one slow
cgcm_add_gtest(dem_sheared_gas_test LABELS physics SOURCES sheared_gas_test.cpp LIBS cgcm_dem cgcm_closures)
cgcm_add_gtest(dem_sheared_gas_slow_test LABELS slow SOURCES sheared_gas_slow_test.cpp LIBS cgcm_dem cgcm_closures TIMEOUT 1800)
# The contact-part contract (issue 13): force = derivative of each part's elastic energy,
# a part from outside solver/dem through the unmodified kernel, the range factor from the law
cgcm_add_gtest(dem_contact_contract_test LABELS unit SOURCES contact_contract_test.cpp LIBS cgcm_dem)
# Total energy (kinetic + rotational + the parts' elastic energies) through elastic binary
# contacts: frictionless, sticking frictional (less the Mindlin stiffness work), cohesive
cgcm_add_gtest(dem_contact_energy_test LABELS unit SOURCES contact_energy_test.cpp LIBS cgcm_dem)
# The lane kernel (four pairs per evaluation) against the scalar kernel, bit for bit, for
# every law and rotation on/off
cgcm_add_gtest(dem_lane_kernel_test LABELS unit SOURCES lane_kernel_test.cpp LIBS cgcm_dem)
# The element-wise velocity-Verlet kicks of equal particles against the per-particle loops,
# bit for bit (solver/dem/verlet.hpp)
cgcm_add_gtest(dem_verlet_test LABELS unit SOURCES verlet_test.cpp LIBS cgcm_dem)

# libero_10 task 8. LIBERO source: bddl_files/libero_10/KITCHEN_SCENE8_put_both_moka_pots_on_the_stove.bddl
suite: libero_10
index: 8
libero_file: KITCHEN_SCENE8_put_both_moka_pots_on_the_stove
instruction: put both moka pots on the stove
arena: kitchen
max_steps: 520
shrink_regions_by_radius: false
# Regions on kitchen_table: x/y ranges in the table frame (m), optional yaw range (rad).
regions:
  flat_stove_region: {x: [-0.21, -0.19], y: [-0.21, -0.19], yaw: [0.0, 0.0]}
  moka_pot_1_region: {x: [-0.075, -0.025], y: [0.225, 0.275]}
  moka_pot_2_region: {x: [0.025, 0.075], y: [0.025, 0.075]}
fixtures:
  - {name: flat_stove_1, category: flat_stove, on: kitchen_table/flat_stove_region}
objects:
  - {name: moka_pot_1, category: moka_pot, on: kitchen_table/moka_pot_1_region}
  - {name: moka_pot_2, category: moka_pot, on: kitchen_table/moka_pot_2_region}
init:
  - [TurnOn, flat_stove_1]
goal:
  - [On, moka_pot_1, flat_stove_1/cook_region]
  - [On, moka_pot_2, flat_stove_1/cook_region]
  - [TurnOn, flat_stove_1]

# libero_10 task 2. LIBERO source: bddl_files/libero_10/KITCHEN_SCENE3_turn_on_the_stove_and_put_the_moka_pot_on_it.bddl
suite: libero_10
index: 2
libero_file: KITCHEN_SCENE3_turn_on_the_stove_and_put_the_moka_pot_on_it
instruction: turn on the stove and put the moka pot on it
arena: kitchen
max_steps: 520
shrink_regions_by_radius: false
# Regions on kitchen_table: x/y ranges in the table frame (m), optional yaw range (rad).
regions:
  flat_stove_region: {x: [-0.21, -0.19], y: [0.19, 0.21], yaw: [0.0, 0.0]}
  frypan_region: {x: [-0.075, -0.025], y: [-0.275, -0.225]}
  moka_pot_region: {x: [0.025, 0.075], y: [-0.025, 0.025]}
fixtures:
  - {name: flat_stove_1, category: flat_stove, on: kitchen_table/flat_stove_region}
objects:
  - {name: chefmate_8_frypan_1, category: chefmate_8_frypan, on: kitchen_table/frypan_region}
  - {name: moka_pot_1, category: moka_pot, on: kitchen_table/moka_pot_region}
goal:
  - [TurnOn, flat_stove_1]
  - [On, moka_pot_1, flat_stove_1/cook_region]

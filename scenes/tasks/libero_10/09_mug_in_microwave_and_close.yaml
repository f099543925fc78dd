# libero_10 task 9. LIBERO source: bddl_files/libero_10/KITCHEN_SCENE6_put_the_yellow_and_white_mug_in_the_microwave_and_close_it.bddl
suite: libero_10
index: 9
libero_file: KITCHEN_SCENE6_put_the_yellow_and_white_mug_in_the_microwave_and_close_it
instruction: put the yellow and white mug in the microwave and close it
arena: kitchen
max_steps: 520
shrink_regions_by_radius: false
# Regions on kitchen_table: x/y ranges in the table frame (m), optional yaw range (rad).
regions:
  microwave_region: {x: [-0.01, 0.01], y: [0.34, 0.36], yaw: [0.0, 0.0]}
  white_yellow_mug_region: {x: [-0.025, 0.025], y: [-0.025, 0.025]}
  porcelain_mug_region: {x: [-0.125, -0.075], y: [-0.275, -0.225]}
fixtures:
  - {name: microwave_1, category: microwave, on: kitchen_table/microwave_region}
objects:
  - {name: white_yellow_mug_1, category: white_yellow_mug, on: kitchen_table/white_yellow_mug_region}
  - {name: porcelain_mug_1, category: porcelain_mug, on: kitchen_table/porcelain_mug_region}
init:
  - [Open, microwave_1]
goal:
  - [In, white_yellow_mug_1, microwave_1/heating_region]
  - [Close, microwave_1]

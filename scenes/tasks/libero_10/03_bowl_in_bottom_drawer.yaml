# libero_10 task 3. LIBERO source: bddl_files/libero_10/KITCHEN_SCENE4_put_the_black_bowl_in_the_bottom_drawer_of_the_cabinet_and_close_it.bddl
suite: libero_10
index: 3
libero_file: KITCHEN_SCENE4_put_the_black_bowl_in_the_bottom_drawer_of_the_cabinet_and_close_it
instruction: put the black bowl in the bottom drawer of the cabinet and close it
arena: kitchen
max_steps: 520
shrink_regions_by_radius: false
# Regions on kitchen_table: x/y ranges in the table frame (m), optional yaw range (rad).
regions:
  white_cabinet_region: {x: [-0.01, 0.01], y: [0.29, 0.31], yaw: [0.0, 0.0]}
  wine_rack_region: {x: [-0.11, -0.09], y: [-0.31, -0.29], yaw: [3.141593, 3.141593]}
  akita_black_bowl_region: {x: [0.005, 0.055], y: [-0.075, -0.025]}
  wine_bottle_region: {x: [-0.175, -0.125], y: [0.025, 0.075]}
fixtures:
  - {name: white_cabinet_1, category: white_cabinet, on: kitchen_table/white_cabinet_region}
  - {name: wine_rack_1, category: wine_rack, on: kitchen_table/wine_rack_region}
objects:
  - {name: akita_black_bowl_1, category: akita_black_bowl, on: kitchen_table/akita_black_bowl_region}
  - {name: wine_bottle_1, category: wine_bottle, on: kitchen_table/wine_bottle_region}
init:
  - [Open, white_cabinet_1/bottom_region]
goal:
  - [Close, white_cabinet_1/bottom_region]
  - [In, akita_black_bowl_1, white_cabinet_1/bottom_region]

# libero_spatial task 5. LIBERO source: bddl_files/libero_spatial/pick_up_the_black_bowl_on_the_ramekin_and_place_it_on_the_plate.bddl
suite: libero_spatial
index: 5
libero_file: pick_up_the_black_bowl_on_the_ramekin_and_place_it_on_the_plate
instruction: pick up the black bowl on the ramekin and place it on the plate
arena: tabletop
max_steps: 220
shrink_regions_by_radius: true
# Regions on main_table: x/y ranges in the table frame (m), optional yaw range (rad).
regions:
  plate_region: {x: [0.05, 0.07], y: [0.19, 0.21]}
  next_to_plate_region: {x: [0.0, 0.02], y: [0.3, 0.32]}
  box_region: {x: [0.06, 0.08], y: [0.02, 0.04]}
  next_to_box_region: {x: [0.12, 0.14], y: [-0.08, -0.06]}
  between_plate_ramekin_region: {x: [-0.06, -0.04], y: [0.19, 0.21]}
  ramekin_region: {x: [-0.21, -0.19], y: [0.19, 0.21]}
  next_to_ramekin_region: {x: [-0.19, -0.17], y: [0.31, 0.33]}
  table_center: {x: [-0.1, -0.05], y: [-0.01, 0.01]}
  table_front: {x: [0.19, 0.21], y: [-0.01, 0.01]}
  cabinet_region: {x: [0.02, 0.04], y: [-0.28, -0.26], yaw: [2.6614, 2.7242]}
  stove_region: {x: [-0.42, -0.4], y: [-0.15, -0.13]}
fixtures:
  - {name: wooden_cabinet_1, category: wooden_cabinet, on: main_table/cabinet_region}
  - {name: flat_stove_1, category: flat_stove, on: main_table/stove_region}
objects:
  - {name: akita_black_bowl_1, category: akita_black_bowl, on: glazed_rim_porcelain_ramekin_1}
  - {name: akita_black_bowl_2, category: akita_black_bowl, on: cookies_1}
  - {name: cookies_1, category: cookies, on: main_table/box_region}
  - {name: glazed_rim_porcelain_ramekin_1, category: glazed_rim_porcelain_ramekin, on: main_table/ramekin_region}
  - {name: plate_1, category: plate, on: main_table/plate_region}
goal:
  - [On, akita_black_bowl_1, plate_1]

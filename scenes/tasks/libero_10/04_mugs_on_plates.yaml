# libero_10 task 4. LIBERO source: bddl_files/libero_10/LIVING_ROOM_SCENE5_put_the_white_mug_on_the_left_plate_and_put_the_yellow_and_white_mug_on_the_right_plate.bddl
suite: libero_10
index: 4
libero_file: LIVING_ROOM_SCENE5_put_the_white_mug_on_the_left_plate_and_put_the_yellow_and_white_mug_on_the_right_plate
instruction: put the white mug on the left plate and put the yellow and white mug on the right plate
arena: living_room
max_steps: 520
shrink_regions_by_radius: false
# Regions on living_room_table: x/y ranges in the table frame (m), optional yaw range (rad).
regions:
  plate_left_region: {x: [-0.025, 0.025], y: [-0.325, -0.275]}
  plate_right_region: {x: [-0.025, 0.025], y: [0.275, 0.325]}
  porcelain_mug_region: {x: [-0.125, -0.075], y: [-0.175, -0.125]}
  white_yellow_mug_region: {x: [-0.075, -0.025], y: [0.075, 0.125]}
  red_coffee_mug_region: {x: [-0.225, -0.175], y: [-0.025, 0.025]}
objects:
  - {name: porcelain_mug_1, category: porcelain_mug, on: living_room_table/porcelain_mug_region}
  - {name: red_coffee_mug_1, category: red_coffee_mug, on: living_room_table/red_coffee_mug_region}
  - {name: white_yellow_mug_1, category: white_yellow_mug, on: living_room_table/white_yellow_mug_region}
  - {name: plate_1, category: plate, on: living_room_table/plate_left_region}
  - {name: plate_2, category: plate, on: living_room_table/plate_right_region}
goal:
  - [On, porcelain_mug_1, plate_1]
  - [On, white_yellow_mug_1, plate_2]

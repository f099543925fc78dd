# libero_10 task 6. LIBERO source: bddl_files/libero_10/LIVING_ROOM_SCENE6_put_the_white_mug_on_the_plate_and_put_the_chocolate_pudding_to_the_right_of_the_plate.bddl
suite: libero_10
index: 6
libero_file: LIVING_ROOM_SCENE6_put_the_white_mug_on_the_plate_and_put_the_chocolate_pudding_to_the_right_of_the_plate
instruction: put the white mug on the plate and put the chocolate pudding to the right of the plate
arena: living_room
max_steps: 520
shrink_regions_by_radius: false
# Regions on living_room_table: x/y ranges in the table frame (m), optional yaw range (rad).
regions:
  plate_region: {x: [0.125, 0.175], y: [-0.025, 0.025]}
  porcelain_mug_region: {x: [-0.125, -0.075], y: [-0.175, -0.125]}
  chocolate_pudding_region: {x: [-0.075, -0.025], y: [0.075, 0.125]}
  red_coffee_mug_region: {x: [-0.225, -0.175], y: [-0.025, 0.025]}
  plate_left_region: {x: [0.1, 0.2], y: [-0.15, -0.05]}
  plate_right_region: {x: [0.1, 0.2], y: [0.05, 0.15]}
objects:
  - {name: porcelain_mug_1, category: porcelain_mug, on: living_room_table/porcelain_mug_region}
  - {name: red_coffee_mug_1, category: red_coffee_mug, on: living_room_table/red_coffee_mug_region}
  - {name: plate_1, category: plate, on: living_room_table/plate_region}
  - {name: chocolate_pudding_1, category: chocolate_pudding, on: living_room_table/chocolate_pudding_region}
goal:
  - [On, porcelain_mug_1, plate_1]
  - [On, chocolate_pudding_1, living_room_table/plate_right_region]

# libero_10 task 5. LIBERO source: bddl_files/libero_10/STUDY_SCENE1_pick_up_the_book_and_place_it_in_the_back_compartment_of_the_caddy.bddl
suite: libero_10
index: 5
libero_file: STUDY_SCENE1_pick_up_the_book_and_place_it_in_the_back_compartment_of_the_caddy
instruction: pick up the book and place it in the back compartment of the caddy
arena: study
max_steps: 520
shrink_regions_by_radius: false
# Regions on study_table: x/y ranges in the table frame (m), optional yaw range (rad).
regions:
  desk_caddy_region: {x: [-0.21, -0.19], y: [-0.15, -0.13], yaw: [3.141593, 3.141593]}
  black_book_region: {x: [-0.025, 0.025], y: [0.125, 0.175], yaw: [-1.570796, -0.785398]}
  white_yellow_mug_region: {x: [0.075, 0.125], y: [-0.025, 0.025]}
fixtures:
  - {name: desk_caddy_1, category: desk_caddy, on: study_table/desk_caddy_region}
objects:
  - {name: black_book_1, category: black_book, on: study_table/black_book_region}
  - {name: white_yellow_mug_1, category: white_yellow_mug, on: study_table/white_yellow_mug_region}
goal:
  - [In, black_book_1, desk_caddy_1/back_contain_region]

# libero_10 task 7. LIBERO source: bddl_files/libero_10/LIVING_ROOM_SCENE1_put_both_the_alphabet_soup_and_the_cream_cheese_box_in_the_basket.bddl
suite: libero_10
index: 7
libero_file: LIVING_ROOM_SCENE1_put_both_the_alphabet_soup_and_the_cream_cheese_box_in_the_basket
instruction: put both the alphabet soup and the cream cheese box in the basket
arena: living_room
max_steps: 520
shrink_regions_by_radius: false
# Regions on living_room_table: x/y ranges in the table frame (m), optional yaw range (rad).
regions:
  basket_region: {x: [-0.01, 0.01], y: [0.25, 0.27]}
  alphabet_soup_region: {x: [0.025, 0.075], y: [-0.125, -0.075]}
  cream_cheese_region: {x: [-0.175, -0.125], y: [0.035, 0.085]}
  tomato_sauce_region: {x: [0.075, 0.125], y: [-0.225, -0.175]}
  ketchup_region: {x: [-0.225, -0.175], y: [-0.175, -0.125]}
objects:
  - {name: alphabet_soup_1, category: alphabet_soup, on: living_room_table/alphabet_soup_region}
  - {name: cream_cheese_1, category: cream_cheese, on: living_room_table/cream_cheese_region}
  - {name: tomato_sauce_1, category: tomato_sauce, on: living_room_table/tomato_sauce_region}
  - {name: ketchup_1, category: ketchup, on: living_room_table/ketchup_region}
  - {name: basket_1, category: basket, on: living_room_table/basket_region}
goal:
  - [In, alphabet_soup_1, basket_1/contain_region]
  - [In, cream_cheese_1, basket_1/contain_region]

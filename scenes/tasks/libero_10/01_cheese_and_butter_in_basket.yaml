# libero_10 task 1. LIBERO source: bddl_files/libero_10/LIVING_ROOM_SCENE2_put_both_the_cream_cheese_box_and_the_butter_in_the_basket.bddl
suite: libero_10
index: 1
libero_file: LIVING_ROOM_SCENE2_put_both_the_cream_cheese_box_and_the_butter_in_the_basket
instruction: put both the cream cheese box and the butter in the basket
arena: living_room
max_steps: 520
shrink_regions_by_radius: false
# Regions on living_room_table: x/y ranges in the table frame (m), optional yaw range (rad).
regions:
  basket_region: {x: [-0.01, 0.01], y: [0.25, 0.27]}
  milk_region: {x: [0.025, 0.075], y: [-0.125, -0.075]}
  cream_cheese_region: {x: [0.075, 0.125], y: [-0.225, -0.175]}
  orange_juice_region: {x: [-0.025, 0.025], y: [-0.275, -0.225]}
  tomato_sauce_region: {x: [-0.125, -0.075], y: [0.025, 0.075]}
  alphabet_soup_region: {x: [-0.125, -0.075], y: [-0.175, -0.125]}
  butter_region: {x: [0.025, 0.075], y: [0.025, 0.075]}
  ketchup_region: {x: [-0.275, -0.225], y: [-0.175, -0.125]}
objects:
  - {name: alphabet_soup_1, category: alphabet_soup, on: living_room_table/alphabet_soup_region}
  - {name: cream_cheese_1, category: cream_cheese, on: living_room_table/cream_cheese_region}
  - {name: tomato_sauce_1, category: tomato_sauce, on: living_room_table/tomato_sauce_region}
  - {name: ketchup_1, category: ketchup, on: living_room_table/ketchup_region}
  - {name: orange_juice_1, category: orange_juice, on: living_room_table/orange_juice_region}
  - {name: milk_1, category: milk, on: living_room_table/milk_region}
  - {name: butter_1, category: butter, on: living_room_table/butter_region}
  - {name: basket_1, category: basket, on: living_room_table/basket_region}
goal:
  - [In, cream_cheese_1, basket_1/contain_region]
  - [In, butter_1, basket_1/contain_region]

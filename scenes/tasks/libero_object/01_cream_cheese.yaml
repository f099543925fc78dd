# libero_object task 1. LIBERO source: bddl_files/libero_object/pick_up_the_cream_cheese_and_place_it_in_the_basket.bddl
suite: libero_object
index: 1
libero_file: pick_up_the_cream_cheese_and_place_it_in_the_basket
instruction: pick up the cream cheese and place it in the basket
arena: floor
max_steps: 280
shrink_regions_by_radius: true
# Regions on floor: x/y ranges in the table frame (m), optional yaw range (rad).
regions:
  bin_region: {x: [-0.01, 0.01], y: [0.25, 0.27]}
  target_object_region: {x: [0.025, 0.075], y: [-0.125, -0.075]}
  other_object_region_0: {x: [-0.145, -0.095], y: [-0.265, -0.215]}
  other_object_region_1: {x: [-0.175, -0.125], y: [0.035, 0.085]}
  other_object_region_2: {x: [0.075, 0.125], y: [-0.225, -0.175]}
  other_object_region_3: {x: [0.125, 0.175], y: [0.005, 0.055]}
  other_object_region_4: {x: [-0.225, -0.175], y: [-0.105, -0.055]}
objects:
  - {name: cream_cheese_1, category: cream_cheese, on: floor/target_object_region}
  - {name: alphabet_soup_1, category: alphabet_soup, on: floor/other_object_region_0}
  - {name: milk_1, category: milk, on: floor/other_object_region_1}
  - {name: tomato_sauce_1, category: tomato_sauce, on: floor/other_object_region_2}
  - {name: butter_1, category: butter, on: floor/other_object_region_3}
  - {name: orange_juice_1, category: orange_juice, on: floor/other_object_region_4}
  - {name: basket_1, category: basket, on: floor/bin_region}
goal:
  - [In, cream_cheese_1, basket_1/contain_region]

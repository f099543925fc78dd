# libero_object task 8. LIBERO source: bddl_files/libero_object/pick_up_the_chocolate_pudding_and_place_it_in_the_basket.bddl
suite: libero_object
index: 8
libero_file: pick_up_the_chocolate_pudding_and_place_it_in_the_basket
instruction: pick up the chocolate pudding and place it in the basket
arena: floor
max_steps: 280
shrink_regions_by_radius: true
# Regions on floor: x/y ranges in the table frame (m), optional yaw range (rad).
regions:
  bin_region: {x: [-0.01, 0.01], y: [0.25, 0.27]}
  target_object_region: {x: [-0.145, -0.095], y: [-0.265, -0.215]}
  other_object_region_0: {x: [0.025, 0.075], y: [-0.125, -0.075]}
  other_object_region_1: {x: [-0.175, -0.125], y: [0.035, 0.085]}
  other_object_region_2: {x: [0.075, 0.125], y: [-0.225, -0.175]}
  other_object_region_3: {x: [0.125, 0.175], y: [0.005, 0.055]}
  other_object_region_4: {x: [-0.225, -0.175], y: [-0.105, -0.055]}
objects:
  - {name: chocolate_pudding_1, category: chocolate_pudding, on: floor/target_object_region}
  - {name: orange_juice_1, category: orange_juice, on: floor/other_object_region_0}
  - {name: bbq_sauce_1, category: bbq_sauce, on: floor/other_object_region_1}
  - {name: ketchup_1, category: ketchup, on: floor/other_object_region_2}
  - {name: salad_dressing_1, category: salad_dressing, on: floor/other_object_region_3}
  - {name: alphabet_soup_1, category: alphabet_soup, on: floor/other_object_region_4}
  - {name: basket_1, category: basket, on: floor/bin_region}
goal:
  - [In, chocolate_pudding_1, basket_1/contain_region]

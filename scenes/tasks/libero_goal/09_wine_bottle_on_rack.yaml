# libero_goal task 9. LIBERO source: bddl_files/libero_goal/put_the_wine_bottle_on_the_rack.bddl
suite: libero_goal
index: 9
libero_file: put_the_wine_bottle_on_the_rack
instruction: put the wine bottle on the rack
arena: tabletop
max_steps: 300
shrink_regions_by_radius: true
# Regions on main_table: x/y ranges in the table frame (m), optional yaw range (rad).
regions:
  plate_region: {x: [0.04, 0.06], y: [-0.03, -0.01]}
  akita_black_bowl_region: {x: [-0.1, -0.08], y: [-0.01, 0.01]}
  wine_bottle_region: {x: [-0.21, -0.19], y: [-0.06, -0.04]}
  cream_cheese_region: {x: [-0.06, -0.04], y: [0.12, 0.14]}
  stove_front_region: {x: [-0.09, -0.01], y: [0.17, 0.25]}
  cabinet_region: {x: [0.02, 0.04], y: [-0.25, -0.23], yaw: [3.141593, 3.141593]}
  stove_region: {x: [-0.42, -0.4], y: [0.2, 0.22]}
  wine_rack_region: {x: [-0.27, -0.25], y: [-0.27, -0.25], yaw: [3.141593, 3.141593]}
fixtures:
  - {name: wooden_cabinet_1, category: wooden_cabinet, on: main_table/cabinet_region}
  - {name: flat_stove_1, category: flat_stove, on: main_table/stove_region}
  - {name: wine_rack_1, category: wine_rack, on: main_table/wine_rack_region}
objects:
  - {name: akita_black_bowl_1, category: akita_black_bowl, on: main_table/akita_black_bowl_region}
  - {name: cream_cheese_1, category: cream_cheese, on: main_table/cream_cheese_region}
  - {name: wine_bottle_1, category: wine_bottle, on: main_table/wine_bottle_region}
  - {name: plate_1, category: plate, on: main_table/plate_region}
goal:
  - [On, wine_bottle_1, wine_rack_1/top_region]

# foresight_sim: MuJoCo world, robot, OSC control, rendering, environment API.
# Sub-folders (tasks/, predicates/, expert/, ...) each define their own target.
foresight_add_subdirs()

# @package _global_
# The training physics as the sim and robot groups set it: no held-out change. The other files
# of this group are held-out profiles (bezlab-eval physics=<name>, or bezlab-train physics=<name>
# to train in one); each changes sim.* / robot.* on top of the chosen sim and robot.

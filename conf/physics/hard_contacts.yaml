# @package _global_
# Held-out physics: harder contacts (5 ms time constant) and an elliptic friction cone.
sim: {contact_solref: [0.005, 1.0], cone: elliptic}

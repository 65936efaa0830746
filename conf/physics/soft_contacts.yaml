# @package _global_
# Held-out physics: softer contacts (contact time constant 50 ms instead of 20 ms).
sim: {contact_solref: [0.05, 1.0]}

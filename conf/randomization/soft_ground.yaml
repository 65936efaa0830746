# Soft ground only: every geom's contact time constant drawn 1 to 3 times nominal (20-60 ms), the
# friction and the drives left alone. randomization=ground drew the friction too (down to 0.45),
# and its fine-tunes lost their aim or speed; this asks whether the softness alone is learnt.
# physics=soft_contacts (2.5x) lies inside the range: say so beside its numbers.
enabled: true
contact_time: {dist: uniform, low: 1.0, high: 3.0}

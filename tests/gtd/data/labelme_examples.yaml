# Label map for labelme's own examples (Debian's labelme-examples), used by the tests:
# object label -> grasp types; [] ignores the shape; "*" is the default for labels not listed.
kong_air_dog_squeakair_tennis_ball: [power, precision]
mead_index_cards: [pinch]
highland_6539_self_stick_notes: [pinch, tripod]
shelf: []
bottle: [large_wrap, pinch]
_background_: []
__ignore__: []
"*": []

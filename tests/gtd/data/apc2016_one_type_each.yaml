# labelme's tutorial image, each object label to a grasp type of its own, so that the masks of
# the import can be compared label by label with labelme's label.png.
shelf: [large_wrap]
highland_6539_self_stick_notes: [small_wrap]
kong_air_dog_squeakair_tennis_ball: [power]
mead_index_cards: [pinch]

# label map for `gtd-data import-labelme/import-coco --map`, from /usr/share/doc/labelme-examples/examples/tutorial
# object label -> grasp types; [] ignores the label's shapes; a "*" entry is the
# default for labels not listed. Grasp types: large_wrap, small_wrap, power, pinch, precision, tripod.
# Every label that is not a grasp type is ignored until you give it grasp types.
"highland_6539_self_stick_notes": []  # 1 shape in 1 file
"kong_air_dog_squeakair_tennis_ball": []  # 1 shape in 1 file
"mead_index_cards": []  # 1 shape in 1 file
"shelf": []  # 1 shape in 1 file

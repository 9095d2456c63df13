# labelme's primitives example: each shape type (its label) to a grasp type of its own.
rectangle: [large_wrap]
line: [small_wrap]
circle: [power]
polygon: [pinch]
line_strip: [precision]
point: [tripod]

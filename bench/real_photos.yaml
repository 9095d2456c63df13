# A small real-photo check set: photos from sample images inside installed packages, one box per
# object (x, y, w, h in the photo's pixels) and the grasp types a person would use on it:
# `preferred` (the one a person picks first) and `accepted` (every type that holds it; includes
# preferred). Labels follow the object sets' own (gtd/object_sets: a cup's body is large_wrap, its
# handle small_wrap or pinch). The photos are read where their package installed them, not copied:
#   skimage: scikit-image's bundled data (`pip install scikit-image`);
#   labelme-examples: Debian's package (`apt-get install labelme-examples`), under
#     /usr/share/doc/labelme-examples/examples.
# Licences (as the packages state them):
#   coffee.png: "No copyright restrictions. CC0 by the photographer (Rachel Michetti)"
#     (skimage.data.coffee); shippable, read in place all the same.
#   apc2016_obj3.jpg: labelme's tutorial image, in a package under GPL-3+ (debian/copyright
#     gives no separate licence for the photo): read in place.
#   fruits.png: OpenCV's sample fruits.jpg (Debian opencv-doc 4.6.0, examples/data; the package
#     states no separate licence for the photo), as converted to PNG in the project's shared
#     reference folder (shared/reference/vocus2/images, sources.json): read in place.
#   2011_000003.jpg: a PASCAL VOC 2011 photo (Flickr, the VOC terms of use) in labelme's
#     examples: read in place, never copied.
# `shared: PATH` is relative to the project's shared/ folder (in the repository or beside it).
# Boxes: the APC and VOC ones are the bounding boxes of the packages' own labelme polygons; the
# coffee and fruits ones were drawn by eye on a 50-pixel grid.
version: 1
photos:
  - name: coffee
    package: skimage
    file: data/coffee.png
    objects:
      - name: espresso_cup
        box: [170, 15, 245, 290]
        preferred: large_wrap
        accepted: [large_wrap, small_wrap, pinch]
      - name: spoon
        box: [320, 65, 105, 260]
        preferred: pinch
        accepted: [pinch, tripod, small_wrap]
  - name: apc2016_obj3
    debian: labelme-examples
    file: /usr/share/doc/labelme-examples/examples/tutorial/apc2016_obj3.jpg
    objects:
      - name: tennis_ball
        box: [343, 234, 384, 131]
        preferred: power
        accepted: [power, precision, tripod]
      - name: index_cards
        box: [410, 394, 322, 133]
        preferred: pinch
        accepted: [pinch, precision]
      - name: sticky_notes
        box: [390, 512, 386, 208]
        preferred: precision
        accepted: [precision, pinch, power]
  - name: voc_2011_000003
    debian: labelme-examples
    file: /usr/share/doc/labelme-examples/examples/instance_segmentation/data_annotated/2011_000003.jpg
    objects:
      - name: bottle
        box: [369, 159, 18, 53]
        preferred: large_wrap
        accepted: [large_wrap, small_wrap, power]
  - name: fruits
    shared: reference/vocus2/images/fruits.png
    objects:
      - name: orange_wedge
        box: [95, 40, 335, 430]
        preferred: power
        accepted: [power, precision]
      - name: lime
        box: [415, 120, 225, 180]
        preferred: power
        accepted: [power, precision]
      - name: lemon_half
        box: [400, 245, 240, 235]
        preferred: power
        accepted: [power, precision]
      - name: kiwi_half
        box: [0, 270, 150, 210]
        preferred: power
        accepted: [power, precision]

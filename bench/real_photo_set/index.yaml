# A small real-photo GTD set: photos that installed packages ship, read where the packages put
# them (never copied into the repository), and grasp-type polygons drawn by hand on each photo
# (labels/ID.json, labelme JSON with grasp-type labels; `description` names the part, `group_id`
# ties together the shapes of one part that carries several grasp types). Grasp types follow the
# object sets' rules (gtd/object_sets/household.yaml): a cup body large_wrap, a handle small_wrap
# and pinch, a ball or a fruit power, flat thin things (a saucer, a coin, a propeller) pinch, small
# things (a lid, a candy, a cube) tripod and precision, a box large_wrap and precision.
#
#   python bench/real_photo_set.py --out data/real_photos
#
# builds the gtd-v1 dataset (images from the packages, masks from the polygons, saved through
# gtd-annotate's HTTP API, a split by photo) and validates it.
#
# Each photo names where it lies: `python: PKG` + `file` relative to the package's folder, or
# `file` as an absolute path inside a Debian package; `install` is the command that provides it.
# Licences as the packages state them:
#   scikit-image's data (skimage.data docstrings): coffee.png "No copyright restrictions. CC0 by
#     the photographer (Rachel Michetti)"; coins.png from the Brooklyn Museum Collection, "No
#     known copyright restrictions".
#   Debian opencv-doc 4.6.0 (/usr/share/doc/opencv-doc/copyright): the samples' data falls under
#     "Files: *", Apache-2.0 AND BSD-3-Clause; no separate statement for the photos.
#   Debian labelme-examples (/usr/share/doc/labelme-examples/copyright): "Files: *", GPL-3+; the
#     tutorial photo's polygons are labelme's own, read in place from its JSON and mapped to grasp
#     types by `label_map` (nothing of that file is copied here).
#   PASCAL VOC 2011 photo 2011_000003 (in Debian labelme-examples' instance_segmentation
#     example): Flickr, under the VOC terms of use; read in place with labelme's own polygons
#     (only its bottle is mapped), never copied.
#
# The real-photo check (`python bench/real_photos.py`) takes one object per part (the shapes of
# one group_id), its box the bounding box of the part's polygons, `accepted` its grasp types and
# `preferred` the type a person uses first for it. The rule for `preferred`: the grasp a person
# uses first to pick the object up from where it lies in the photo, judged by eye on the photo
# (a pencil, a coin, a saucer, a handle or a flat shell pinched; a small cube, lid or candy by
# three fingertips, tripod; a block, a bar, a note pad, a wheel or a lighter by the thumb against
# the fingertips, precision; a box, a bottle or a cup's body wrapped, large_wrap; a ball, a fruit
# or a rounded toy in the palm, power). A part with one grasp type prefers that type; every part with more
# names its choice in its photo's `preferred: {part description: grasp type}`.
version: 1
name: real_photos
photos:
  - id: coffee
    python: skimage
    file: data/coffee.png
    install: pip install scikit-image
    licence: CC0 (Rachel Michetti, via scikit-image)
    split: test
    preferred: {cup handle: pinch, saucer: pinch}
  - id: coins
    python: skimage
    file: data/coins.png
    install: pip install scikit-image
    licence: no known copyright restrictions (Brooklyn Museum, via scikit-image)
    split: train
  - id: apple
    file: /usr/share/doc/opencv-doc/examples/data/apple.jpg
    install: apt-get install -y opencv-doc
    licence: Apache-2.0 AND BSD-3-Clause (OpenCV samples, Debian opencv-doc)
    split: train
    preferred: {pencil: pinch}
  - id: orange
    file: /usr/share/doc/opencv-doc/examples/data/orange.jpg
    install: apt-get install -y opencv-doc
    licence: Apache-2.0 AND BSD-3-Clause (OpenCV samples, Debian opencv-doc)
    split: val
  - id: fruits
    file: /usr/share/doc/opencv-doc/examples/data/fruits.jpg
    install: apt-get install -y opencv-doc
    licence: Apache-2.0 AND BSD-3-Clause (OpenCV samples, Debian opencv-doc)
    split: test
  - id: box_in_scene
    file: /usr/share/doc/opencv-doc/examples/data/box_in_scene.png
    install: apt-get install -y opencv-doc
    licence: Apache-2.0 AND BSD-3-Clause (OpenCV samples, Debian opencv-doc)
    split: train
    preferred: {cookie box: large_wrap, rice box: large_wrap}
  - id: stuff
    file: /usr/share/doc/opencv-doc/examples/data/stuff.jpg
    install: apt-get install -y opencv-doc
    licence: Apache-2.0 AND BSD-3-Clause (OpenCV samples, Debian opencv-doc)
    split: test
    preferred: {lid: tripod, pencil: pinch, lighter: precision}
  - id: rubberwhale1
    file: /usr/share/doc/opencv-doc/examples/data/rubberwhale1.png
    install: apt-get install -y opencv-doc
    licence: Apache-2.0 AND BSD-3-Clause (OpenCV samples, Debian opencv-doc)
    split: train
    preferred: {rubber whale: power, cuttlebone: pinch, wooden wheel: precision, yellow box: large_wrap}
  - id: smarties
    file: /usr/share/doc/opencv-doc/examples/data/smarties.png
    install: apt-get install -y opencv-doc
    licence: Apache-2.0 AND BSD-3-Clause (OpenCV samples, Debian opencv-doc)
    split: train
    preferred:  # every candy by three fingertips
      red candy left: tripod
      red candy: tripod
      brown candy: tripod
      orange candy: tripod
      red candy right: tripod
      blue candy: tripod
      blue candy top: tripod
      green candy top: tripod
      green candy right: tripod
      red candy bottom: tripod
      blue candy bottom: tripod
      orange candy bottom: tripod
      green candy corner: tripod
      brown candy bottom: tripod
  - id: blox
    file: /usr/share/doc/opencv-doc/examples/data/blox.jpg
    install: apt-get install -y opencv-doc
    licence: Apache-2.0 AND BSD-3-Clause (OpenCV samples, Debian opencv-doc)
    split: val
    preferred:
      cube on base: tripod
      cube left: tripod
      wedge: tripod
      bar on plate: precision
      standing block: precision
      block right: precision
      slab: pinch
  - id: pca_test1
    file: /usr/share/doc/opencv-doc/examples/data/pca_test1.jpg
    install: apt-get install -y opencv-doc
    licence: Apache-2.0 AND BSD-3-Clause (OpenCV samples, Debian opencv-doc)
    split: train
  - id: apc2016_obj3
    file: /usr/share/doc/labelme-examples/examples/tutorial/apc2016_obj3.jpg
    install: apt-get install -y labelme-examples
    licence: GPL-3+ (labelme's tutorial photo, Debian labelme-examples)
    split: train
    labelme: /usr/share/doc/labelme-examples/examples/tutorial/apc2016_obj3.json
    label_map:
      kong_air_dog_squeakair_tennis_ball: [power, precision]
      mead_index_cards: [pinch]
      highland_6539_self_stick_notes: [pinch, precision]
      shelf: []
    preferred:
      kong_air_dog_squeakair_tennis_ball: power
      highland_6539_self_stick_notes: precision
  - id: voc_2011_000003
    file: /usr/share/doc/labelme-examples/examples/instance_segmentation/data_annotated/2011_000003.jpg
    install: apt-get install -y labelme-examples
    licence: PASCAL VOC 2011 (Flickr; the VOC terms of use), in Debian labelme-examples
    split: test
    labelme: /usr/share/doc/labelme-examples/examples/instance_segmentation/data_annotated/2011_000003.json
    label_map:  # the bottle in the man's hand; the people are not objects to grasp
      bottle: [large_wrap]
      person: []
      __ignore__: []
# Parts with a touching neighbour of a similar colour, for the assist measured on real photos
# (`python bench/assist_priors.py --real`): each part, by its `description`, and the neighbour a
# brush scribble marks as background.
assist:
  - {photo: coffee, part: cup body, neighbour: saucer}
  - {photo: coffee, part: saucer, neighbour: cup body}
  - {photo: fruits, part: lime, neighbour: lemon half}
  - {photo: fruits, part: lemon half, neighbour: lime}
  - {photo: box_in_scene, part: cookie box, neighbour: rice box}
  - {photo: box_in_scene, part: rice box, neighbour: cookie box}
  - {photo: blox, part: cube left, neighbour: slab}
  - {photo: blox, part: slab, neighbour: cube left}
  - {photo: smarties, part: red candy, neighbour: brown candy}
  - {photo: smarties, part: brown candy, neighbour: red candy}

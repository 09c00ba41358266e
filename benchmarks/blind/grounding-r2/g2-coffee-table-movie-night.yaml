name: "g2-coffee-table-movie-night"
batch: "grounding-r2"
description: "Movie night on the coffee table: a big bowl of buttered popcorn, a bowl of salted cashews, a bag of Skittles, a box of Junior Mints, two remotes (a black one for the TV and a silver one for the soundbar), a can of Dr Pepper, a bottle of Corona, a glass of red wine, and a folded throw blanket."
requests:
  - text: "got any candy? like, anything"
    kind: "category"
    targets: ["skittles-1", "mints-1"]
  - text: "a remote, not the black one"
    kind: "negation"
    targets: ["remote-sb"]
  - text: "something salty"
    kind: "property"
    targets: ["popcorn-1", "cashews-1"]
    why: "buttered popcorn is normally salted"
  - text: "I'm getting chilly"
    kind: "need"
    targets: ["blanket-1"]
  - text: "a beer or a glass of wine"
    kind: "alternative"
    targets: ["corona-1", "wine-1"]
objects:
  - id: "popcorn-1"
    category: "bowl"
    position: [-0.1, 0.4, 0.06]
    contents: "popcorn"
    flavor: "buttered"
    size: 2
  - id: "cashews-1"
    category: "bowl"
    position: [0.12, 0.55, 0.04]
    contents: "cashews"
    flavor: "salted"
    size: 1
  - id: "skittles-1"
    category: "bag"
    position: [-0.35, 0.28, 0.02]
    brand: "skittles"
  - id: "mints-1"
    category: "box"
    position: [-0.45, 0.45, 0.02]
    brand: "junior mints"
  - id: "remote-tv"
    category: "remote"
    position: [0.1, 0.2, 0.01]
    color: "black"
    kind: "tv"
  - id: "remote-sb"
    category: "remote"
    position: [0.22, 0.2, 0.01]
    color: "silver"
    kind: "soundbar"
  - id: "drpepper-1"
    category: "can"
    position: [0.3, 0.4, 0.06]
    brand: "dr pepper"
  - id: "corona-1"
    category: "bottle"
    position: [0.42, 0.4, 0.11]
    brand: "corona"
    contents: "beer"
  - id: "wine-1"
    category: "glass"
    position: [0.4, 0.6, 0.08]
    contents: "red wine"
  - id: "blanket-1"
    category: "blanket"
    position: [-0.3, 0.65, 0.05]
    kind: "throw"
    state: "folded"

name: g11b-movie-night
batch: "grounding-r11b"
description: >
  A coffee table set up for movie night: a bowl of buttered popcorn, a black TV
  remote, a small silver Roku remote, a can of Dr Pepper, a can of Pepsi Zero
  Sugar, a bottle of Perrier, a box of Junior Mints, a bag of nacho cheese
  Doritos, a grey fleece blanket, a stack of paper napkins, and a coaster.
requests:
  - text: "Grab me a soda."
    kind: category
    targets: [can-1, can-2]
    why: "Perrier is sparkling water, not what people mean by a soda."
  - text: "Is there a soda that isn't the Pepsi?"
    kind: negation
    targets: [can-1]
  - text: "Something fizzy without any sugar in it."
    kind: combined
    targets: [can-2, bottle-1]
    why: "Pepsi Zero Sugar and Perrier are both fizzy and sugar-free; Dr Pepper has sugar."
  - text: "I've got a splitting headache from this movie."
    kind: need
    targets: []
    why: "Nothing on the table treats a headache."
  - text: "The bowl we've been sharing, pass it back to me."
    kind: reference
    targets: [bowl-1]
  - text: "Something to change the channel."
    kind: use
    targets: [remote-1, remote-2]
  - text: "Anything chocolatey on the table?"
    kind: property
    targets: [box-1]
    why: "Junior Mints are chocolate-covered."
  - text: "Doritos or popcorn, your call."
    kind: alternative
    targets: [bag-1, bowl-1]
objects:
  - id: bowl-1
    category: bowl
    contents: popcorn
    kind: buttered
    position: [0.00, 0.35, 0.06]
  - id: remote-1
    category: remote
    color: black
    position: [-0.35, 0.15, 0.01]
  - id: remote-2
    category: remote
    brand: "roku"
    color: silver
    size: 1
    position: [-0.28, 0.12, 0.01]
  - id: can-1
    category: can
    brand: "dr pepper"
    contents: soda
    position: [0.25, 0.20, 0.06]
  - id: can-2
    category: can
    brand: "pepsi"
    contents: cola
    kind: zero sugar
    position: [0.32, 0.22, 0.06]
  - id: bottle-1
    category: bottle
    brand: "perrier"
    contents: sparkling water
    position: [0.40, 0.30, 0.10]
  - id: box-1
    category: box
    brand: "junior mints"
    contents: candy
    position: [-0.15, 0.40, 0.03]
  - id: bag-1
    category: bag
    brand: "doritos"
    contents: tortilla chips
    flavor: nacho cheese
    position: [0.15, 0.45, 0.08]
  - id: blanket-1
    category: blanket
    color: grey
    material: fleece
    position: [-0.45, 0.45, 0.05]
  - id: napkin-1
    category: napkin
    material: paper
    position: [-0.10, 0.15, 0.01]
  - id: coaster-1
    category: coaster
    position: [0.20, 0.10, 0.01]

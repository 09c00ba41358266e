name: g7a-movie-night
batch: "grounding-r7a"
description: >
  A living-room coffee table set up for movie night. There is a big bowl of
  buttered popcorn, a can of Sprite, a can of Dr Pepper, a bottle of Corona,
  the TV remote, the soundbar remote, an open Domino's pizza box with pizza in
  it, a bag of M&M's, a glass of ice water, a throw blanket and a phone.
requests:
  - kind: category
    text: can I get a soda?
    targets: [can-1, can-2]
  - kind: brand
    text: pass the Dr Pepper, thanks
    targets: [can-2]
  - kind: need
    text: I skipped dinner, I'm starving
    targets: [bowl-1, box-1, bag-1]
  - kind: negation
    text: a soda without caffeine
    targets: [can-1]
    why: Sprite is caffeine-free; Dr Pepper has caffeine.
  - kind: alternative
    text: a Corona or a Heineken
    targets: [bottle-1]
  - kind: reference
    text: that pizza box, slide it over here
    targets: [box-1]
  - kind: use
    text: something to turn the volume up
    targets: [remote-1, remote-2]
    why: Either remote can change the volume.
  - kind: combined
    text: something chocolatey that's not in a bag
    targets: []
    why: The M&M's are the only chocolate, and they are in a bag.
objects:
  - id: bowl-1
    category: bowl
    contents: popcorn
    position: [0.00, 0.40, 0.06]
  - id: can-1
    category: can
    brand: sprite
    contents: soda
    position: [-0.35, 0.30, 0.06]
  - id: can-2
    category: can
    brand: dr pepper
    contents: soda
    position: [-0.25, 0.32, 0.06]
  - id: bottle-1
    category: bottle
    brand: corona
    contents: beer
    position: [-0.45, 0.50, 0.10]
  - id: remote-1
    category: remote
    kind: tv
    position: [0.20, 0.15, 0.01]
  - id: remote-2
    category: remote
    kind: soundbar
    position: [0.28, 0.15, 0.01]
  - id: box-1
    category: pizza box
    brand: domino's
    contents: pizza
    state: open
    position: [0.35, 0.50, 0.03]
  - id: bag-1
    category: bag
    brand: m&m's
    contents: chocolate candy
    position: [-0.10, 0.20, 0.03]
  - id: glass-1
    category: glass
    contents: ice water
    position: [0.10, 0.25, 0.07]
  - id: blanket-1
    category: blanket
    position: [-0.55, 0.15, 0.05]
  - id: phone-1
    category: phone
    position: [0.50, 0.20, 0.01]

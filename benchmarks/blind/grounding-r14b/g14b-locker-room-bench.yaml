name: g14b-locker-room-bench
batch: "grounding-r14b"
description: >
  A locker room bench with a shaker bottle of chocolate protein shake, a blue
  Gatorade, a can of Monster energy drink, an empty water bottle, a towel, an
  AirPods case, a deodorant stick, a banana, a Clif bar, a padlock, and a jump
  rope.
requests:
  - text: "I'm absolutely drenched in sweat."
    kind: need
    targets: [towel-1]
  - text: "Toss me my AirPods."
    kind: brand
    targets: [case-1]
  - text: "I want something with electrolytes."
    kind: property
    targets: [bottle-1]
    why: "Gatorade is a sports drink with electrolytes."
  - text: "An energy drink, please."
    kind: category
    targets: [can-1]
  - text: "Something to drink that's got no caffeine."
    kind: combined
    targets: [shaker-1, bottle-1]
    why: "The protein shake and Gatorade are caffeine-free; Monster has caffeine and the water bottle is empty."
  - text: "Any snack but the banana."
    kind: negation
    targets: [bar-1]
  - text: "Can I have the thing for locking up my locker?"
    kind: use
    targets: [padlock-1]
  - text: "Fill that up at the fountain for me, would you?"
    kind: reference
    targets: [bottle-2]
    why: "The only thing that needs filling is the empty water bottle."
objects:
  - id: shaker-1
    category: shaker bottle
    contents: protein shake
    flavor: chocolate
    position: [-0.50, 0.20, 0.10]
  - id: bottle-1
    category: bottle
    brand: gatorade
    contents: sports drink
    color: blue
    position: [-0.40, 0.22, 0.11]
  - id: can-1
    category: can
    brand: monster
    contents: energy drink
    position: [-0.30, 0.20, 0.08]
  - id: bottle-2
    category: water bottle
    state: empty
    position: [-0.18, 0.22, 0.12]
  - id: towel-1
    category: towel
    position: [0.00, 0.25, 0.03]
  - id: case-1
    category: earbuds case
    brand: airpods
    position: [0.12, 0.18, 0.02]
  - id: deodorant-1
    category: deodorant
    position: [0.20, 0.20, 0.06]
  - id: banana-1
    category: banana
    position: [0.28, 0.22, 0.02]
  - id: bar-1
    category: energy bar
    brand: clif
    position: [0.36, 0.20, 0.01]
  - id: padlock-1
    category: padlock
    position: [0.45, 0.18, 0.02]
  - id: jump-rope-1
    category: jump rope
    position: [0.52, 0.25, 0.02]

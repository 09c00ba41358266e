name: g11a-locker-room-bench
batch: "grounding-r11a"
description: >
  A locker-room bench after a workout: a gym bag, a Hydro Flask full of ice
  water, a bottle of blue Gatorade, a shaker bottle of chocolate protein
  shake, a towel, a pair of wireless headphones, a padlock, a stick of Old
  Spice deodorant, a banana, a Clif bar, and a pair of flip-flops.
requests:
  - text: "I'm absolutely drenched in sweat."
    kind: need
    targets: [towel-1]
  - text: "I need something ice cold to drink."
    kind: property
    targets: [bottle-1]
  - text: "Pass me the Gatorade."
    kind: brand
    targets: [bottle-2]
  - text: "Some protein, but not another drink."
    kind: combined
    targets: [bar-1]
    why: The Clif bar is the protein food; the shake is a drink.
  - text: "Have you got any fruit?"
    kind: category
    targets: [banana-1]
  - text: "I forgot, I need to lock up my locker."
    kind: use
    targets: [padlock-1]
  - text: "A drink, anything except plain water."
    kind: negation
    targets: [bottle-2, shaker-1]
  - text: "Either the banana or the Clif bar is fine."
    kind: alternative
    targets: [banana-1, bar-1]
objects:
  - id: bag-1
    category: gym bag
    position: [-0.60, 0.30, 0.15]
  - id: bottle-1
    category: water bottle
    brand: "hydro flask"
    contents: "ice water"
    state: "cold"
    position: [-0.35, 0.25, 0.12]
  - id: bottle-2
    category: bottle
    brand: "gatorade"
    contents: "sports drink"
    color: "blue"
    position: [-0.25, 0.25, 0.11]
  - id: shaker-1
    category: shaker bottle
    contents: "protein shake"
    flavor: "chocolate"
    position: [-0.15, 0.25, 0.10]
  - id: towel-1
    category: towel
    position: [0.00, 0.25, 0.03]
  - id: headphones-1
    category: headphones
    kind: "wireless"
    position: [0.12, 0.25, 0.04]
  - id: padlock-1
    category: padlock
    position: [0.22, 0.22, 0.02]
  - id: deodorant-1
    category: deodorant
    brand: "old spice"
    position: [0.30, 0.25, 0.06]
  - id: banana-1
    category: banana
    position: [0.40, 0.25, 0.02]
  - id: bar-1
    category: energy bar
    brand: "clif"
    position: [0.48, 0.22, 0.01]
  - id: flip-flops-1
    category: flip-flops
    position: [0.60, 0.30, 0.02]

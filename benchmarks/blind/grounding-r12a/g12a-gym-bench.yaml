name: g12a-gym-bench
batch: "grounding-r12a"
description: >
  A bench in a gym changing room: a Hydro Flask of water, a shaker bottle of
  chocolate protein shake, a can of Red Bull, a bottle of blue Gatorade, a
  white towel, a banana, a Quest protein bar, a pair of AirPods, a padlock, an
  Old Spice deodorant stick, a red resistance band, a pair of lifting gloves
  and a bag of chalk.
requests:
  - text: "grab me something to drink"
    kind: category
    targets: [flask-1, shaker-1, redbull-1, gatorade-1]
  - text: "I could use a caffeine hit before this set"
    kind: property
    targets: [redbull-1]
  - text: "I'm absolutely dripping"
    kind: need
    targets: [towel-1]
  - text: "a drink that's not the Red Bull or the Gatorade"
    kind: negation
    targets: [flask-1, shaker-1]
  - text: "something to lock the locker with"
    kind: use
    targets: [padlock-1]
  - text: "that shake, is it still cold? hand it over anyway"
    kind: reference
    targets: [shaker-1]
  - text: "a protein snack that I don't have to drink"
    kind: combined
    targets: [bar-1]
objects:
  - id: flask-1
    category: water bottle
    brand: hydro flask
    contents: water
    position: [-0.60, 0.20, 0.12]
  - id: shaker-1
    category: shaker bottle
    contents: protein shake
    flavor: chocolate
    position: [-0.45, 0.20, 0.10]
  - id: redbull-1
    category: can
    brand: red bull
    contents: energy drink
    position: [-0.32, 0.18, 0.07]
  - id: gatorade-1
    category: bottle
    brand: gatorade
    contents: sports drink
    color: blue
    position: [-0.20, 0.20, 0.11]
  - id: towel-1
    category: towel
    color: white
    position: [0.00, 0.25, 0.03]
  - id: banana-1
    category: banana
    position: [0.12, 0.15, 0.02]
  - id: bar-1
    category: protein bar
    brand: quest
    position: [0.20, 0.12, 0.01]
  - id: airpods-1
    category: earbuds
    brand: airpods
    position: [0.28, 0.10, 0.015]
  - id: padlock-1
    category: padlock
    position: [0.35, 0.15, 0.02]
  - id: deodorant-1
    category: deodorant
    brand: old spice
    kind: stick
    position: [0.45, 0.20, 0.06]
  - id: band-1
    category: resistance band
    color: red
    position: [0.55, 0.25, 0.01]
  - id: gloves-1
    category: lifting gloves
    position: [0.60, 0.12, 0.02]
  - id: chalk-1
    category: bag
    contents: chalk
    position: [0.50, 0.05, 0.04]

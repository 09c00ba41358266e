name: r12a-containers-hallway
batch: "reading-r12a"
style: "containers"
description: >
  Hall table by the front door. A ceramic bowl with two sets of keys in it,
  one set on a red keyring. A wicker basket with a pair of gloves and a folded
  scarf inside. A vase of tulips at the back, a small tin of mints, and a
  shopping bag with two cartons of milk in it that nobody has put in the
  fridge. The umbrella is lying across the front.
requests:
  - text: my keys
    targets: [keys-1, keys-2]
  - text: the keys on the red keyring
    targets: [keys-1]
  - text: grab the scarf for me
    targets: [scarf-1]
  - text: a carton of milk
    targets: [carton-1, carton-2]
  - text: the mints
    targets: [tin-1]
  - text: the umbrella
    targets: [umbrella-1]
objects:
  - id: bowl-1
    category: bowl
    position: [-0.3, 0.35, 0.03]
    material: ceramic
  - id: keys-1
    category: keys
    position: [-0.32, 0.35, 0.02]
    in: bowl-1
    keyring: red
  - id: keys-2
    category: keys
    position: [-0.28, 0.36, 0.02]
    in: bowl-1
  - id: basket-1
    category: basket
    position: [0.0, 0.35, 0.07]
    material: wicker
  - id: gloves-1
    category: gloves
    position: [-0.02, 0.35, 0.04]
    in: basket-1
  - id: scarf-1
    category: scarf
    position: [0.02, 0.35, 0.06]
    in: basket-1
    state: folded
  - id: vase-1
    category: vase
    position: [0.0, 0.7, 0.15]
    contents: tulips
  - id: tin-1
    category: tin
    position: [0.22, 0.4, 0.015]
    contents: mints
  - id: bag-1
    category: shopping bag
    position: [0.45, 0.45, 0.15]
  - id: carton-1
    category: carton
    position: [0.43, 0.45, 0.1]
    in: bag-1
    contents: milk
  - id: carton-2
    category: carton
    position: [0.47, 0.45, 0.1]
    in: bag-1
    contents: milk
  - id: umbrella-1
    category: umbrella
    position: [0.0, 0.1, 0.03]

name: g7b-entryway-table
batch: "grounding-r7b"
description: >
  A narrow table by the front door. There is a set of car keys, a brown leather
  wallet, an envelope, a letter opener, a folded black umbrella, a small dish of
  loose change, a pair of Ray-Ban sunglasses, a bottle of Purell hand sanitizer,
  a leather dog leash, a canvas tote bag and an Amazon package that arrived
  today.
requests:
  - text: "Looks like it's about to pour out there."
    kind: need
    targets: [umbrella-1]
  - text: "Where are my Ray-Bans?"
    kind: brand
    targets: [sunglasses-1]
  - text: "Something to slit the tape on this package."
    kind: use
    targets: [opener-1, keys-1]
    why: "The letter opener works, and people often slit tape with a key."
  - text: "My wallet or my keys, whichever's on top."
    kind: alternative
    targets: [wallet-1, keys-1]
  - text: "A bag that isn't the tote."
    kind: negation
    targets: []
    why: "The tote is the only bag; the package is a box."
  - text: "That box that came today, bring it here."
    kind: reference
    targets: [package-1]
  - text: "Anything made of leather?"
    kind: property
    targets: [wallet-1, leash-1]
  - text: "Grab me some money."
    kind: category
    targets: [dish-1, wallet-1]
    why: "The dish holds loose change, and a wallet is where money is kept."
objects:
  - id: keys-1
    category: keys
    type: car
    position: [-0.45, 0.15, 0.01]
  - id: wallet-1
    category: wallet
    material: leather
    color: brown
    position: [-0.35, 0.18, 0.01]
  - id: envelope-1
    category: envelope
    position: [-0.22, 0.15, 0.002]
  - id: opener-1
    category: letter opener
    position: [-0.15, 0.12, 0.005]
  - id: umbrella-1
    category: umbrella
    color: black
    state: folded
    position: [-0.05, 0.25, 0.03]
  - id: dish-1
    category: dish
    contents: loose change
    position: [0.05, 0.15, 0.02]
  - id: sunglasses-1
    category: sunglasses
    brand: ray-ban
    position: [0.15, 0.12, 0.02]
  - id: bottle-1
    category: bottle
    brand: purell
    contents: hand sanitizer
    position: [0.22, 0.25, 0.08]
  - id: leash-1
    category: leash
    material: leather
    position: [0.32, 0.15, 0.01]
  - id: bag-1
    category: tote bag
    material: canvas
    position: [0.45, 0.25, 0.03]
  - id: package-1
    category: package
    brand: amazon
    position: [0.30, 0.30, 0.08]

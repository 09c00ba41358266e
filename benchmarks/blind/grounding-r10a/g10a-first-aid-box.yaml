name: g10a-first-aid-box
batch: "grounding-r10a"
description: >
  An open first-aid box sits on the table. Inside it are a roll of gauze, a
  box of Band-Aid bandages, a tube of Neosporin, a pair of tweezers, a small
  pair of scissors, a bottle of hydrogen peroxide, an instant cold pack, a
  digital thermometer, a blister pack of Advil, and a packet of alcohol wipes.
requests:
  - text: Ow, I've got a splinter in my thumb.
    kind: need
    targets: [tweezers-1]
  - text: Do we have Band-Aids? Grab them.
    kind: brand
    targets: [box-2]
  - text: Something to clean this cut with.
    kind: use
    targets: [bottle-1, wipes-1]
  - text: Anything in there that gets cold?
    kind: property
    targets: [pack-1]
    why: the instant cold pack turns cold when activated
  - text: Hand me a painkiller.
    kind: category
    targets: [packet-1]
  - text: Any ointment besides the Neosporin?
    kind: negation
    targets: []
    why: the Neosporin is the only ointment in the box
  - text: Something small and sharp to cut this tape.
    kind: combined
    targets: [scissors-1]
  - text: Gauze or a Band-Aid, whatever's handy.
    kind: alternative
    targets: [gauze-1, box-2]
objects:
  - id: box-1
    category: first-aid box
    state: open
    position: [0.00, 0.35, 0.06]
  - id: gauze-1
    category: gauze
    shape: roll
    in: box-1
    position: [-0.12, 0.30, 0.04]
  - id: box-2
    category: box
    brand: band-aid
    contents: bandages
    in: box-1
    position: [-0.06, 0.30, 0.04]
  - id: tube-1
    category: tube
    brand: neosporin
    contents: antibiotic ointment
    in: box-1
    position: [0.00, 0.30, 0.02]
  - id: tweezers-1
    category: tweezers
    in: box-1
    position: [0.05, 0.28, 0.02]
  - id: scissors-1
    category: scissors
    size: 1
    in: box-1
    position: [0.10, 0.28, 0.02]
  - id: bottle-1
    category: bottle
    contents: hydrogen peroxide
    in: box-1
    position: [0.14, 0.38, 0.07]
  - id: pack-1
    category: cold pack
    kind: instant
    in: box-1
    position: [-0.10, 0.40, 0.03]
  - id: thermometer-1
    category: thermometer
    kind: digital
    in: box-1
    position: [-0.02, 0.40, 0.02]
  - id: packet-1
    category: blister pack
    brand: advil
    contents: ibuprofen
    in: box-1
    position: [0.04, 0.40, 0.02]
  - id: wipes-1
    category: alcohol wipes
    in: box-1
    position: [0.09, 0.41, 0.02]

name: g4a-first-aid-box
batch: "grounding-r4a"
description: >
  An open first-aid box sits on the table. Inside it are a box of Band-Aids, a
  roll of gauze, a roll of medical tape, a tube of Neosporin, a bottle of
  hydrogen peroxide, a pack of alcohol wipes, a pair of small scissors, a pair
  of tweezers, an instant cold pack, a bottle of Advil and an elastic bandage.
requests:
  - text: I went over on my ankle and it's swelling up
    kind: need
    targets: [pack-2, bandage-1]
    why: a cold pack and a compression bandage are what you use on a sprain
  - text: something to clean this scrape before I cover it
    kind: use
    targets: [bottle-1, pack-1]
  - text: got any Band-Aids in there?
    kind: brand
    targets: [box-1]
  - text: is there anything antiseptic?
    kind: property
    targets: [bottle-1, pack-1, tube-1]
    why: peroxide, alcohol wipes and Neosporin all fight infection
  - text: a painkiller that's not ibuprofen, I can't take it
    kind: negation
    targets: []
    why: the only painkiller is Advil, which is ibuprofen
  - text: gauze or a plaster, anything to cover this cut
    kind: alternative
    targets: [gauze-1, box-1]
  - text: something sticky to hold the gauze down, just not a Band-Aid
    kind: combined
    targets: [tape-1]
objects:
  - id: kit-1
    category: first-aid box
    state: open
    position: [0.00, 0.30, 0.06]
  - id: box-1
    category: box
    brand: band-aid
    contents: adhesive bandages
    in: kit-1
    position: [-0.12, 0.26, 0.04]
  - id: gauze-1
    category: gauze
    in: kit-1
    position: [-0.07, 0.26, 0.04]
  - id: tape-1
    category: medical tape
    in: kit-1
    position: [-0.02, 0.26, 0.03]
  - id: tube-1
    category: tube
    brand: neosporin
    contents: antibiotic ointment
    in: kit-1
    position: [0.03, 0.26, 0.03]
  - id: bottle-1
    category: bottle
    contents: hydrogen peroxide
    in: kit-1
    position: [0.09, 0.27, 0.06]
  - id: pack-1
    category: pack
    contents: alcohol wipes
    in: kit-1
    position: [0.13, 0.27, 0.02]
  - id: scissors-1
    category: scissors
    in: kit-1
    position: [-0.12, 0.33, 0.02]
  - id: tweezers-1
    category: tweezers
    in: kit-1
    position: [-0.07, 0.34, 0.02]
  - id: pack-2
    category: cold pack
    kind: instant
    in: kit-1
    position: [0.00, 0.34, 0.03]
  - id: bottle-2
    category: pill bottle
    brand: advil
    contents: ibuprofen
    in: kit-1
    position: [0.07, 0.34, 0.05]
  - id: bandage-1
    category: elastic bandage
    in: kit-1
    position: [0.12, 0.34, 0.03]

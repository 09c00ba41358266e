name: g7b-first-aid-kit
batch: "grounding-r7b"
description: >
  An open red first-aid kit sits on the table. Inside it are a box of Band-Aid
  bandages, a roll of gauze, a roll of medical tape, a tube of Neosporin, a
  bottle of Tylenol, a small pair of scissors, tweezers, an instant cold pack
  and a packet of antiseptic wipes.
requests:
  - text: "I've got a splinter stuck in my thumb."
    kind: need
    targets: [tweezers-1]
  - text: "Pass me a Band-Aid, I nicked my finger."
    kind: brand
    targets: [box-1]
  - text: "Anything sticky in there?"
    kind: property
    targets: [box-1, tape-1]
    why: "The adhesive bandages and the medical tape are sticky."
  - text: "A painkiller, please."
    kind: category
    targets: [bottle-1]
  - text: "Something to clean this scrape before I cover it up."
    kind: use
    targets: [packet-1]
  - text: "The red box itself. Just bring the whole thing."
    kind: reference
    targets: [kit-1]
  - text: "Some cream that isn't Neosporin."
    kind: negation
    targets: []
    why: "The Neosporin is the only cream or ointment in the kit."
  - text: "Something sharp from the kit, other than the tweezers."
    kind: combined
    targets: [scissors-1]
objects:
  - id: kit-1
    category: first-aid kit
    color: red
    state: open
    position: [0.00, 0.30, 0.05]
  - id: box-1
    category: box
    brand: band-aid
    contents: adhesive bandages
    in: kit-1
    position: [-0.10, 0.32, 0.04]
  - id: gauze-1
    category: gauze
    in: kit-1
    position: [-0.05, 0.33, 0.03]
  - id: tape-1
    category: medical tape
    in: kit-1
    position: [0.00, 0.33, 0.03]
  - id: tube-1
    category: tube
    brand: neosporin
    contents: antibiotic ointment
    in: kit-1
    position: [0.05, 0.33, 0.02]
  - id: bottle-1
    category: bottle
    brand: tylenol
    contents: acetaminophen
    in: kit-1
    position: [0.10, 0.33, 0.05]
  - id: scissors-1
    category: scissors
    in: kit-1
    position: [-0.08, 0.26, 0.02]
  - id: tweezers-1
    category: tweezers
    in: kit-1
    position: [-0.02, 0.26, 0.02]
  - id: pack-1
    category: cold pack
    type: instant
    in: kit-1
    position: [0.05, 0.26, 0.02]
  - id: packet-1
    category: packet
    contents: antiseptic wipes
    in: kit-1
    position: [0.11, 0.26, 0.02]

name: g13b-first-aid-box
batch: "grounding-r13b"
description: >
  An open first-aid box sits on the table. Inside it are a box of Band-Aid
  bandages, a roll of gauze, a roll of medical tape, a tube of Neosporin, a
  bottle of Tylenol, a pair of tweezers, a pair of trauma shears, an instant
  cold pack, a packet of alcohol wipes, a digital thermometer, and a bottle of
  hydrogen peroxide.
requests:
  - text: "I've got a splinter in my thumb."
    kind: need
    targets: [tweezers-1]
  - text: "Hand me the Neosporin."
    kind: brand
    targets: [ointment-1]
  - text: "Something to clean the scrape before I cover it."
    kind: use
    targets: [wipes-1, bottle-2]
    why: "Alcohol wipes and hydrogen peroxide both clean a wound."
  - text: "Anything cold in there?"
    kind: property
    targets: [pack-1]
    why: "The instant cold pack gets cold once squeezed; nothing else is cold."
  - text: "Is there a painkiller in there?"
    kind: category
    targets: [bottle-1]
  - text: "Something to cover the cut, but not a Band-Aid, it's too big for that."
    kind: negation
    targets: [gauze-1]
  - text: "Ibuprofen or aspirin?"
    kind: alternative
    targets: []
    why: "The only painkiller is Tylenol, which is acetaminophen."
  - text: "Something sharp enough to cut his sleeve open, other than the tweezers."
    kind: combined
    targets: [shears-1]
objects:
  - id: kit-1
    category: first-aid box
    state: open
    position: [0.00, 0.30, 0.06]
  - id: box-1
    category: box
    brand: band-aid
    contents: bandages
    position: [-0.15, 0.25, 0.04]
    in: kit-1
  - id: gauze-1
    category: gauze
    position: [-0.10, 0.35, 0.04]
    in: kit-1
  - id: tape-1
    category: tape
    kind: medical tape
    position: [-0.05, 0.25, 0.03]
    in: kit-1
  - id: ointment-1
    category: ointment
    brand: neosporin
    position: [0.00, 0.35, 0.02]
    in: kit-1
  - id: bottle-1
    category: pill bottle
    brand: tylenol
    contents: acetaminophen
    position: [0.05, 0.25, 0.05]
    in: kit-1
  - id: tweezers-1
    category: tweezers
    position: [0.10, 0.35, 0.01]
    in: kit-1
  - id: shears-1
    category: shears
    kind: trauma shears
    position: [0.12, 0.22, 0.02]
    in: kit-1
  - id: pack-1
    category: cold pack
    kind: instant
    position: [0.16, 0.32, 0.03]
    in: kit-1
  - id: wipes-1
    category: packet
    contents: alcohol wipes
    position: [-0.12, 0.20, 0.01]
    in: kit-1
  - id: thermometer-1
    category: thermometer
    kind: digital
    position: [0.18, 0.25, 0.01]
    in: kit-1
  - id: bottle-2
    category: bottle
    contents: hydrogen peroxide
    position: [-0.18, 0.35, 0.07]
    in: kit-1

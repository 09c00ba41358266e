name: g11a-first-aid-box
batch: "grounding-r11a"
description: >
  An open first-aid box on the kitchen table. Inside it are a box of
  Band-Aids, a roll of gauze, a roll of white medical tape, a pair of
  tweezers, a small pair of scissors, a bottle of hydrogen peroxide, a tube
  of Neosporin, a pack of alcohol wipes, an instant cold pack, a bottle of
  Tylenol, and an elastic bandage.
requests:
  - text: "I've got a splinter stuck in my thumb."
    kind: need
    targets: [tweezers-1]
  - text: "The cold pack or the elastic bandage, my ankle's swelling up."
    kind: alternative
    targets: [cold-pack-1, bandage-1]
  - text: "Got any ibuprofen in there?"
    kind: category
    targets: []
    why: The only painkiller is Tylenol, which is acetaminophen, not ibuprofen.
  - text: "Hand me the Neosporin."
    kind: brand
    targets: [tube-1]
  - text: "I need to clean this cut out first."
    kind: use
    targets: [bottle-1, wipes-1]
  - text: "Is there anything sticky in there?"
    kind: property
    targets: [box-1, tape-1]
    why: Band-Aids and medical tape are both adhesive.
  - text: "A bandage, but not the stretchy one."
    kind: negation
    targets: [box-1, gauze-1]
    why: Band-Aids and the gauze roll are both bandages; the elastic bandage is the stretchy one.
  - text: "Something for the pain that I don't have to rub on."
    kind: combined
    targets: [bottle-2, cold-pack-1]
    why: Tylenol is the painkiller; a cold pack also eases pain and isn't rubbed on; Neosporin is an ointment.
objects:
  - id: kit-1
    category: first-aid box
    state: "open"
    position: [0.00, 0.35, 0.05]
  - id: box-1
    category: box
    brand: "band-aid"
    contents: "adhesive bandages"
    in: kit-1
    position: [-0.12, 0.38, 0.04]
  - id: gauze-1
    category: gauze roll
    in: kit-1
    position: [-0.06, 0.40, 0.03]
  - id: tape-1
    category: medical tape
    color: "white"
    in: kit-1
    position: [0.00, 0.40, 0.03]
  - id: tweezers-1
    category: tweezers
    in: kit-1
    position: [0.06, 0.30, 0.02]
  - id: scissors-1
    category: scissors
    size: 1
    in: kit-1
    position: [0.10, 0.30, 0.02]
  - id: bottle-1
    category: bottle
    contents: "hydrogen peroxide"
    in: kit-1
    position: [0.12, 0.42, 0.06]
  - id: tube-1
    category: tube
    brand: "neosporin"
    contents: "antibiotic ointment"
    in: kit-1
    position: [-0.10, 0.30, 0.02]
  - id: wipes-1
    category: alcohol wipes
    in: kit-1
    position: [-0.03, 0.30, 0.02]
  - id: cold-pack-1
    category: cold pack
    kind: "instant"
    in: kit-1
    position: [0.05, 0.38, 0.03]
  - id: bottle-2
    category: pill bottle
    brand: "tylenol"
    contents: "acetaminophen"
    in: kit-1
    position: [0.15, 0.36, 0.05]
  - id: bandage-1
    category: bandage
    kind: "elastic"
    in: kit-1
    position: [-0.14, 0.42, 0.03]

name: g14b-first-aid-box
batch: "grounding-r14b"
description: >
  An open first-aid box sits on the table. Inside it are a box of Band-Aids, a
  roll of gauze, a roll of medical tape, a tube of Neosporin, a bottle of
  hydrogen peroxide, a pair of tweezers, a small pair of scissors, an instant
  cold pack, a bottle of Tylenol, a thermometer, and a pair of latex gloves.
requests:
  - text: "I've got a splinter in my thumb."
    kind: need
    targets: [tweezers-1]
  - text: "Anything in there for cleaning out a cut?"
    kind: use
    targets: [bottle-1]
  - text: "Grab the Neosporin."
    kind: brand
    targets: [ointment-1]
  - text: "Is there a painkiller in there?"
    kind: category
    targets: [bottle-2]
  - text: "Something cold for this bruise."
    kind: property
    targets: [cold-pack-1]
    why: "The instant cold pack goes cold when squeezed."
  - text: "Gloves that aren't latex, I'm allergic."
    kind: negation
    targets: []
    why: "The only gloves are latex."
  - text: "That roll. No, not the tape, the other one."
    kind: reference
    targets: [gauze-1]
  - text: "A Band-Aid or some gauze, whatever's easier."
    kind: alternative
    targets: [box-1, gauze-1]
objects:
  - id: first-aid-box-1
    category: first-aid box
    state: open
    position: [0.00, 0.35, 0.06]
  - id: box-1
    category: box
    brand: band-aid
    contents: bandages
    in: first-aid-box-1
    position: [-0.12, 0.30, 0.05]
  - id: gauze-1
    category: gauze
    in: first-aid-box-1
    position: [-0.06, 0.30, 0.05]
  - id: tape-1
    category: tape
    kind: medical tape
    in: first-aid-box-1
    position: [0.00, 0.30, 0.04]
  - id: ointment-1
    category: ointment
    brand: neosporin
    in: first-aid-box-1
    position: [0.06, 0.30, 0.03]
  - id: bottle-1
    category: bottle
    contents: hydrogen peroxide
    in: first-aid-box-1
    position: [0.12, 0.30, 0.08]
  - id: tweezers-1
    category: tweezers
    in: first-aid-box-1
    position: [-0.12, 0.38, 0.03]
  - id: scissors-1
    category: scissors
    size: small
    in: first-aid-box-1
    position: [-0.06, 0.38, 0.03]
  - id: cold-pack-1
    category: cold pack
    kind: instant
    in: first-aid-box-1
    position: [0.00, 0.38, 0.04]
  - id: bottle-2
    category: pill bottle
    brand: tylenol
    contents: acetaminophen
    in: first-aid-box-1
    position: [0.06, 0.38, 0.06]
  - id: thermometer-1
    category: thermometer
    in: first-aid-box-1
    position: [0.12, 0.38, 0.03]
  - id: gloves-1
    category: gloves
    material: latex
    in: first-aid-box-1
    position: [0.00, 0.42, 0.04]

name: g12a-first-aid-box
batch: "grounding-r12a"
description: >
  An open first-aid box on the table, with its things spread out beside it: a
  box of Band-Aid bandages, a roll of gauze, a roll of medical tape, a bottle
  of hydrogen peroxide, a pack of alcohol wipes, a tube of Neosporin ointment,
  a pair of tweezers, a pair of small scissors, a bottle of Tylenol, a bottle
  of Benadryl, an instant ice pack and a digital thermometer.
requests:
  - text: "I've got a splinter stuck in my thumb"
    kind: need
    targets: [tweezers-1]
  - text: "is there a Neosporin in there?"
    kind: brand
    targets: [ointment-1]
  - text: "a painkiller, please"
    kind: category
    targets: [tylenol-1]
    why: Tylenol is the only pain reliever; Benadryl is an antihistamine.
  - text: "which of these is going to sting?"
    kind: property
    targets: [peroxide-1, wipes-1]
  - text: "any medicine other than the Tylenol"
    kind: negation
    targets: [benadryl-1, ointment-1]
    why: Benadryl and the antibiotic ointment are the other medicines.
  - text: "pass me the box all this came out of so I can pack it up again"
    kind: reference
    targets: [box-1]
  - text: "a plaster or some gauze, whatever you've got"
    kind: alternative
    targets: [bandages-1, gauze-1]
  - text: "something for my hay fever that isn't a cream"
    kind: combined
    targets: [benadryl-1]
objects:
  - id: box-1
    category: first-aid box
    state: open
    position: [-0.45, 0.55, 0.06]
  - id: bandages-1
    category: box
    brand: band-aid
    contents: bandages
    position: [-0.30, 0.20, 0.02]
  - id: gauze-1
    category: gauze
    position: [-0.20, 0.25, 0.03]
  - id: tape-1
    category: medical tape
    position: [-0.12, 0.22, 0.015]
  - id: peroxide-1
    category: bottle
    contents: hydrogen peroxide
    position: [0.00, 0.40, 0.09]
  - id: wipes-1
    category: alcohol wipes
    position: [0.08, 0.20, 0.01]
  - id: ointment-1
    category: tube
    brand: neosporin
    contents: antibiotic ointment
    position: [0.15, 0.15, 0.01]
  - id: tweezers-1
    category: tweezers
    position: [0.22, 0.10, 0.005]
  - id: scissors-1
    category: scissors
    size: small
    position: [0.30, 0.12, 0.005]
  - id: tylenol-1
    category: bottle
    brand: tylenol
    contents: acetaminophen
    position: [0.35, 0.40, 0.05]
  - id: benadryl-1
    category: bottle
    brand: benadryl
    contents: antihistamine
    position: [0.42, 0.42, 0.05]
  - id: icepack-1
    category: ice pack
    kind: instant
    position: [0.50, 0.20, 0.02]
  - id: thermometer-1
    category: thermometer
    kind: digital
    position: [0.55, 0.35, 0.01]

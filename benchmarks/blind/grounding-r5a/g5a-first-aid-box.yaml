name: g5a-first-aid-box
batch: "grounding-r5a"
description: >
  An open first-aid box sits on the table. Inside it are a box of Band-Aids, a
  roll of gauze, a roll of medical tape, a brown bottle of hydrogen peroxide, a
  tube of Neosporin, a bottle of Tylenol, a blister pack of Benadryl, a pair of
  tweezers, a small pair of scissors, and a packet of antiseptic wipes. Next
  to the box are an ice pack just out of the freezer and a rolled-up ACE
  elastic bandage.
requests:
  - text: "I've got a splinter stuck in my thumb."
    kind: need
    targets: [tweezers-1]
  - text: "Something to clean out this scrape before I cover it."
    kind: use
    targets: [bottle-1, wipes-1]
  - text: "Where's the Neosporin?"
    kind: brand
    targets: [tube-1]
  - text: "Have we got anything cold?"
    kind: property
    targets: [pack-1]
  - text: "A painkiller, but not the Tylenol, I took some an hour ago."
    kind: negation
    targets: []
    why: The only other medicine is Benadryl, an antihistamine, not a painkiller.
  - text: "What medicine have we got? Pass it over."
    kind: category
    targets: [bottle-2, packet-1, tube-1]
    why: Tylenol and Benadryl are medicines; the Neosporin antibiotic ointment counts too. Peroxide and wipes are just for cleaning.
  - text: "The ACE bandage or the gauze, one of those."
    kind: alternative
    targets: [bandage-1, gauze-1]
  - text: "Just bring me the whole box everything came out of."
    kind: reference
    targets: [kit-1]
objects:
  - id: kit-1
    category: first-aid box
    state: open
    position: [-0.10, 0.40, 0.05]
  - id: box-1
    category: box
    brand: band-aid
    contents: adhesive bandages
    in: kit-1
    position: [-0.20, 0.42, 0.04]
  - id: gauze-1
    category: gauze
    kind: roll
    in: kit-1
    position: [-0.15, 0.35, 0.03]
  - id: tape-1
    category: medical tape
    in: kit-1
    position: [-0.10, 0.33, 0.02]
  - id: bottle-1
    category: bottle
    contents: hydrogen peroxide
    color: brown
    in: kit-1
    position: [-0.02, 0.45, 0.06]
  - id: tube-1
    category: tube
    brand: neosporin
    contents: antibiotic ointment
    in: kit-1
    position: [0.00, 0.38, 0.02]
  - id: bottle-2
    category: pill bottle
    brand: tylenol
    contents: acetaminophen
    in: kit-1
    position: [-0.25, 0.48, 0.04]
  - id: packet-1
    category: blister pack
    brand: benadryl
    contents: antihistamine tablets
    in: kit-1
    position: [-0.05, 0.48, 0.01]
  - id: tweezers-1
    category: tweezers
    in: kit-1
    position: [-0.18, 0.30, 0.01]
  - id: scissors-1
    category: scissors
    in: kit-1
    position: [0.02, 0.30, 0.01]
  - id: wipes-1
    category: packet
    contents: antiseptic wipes
    in: kit-1
    position: [-0.12, 0.46, 0.01]
  - id: pack-1
    category: ice pack
    state: cold
    position: [0.30, 0.30, 0.02]
  - id: bandage-1
    category: elastic bandage
    brand: ace
    position: [0.40, 0.45, 0.04]

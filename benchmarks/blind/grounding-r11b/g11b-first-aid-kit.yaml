name: g11b-first-aid-kit
batch: "grounding-r11b"
description: >
  An open first-aid kit sits on the table with a pair of tweezers still inside
  it. Spread out next to it are a box of Band-Aids, a tube of Neosporin, a
  brown bottle of hydrogen peroxide, a roll of gauze, a roll of medical tape, a
  small pair of scissors, an instant cold pack, a bottle of Tylenol, a packet
  of alcohol wipes, and a pair of latex gloves.
requests:
  - text: "Ow, I've got a splinter in my thumb."
    kind: need
    targets: [tweezers-1]
  - text: "Where's that thermometer we had out last week? Bring it over."
    kind: reference
    targets: []
    why: "There is no thermometer here."
  - text: "Something that'll sting on a cut."
    kind: property
    targets: [bottle-1, packet-1]
    why: "Peroxide and alcohol sting; the ointment does not."
  - text: "I want to disinfect this scrape before it gets infected."
    kind: use
    targets: [bottle-1, packet-1, tube-1]
    why: "Peroxide and alcohol wipes disinfect; Neosporin is an antibiotic ointment for the same purpose."
  - text: "Do we still have Tylenol in here?"
    kind: brand
    targets: [bottle-2]
  - text: "I rolled my ankle and it's already swelling up."
    kind: need
    targets: [pack-1]
  - text: "Something to cover the cut, but not a Band-Aid."
    kind: combined
    targets: [gauze-1]
  - text: "Those gloves, hand them here before I touch the wound."
    kind: reference
    targets: [gloves-1]
objects:
  - id: kit-1
    category: first-aid kit
    state: open
    position: [-0.35, 0.45, 0.05]
  - id: tweezers-1
    category: tweezers
    position: [-0.35, 0.45, 0.02]
    in: kit-1
  - id: box-1
    category: box
    brand: "band-aid"
    contents: adhesive bandages
    position: [-0.15, 0.20, 0.02]
  - id: tube-1
    category: tube
    brand: "neosporin"
    contents: antibiotic ointment
    position: [-0.05, 0.15, 0.01]
  - id: bottle-1
    category: bottle
    contents: hydrogen peroxide
    color: brown
    position: [0.05, 0.40, 0.10]
  - id: gauze-1
    category: gauze
    position: [0.10, 0.20, 0.03]
  - id: tape-1
    category: medical tape
    position: [0.18, 0.18, 0.02]
  - id: scissors-1
    category: scissors
    size: 1
    position: [0.25, 0.12, 0.01]
  - id: pack-1
    category: cold pack
    kind: instant
    position: [0.35, 0.30, 0.02]
  - id: bottle-2
    category: bottle
    brand: "tylenol"
    contents: acetaminophen
    position: [0.20, 0.45, 0.05]
  - id: packet-1
    category: packet
    contents: alcohol wipes
    position: [-0.25, 0.12, 0.01]
  - id: gloves-1
    category: gloves
    material: latex
    position: [0.45, 0.15, 0.01]

name: g7a-first-aid-box
batch: "grounding-r7a"
description: >
  An open red first-aid kit sits on the table. Inside it are a box of Band-Aid
  bandages, a roll of gauze, a roll of medical tape and a pair of tweezers.
  Laid out next to the kit are a brown bottle of hydrogen peroxide, a tube of
  Neosporin, a pair of trauma shears, a bottle of Tylenol, an instant cold
  pack, a digital thermometer, a pair of latex gloves and a few alcohol prep
  pads.
requests:
  - kind: need
    text: I've got a splinter in my thumb
    targets: [tweezers-1]
  - kind: brand
    text: dab some Neosporin on it, can you hand it here
    targets: [tube-1]
  - kind: category
    text: do we have a painkiller in there?
    targets: [bottle-2]
  - kind: property
    text: something cold for this lump on my head
    targets: [pack-1]
    why: The instant cold pack turns cold once squeezed.
  - kind: use
    text: I need to clean out this scrape first
    targets: [bottle-1, pads-1]
  - kind: negation
    text: a bandage that's not a Band-Aid
    targets: [roll-1]
    why: Gauze is the other kind of bandage; tape only holds it on.
  - kind: alternative
    text: Advil or Motrin, if there's any
    targets: []
    why: The only pain reliever is Tylenol, which is neither.
  - kind: reference
    text: the red kit, just bring the whole thing over
    targets: [kit-1]
objects:
  - id: kit-1
    category: first-aid kit
    color: red
    state: open
    position: [-0.20, 0.40, 0.05]
  - id: box-1
    category: bandages
    brand: band-aid
    position: [-0.25, 0.40, 0.05]
    in: kit-1
  - id: roll-1
    category: gauze
    position: [-0.18, 0.42, 0.05]
    in: kit-1
  - id: tape-1
    category: medical tape
    position: [-0.14, 0.38, 0.05]
    in: kit-1
  - id: tweezers-1
    category: tweezers
    position: [-0.22, 0.36, 0.04]
    in: kit-1
  - id: bottle-1
    category: bottle
    contents: hydrogen peroxide
    color: brown
    position: [0.10, 0.45, 0.09]
  - id: tube-1
    category: ointment
    brand: neosporin
    position: [0.20, 0.25, 0.01]
  - id: shears-1
    category: trauma shears
    position: [0.30, 0.15, 0.01]
  - id: bottle-2
    category: pill bottle
    brand: tylenol
    position: [0.25, 0.45, 0.05]
  - id: pack-1
    category: cold pack
    kind: instant
    position: [0.40, 0.30, 0.02]
  - id: thermometer-1
    category: thermometer
    kind: digital
    position: [0.05, 0.15, 0.01]
  - id: gloves-1
    category: gloves
    material: latex
    position: [0.50, 0.45, 0.01]
  - id: pads-1
    category: alcohol prep pads
    position: [-0.05, 0.15, 0.01]

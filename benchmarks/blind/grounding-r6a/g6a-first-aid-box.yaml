name: g6a-first-aid-box
batch: "grounding-r6a"
description: >
  An open first-aid box on the table. Inside it are a box of Band-Aid
  bandages, a pack of gauze pads, a roll of medical tape, a tube of Neosporin
  and a pair of tweezers. Laid out next to it are a small pair of scissors, a
  pack of antiseptic wipes, a bottle of Tylenol, an instant cold pack, a pair
  of latex gloves and a brown bottle of hydrogen peroxide.
requests:
  - text: I've got a splinter in my thumb.
    kind: need
    targets: [tweezers-1]
  - text: I twisted my ankle and it's swelling up.
    kind: need
    targets: [coldpack-1]
  - text: Pass the Neosporin.
    kind: brand
    targets: [tube-1]
  - text: Is there a painkiller in there somewhere?
    kind: category
    targets: [bottle-1]
  - text: What should I clean this cut out with?
    kind: use
    targets: [pack-2, bottle-2]
    why: Antiseptic wipes and hydrogen peroxide clean a wound; Neosporin goes on afterwards.
  - text: A dressing, but not one of the sticky ones.
    kind: negation
    targets: [pack-1]
    why: Gauze pads are non-adhesive; Band-Aids stick.
  - text: The box inside the kit. Yeah, that one.
    kind: reference
    targets: [box-1]
    why: The Band-Aid box is the only box inside the kit.
  - text: Something sharp that isn't the scissors.
    kind: combined
    targets: [tweezers-1]
objects:
  - id: kit-1
    category: first-aid kit
    state: open
    position: [-0.2, 0.4, 0.06]
  - id: box-1
    category: box
    brand: band-aid
    contents: adhesive bandages
    position: [-0.28, 0.4, 0.04]
    in: kit-1
  - id: pack-1
    category: pack
    contents: gauze pads
    position: [-0.22, 0.42, 0.03]
    in: kit-1
  - id: tape-1
    category: medical tape
    position: [-0.16, 0.38, 0.03]
    in: kit-1
  - id: tube-1
    category: tube
    brand: neosporin
    contents: antibiotic ointment
    position: [-0.12, 0.42, 0.02]
    in: kit-1
  - id: tweezers-1
    category: tweezers
    position: [-0.1, 0.36, 0.015]
    in: kit-1
  - id: scissors-1
    category: scissors
    position: [0.1, 0.2, 0.005]
  - id: pack-2
    category: pack
    contents: antiseptic wipes
    position: [0.2, 0.3, 0.01]
  - id: bottle-1
    category: bottle
    brand: tylenol
    contents: acetaminophen
    position: [0.3, 0.4, 0.05]
  - id: coldpack-1
    category: cold pack
    kind: instant
    position: [0.4, 0.25, 0.02]
  - id: gloves-1
    category: gloves
    material: latex
    position: [0.15, 0.45, 0.01]
  - id: bottle-2
    category: bottle
    contents: hydrogen peroxide
    color: brown
    position: [0.45, 0.45, 0.09]

name: g14a-nursery
batch: "grounding-r14a"
description: >
  On the changing table in the nursery: a baby bottle of warm milk, a blue
  pacifier and a pink pacifier, a pack of Pampers diapers, a packet of Huggies
  wipes and a tube of Desitin rash cream. There is a rattle, a brown teddy
  bear, a baby monitor, a burp cloth, a jar of Gerber apple puree and a small
  baby spoon.
requests:
  - text: "She's fussing again, I think she's hungry."
    kind: need
    targets: [bottle-1, jar-1]
  - text: "The Huggies, please."
    kind: brand
    targets: [wipes-1]
  - text: "A pacifier, not the pink one."
    kind: negation
    targets: [pacifier-1]
  - text: "Give him a toy to keep him busy."
    kind: category
    targets: [rattle-1, bear-1]
  - text: "Something to mop up the spit-up on my shoulder"
    kind: use
    targets: [cloth-1, wipes-1]
  - text: "The stuff we put on her rash last night — where is it?"
    kind: reference
    targets: [tube-1]
  - text: "Something soft and cuddly for her crib"
    kind: property
    targets: [bear-1]
  - text: "A diaper or the wipes, whatever's closest."
    kind: alternative
    targets: [pack-1, wipes-1]
objects:
  - id: bottle-1
    category: baby bottle
    contents: milk
    state: warm
    position: [-0.40, 0.30, 0.08]
  - id: pacifier-1
    category: pacifier
    color: blue
    position: [-0.30, 0.15, 0.01]
  - id: pacifier-2
    category: pacifier
    color: pink
    position: [-0.24, 0.18, 0.01]
  - id: pack-1
    category: pack
    brand: pampers
    contents: diapers
    position: [-0.10, 0.50, 0.10]
  - id: wipes-1
    category: wipes
    brand: huggies
    position: [0.00, 0.35, 0.03]
  - id: tube-1
    category: tube
    brand: desitin
    contents: rash cream
    position: [0.08, 0.20, 0.02]
  - id: rattle-1
    category: rattle
    position: [0.18, 0.12, 0.02]
  - id: bear-1
    category: teddy bear
    color: brown
    position: [0.30, 0.45, 0.10]
  - id: monitor-1
    category: baby monitor
    position: [0.42, 0.55, 0.06]
  - id: cloth-1
    category: burp cloth
    position: [0.25, 0.15, 0.01]
  - id: jar-1
    category: jar
    brand: gerber
    contents: apple puree
    position: [0.38, 0.25, 0.04]
  - id: spoon-1
    category: spoon
    size: 1
    position: [0.44, 0.20, 0.01]

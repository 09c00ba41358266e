name: g10a-workshop-bench
batch: "grounding-r10a"
description: >
  A workshop bench holds a claw hammer, a Phillips screwdriver, a flathead
  screwdriver, a DeWalt cordless drill, a tape measure, a box cutter, a glass
  jar of assorted screws, a tube of wood glue, a pair of work gloves, a can of
  WD-40, and a half-drunk can of Monster energy drink.
requests:
  - text: This screw's got a little cross on the head. What do I turn it with?
    kind: use
    targets: [screwdriver-1]
    why: a Phillips fits a cross-head screw; the flathead does not, and no bit is mentioned for the drill
  - text: Hand me a screwdriver.
    kind: category
    targets: [screwdriver-1, screwdriver-2]
  - text: I need a saw for this plank.
    kind: category
    targets: []
    why: there is no saw on the bench
  - text: Anything sharp on there?
    kind: property
    targets: [cutter-1]
  - text: The back door hinge squeaks every single time I open it.
    kind: need
    targets: [can-1]
    why: WD-40 is what you spray on a squeaky hinge
  - text: A screwdriver, not the Phillips.
    kind: negation
    targets: [screwdriver-2]
  - text: The hammer or the drill, either works.
    kind: alternative
    targets: [hammer-1, drill-1]
  - text: Pass me that energy drink, I wasn't done with it.
    kind: reference
    targets: [can-2]
objects:
  - id: hammer-1
    category: hammer
    kind: claw
    position: [-0.50, 0.25, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: phillips
    position: [-0.38, 0.18, 0.01]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    position: [-0.33, 0.20, 0.01]
  - id: drill-1
    category: drill
    brand: dewalt
    kind: cordless
    position: [-0.15, 0.40, 0.10]
  - id: tape-1
    category: tape measure
    position: [0.02, 0.20, 0.03]
  - id: cutter-1
    category: box cutter
    position: [0.10, 0.15, 0.01]
  - id: jar-1
    category: jar
    material: glass
    contents: screws
    position: [0.20, 0.55, 0.06]
  - id: glue-1
    category: tube
    contents: wood glue
    position: [0.25, 0.30, 0.02]
  - id: gloves-1
    category: gloves
    kind: work
    position: [0.38, 0.22, 0.02]
  - id: can-1
    category: spray can
    brand: wd-40
    contents: lubricant
    position: [0.45, 0.50, 0.09]
  - id: can-2
    category: can
    brand: monster
    contents: energy drink
    state: half-full
    position: [0.52, 0.30, 0.07]

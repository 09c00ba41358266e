name: r8a-stacks-piles-kitchen
batch: "reading-r8a"
style: "stacks-piles"
description: >
  The clean dishes are drying on the kitchen table. On the left there's a stack of five plates;
  from the bottom up it goes three white dinner plates and then two smaller blue side plates. Next
  to them is a tower of three bowls, and the top bowl is cracked. On the right the frying pan is
  sitting on top of the saucepan, with a glass lid balanced on the frying pan. The colander is on
  its own at the back.
requests:
  - text: a white plate
    targets: [plate-1, plate-2, plate-3]
  - text: the plate on top
    targets: [plate-5]
  - text: one of the blue plates
    targets: [plate-4, plate-5]
  - text: the cracked bowl
    targets: [bowl-3]
  - text: I need the saucepan
    targets: [saucepan-1]
  - text: the bowl at the bottom
    targets: [bowl-1]
  - text: hand me the colander
    targets: [colander-1]
objects:
  - {id: plate-1, category: plate, position: [-0.35, 0.35, 0.01], color: white, kind: dinner, size: 2}
  - {id: plate-2, category: plate, position: [-0.35, 0.35, 0.03], rests_on: plate-1, color: white, kind: dinner, size: 2}
  - {id: plate-3, category: plate, position: [-0.35, 0.35, 0.05], rests_on: plate-2, color: white, kind: dinner, size: 2}
  - {id: plate-4, category: plate, position: [-0.35, 0.35, 0.07], rests_on: plate-3, color: blue, kind: side, size: 1}
  - {id: plate-5, category: plate, position: [-0.35, 0.35, 0.09], rests_on: plate-4, color: blue, kind: side, size: 1}
  - {id: bowl-1, category: bowl, position: [-0.05, 0.35, 0.04]}
  - {id: bowl-2, category: bowl, position: [-0.05, 0.35, 0.07], rests_on: bowl-1}
  - {id: bowl-3, category: bowl, position: [-0.05, 0.35, 0.10], rests_on: bowl-2, state: cracked}
  - {id: saucepan-1, category: saucepan, position: [0.35, 0.35, 0.07]}
  - {id: frying-pan-1, category: frying pan, position: [0.35, 0.35, 0.16], rests_on: saucepan-1}
  - {id: lid-1, category: lid, position: [0.35, 0.35, 0.19], rests_on: frying-pan-1, material: glass}
  - {id: colander-1, category: colander, position: [0.05, 0.70, 0.06]}
